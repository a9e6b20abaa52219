using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// A take-off past the plane it leaves: a collision on a box's or hull's edge or corner, with other surfaces queued, can
/// end with the body turned and pushed past that contact's plane, beside the collider (the plane reaches past the
/// collider). The take-off lift holds a body out of the plane it left by the overlap its take-off stretch and turn
/// would dig (docs/model.md, "Decision (take-off lift)"); held to a plane the pose already lies below, it moves the
/// body out of all of it at once, where no time of impact sees the move. Where that move would carry the body into
/// another collider, the take-off is not lifted: the body is clear of the collider it leaves, and the time of impact
/// meets that collider itself, as any other.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// True when free body <paramref name="i"/>, just taken off (its take-off lift set, its pose as the collision left it
    /// at <paramref name="time"/>), lies more than the contact tolerance below the plane of a box or hull its lift holds
    /// it out of (a lift that raises nothing: level, across gravity, or down), clear of that collider, and the lift's
    /// move out of the plane would put it deeper than <see cref="SupportReach"/> into another collider, deeper than it is.
    /// </summary>
    private bool TakesOffPastItsPlane(StepLane lane, int i, double time)
    {
        ref readonly LiftState lift = ref _lift[i];
        if (lift.Surface.Kind != SurfaceKind.Collider || lift.Surface.IsBody || !SurfaceAlive(lift.Surface) ||
            _colliders[lift.Surface.Index].Kind == ColliderKind.HalfSpace)
        {
            // (A half-space's plane is the collider: a pose below it is inside, and the lift takes it out.)
            return false;
        }

        int left = lift.Surface.Index;
        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        float below = LiftHeight(i, pose.Center, pose.Local, time, out Vector3 n);
        if (!(below > ContactTolerance) || LiftColliderOf(lift.Surface, LiftState.Direction(n, _gravity)) >= 0)
        {
            // Touching the plane (the usual take-off: the lift then grows from nothing, within the motion bound the other
            // colliders' search uses), or a lift held out of the collider itself, which a pose beside it does not move.
            return false;
        }

        if (ColliderDistance(i, pose, left, time, out _, out _) < -ContactTolerance)
        {
            // In the collider it leaves: the lift takes it out.
            return false;
        }

        Vector3 move = below * LiftState.Direction(n, _gravity);
        TrajectoryPose lifted = pose;
        lifted.Center = pose.Center + move;
        float reach = _body[i].BoundingRadius * MathF.Max(1f, _body[i].Style.MaxStretch) + move.Length();
        Vector3 p = pose.Center.ToVector3();
        float extent = reach + 4f * ContactTolerance + BoundsSlack(p);
        int candidates = GatherCandidates(lane, new Aabb(p - new Vector3(extent), p + new Vector3(extent)));
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (c == left || !Touches(i, c) || OutOfReach(c, pose.Center, reach, 2f * ContactTolerance))
            {
                continue;
            }

            float into = ColliderDistance(i, lifted, c, time, out _, out _);
            if (into < -SupportReach && into < ColliderDistance(i, pose, c, time, out _, out _))
            {
                return true;
            }
        }

        return false;
    }
}
