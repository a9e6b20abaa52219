using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// Placement: where a body the game put inside colliders goes when the push along each separating normal does not free
/// it (the pushes out of two colliders send it back and forth between them, e.g. out of a thin slab into the box that
/// overlaps it). It takes the shortest push along one fixed direction that leaves it clear of every collider.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Directions tried by <see cref="PushClear"/>: in the plane (planar worlds), and over the sphere.</summary>
    private const int PlacementPlaneDirections = 72;
    private const int PlacementSphereDirections = 256;

    /// <summary>Most colliders one direction's push may clear in turn before the direction is given up.</summary>
    private const int PlacementHops = 16;

    /// <summary>True when body <paramref name="i"/> at <paramref name="pose"/> overlaps a collider it touches (beyond the contact skin).</summary>
    private bool OverlapsCollider(StepLane lane, int i, in TrajectoryPose pose)
    {
        int candidates = GatherCandidates(lane, LocalBounds(i, pose).Expand(ContactTolerance));
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (Touches(i, c) && ColliderDistance(i, pose, c, _time, out _, out _) < 0f)
            {
                return true;
            }
        }

        return false;
    }

    /// <summary>
    /// True when the straight path of body <paramref name="i"/>'s centre from <paramref name="from"/> to
    /// <paramref name="to"/> meets a collider it touches (for <paramref name="from"/> = <paramref name="to"/>: the centre
    /// lies in one). A push whose path does so carries the centre through that collider, not out of it.
    /// </summary>
    private bool CentrePathMeetsCollider(StepLane lane, int i, Double3 from, Double3 to)
    {
        // Coordinates relative to the path's start keep float precision far from the origin.
        Vector3 end = (to - from).ToVector3();
        Vector3 f = from.ToVector3();
        Vector3 slack = new(BoundsSlack(f) + ContactTolerance);
        var bounds = new Aabb(Vector3.Min(f, f + end) - slack, Vector3.Max(f, f + end) + slack);
        int candidates = GatherCandidates(lane, bounds);
        var path = new Segment(Vector3.Zero, end);
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (!Touches(i, c))
            {
                continue;
            }

            ref readonly ColliderState collider = ref _colliders[c];
            ColliderPoseAt(c, _time, out Double3 position, out Quaternion orientation);
            if (collider.Kind == ColliderKind.HalfSpace)
            {
                // A half-space is convex and unbounded: the path meets it where either end lies inside.
                if (Double3.Dot(from - position, collider.Normal) < 0.0 || Double3.Dot(to - position, collider.Normal) < 0.0)
                {
                    return true;
                }

                continue;
            }

            var solid = new MappedShape(_colliderShape[c], Affine.FromRotationScale(orientation, Vector3.One, (position - from).ToVector3()));
            if (Gjk.Distance(path, solid).Overlap)
            {
                return true;
            }
        }

        return false;
    }

    /// <summary>
    /// Moves body <paramref name="i"/> from <paramref name="placed"/> (where the game put it) by the shortest push along
    /// one of a fixed set of directions (in the plane for a planar world) after which it overlaps no collider: along each
    /// direction the body hops past every collider in its way (the push along that direction that clears it) until it is
    /// clear, or meets a half-space it cannot leave that way. False (the body is not moved) when no direction frees it.
    /// The directions, their order and the hops are fixed, so the placement is deterministic. A body whose centre lies
    /// outside every collider keeps it so: a direction whose push carries the centre through a collider (out of the room
    /// through its floor, say) is not taken.
    /// </summary>
    private bool PushClear(StepLane lane, int i, Double3 placed)
    {
        bool centreClear = !CentrePathMeetsCollider(lane, i, placed, placed);
        bool planar = _deformation == DeformationMode.Planar;
        int directions = planar ? PlacementPlaneDirections : PlacementSphereDirections;
        Affine local = FreeStartLocal(i);
        float best = float.PositiveInfinity;
        Vector3 bestDirection = Vector3.Zero;
        for (int k = 0; k < directions; k++)
        {
            Vector3 u = PlacementDirection(planar, k, directions);
            float travel = 0f;
            bool clear = false;
            for (int hop = 0; hop < PlacementHops && travel < best; hop++)
            {
                var pose = new TrajectoryPose { Center = placed + travel * u, Local = local };
                float push = ClearingPush(lane, i, pose, u);
                if (!(push < float.PositiveInfinity))
                {
                    break;
                }

                if (push == 0f)
                {
                    clear = true;
                    break;
                }

                travel += push + 0.5f * ContactTolerance;
            }

            if (clear && travel < best && !(centreClear && CentrePathMeetsCollider(lane, i, placed, placed + travel * u)))
            {
                best = travel;
                bestDirection = u;
            }
        }

        if (!(best < float.PositiveInfinity))
        {
            return false;
        }

        SetCenter(i, placed + best * bestDirection);
        return true;
    }

    /// <summary>
    /// The push of body <paramref name="i"/> along unit <paramref name="u"/> that clears every collider it overlaps at
    /// <paramref name="pose"/> (0 when it overlaps none; +inf when a half-space cannot be left along u). A box or hull is
    /// cleared by the support function (the body ends on the far side of a plane across u that bounds the collider), a
    /// half-space by its depth over the cosine.
    /// </summary>
    private float ClearingPush(StepLane lane, int i, in TrajectoryPose pose, Vector3 u)
    {
        int candidates = GatherCandidates(lane, LocalBounds(i, pose).Expand(ContactTolerance));
        float push = 0f;
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (!Touches(i, c))
            {
                continue;
            }

            float d = ColliderDistance(i, pose, c, _time, out _, out Vector3 normal);
            if (!(d < 0f))
            {
                continue;
            }

            ref readonly ColliderState collider = ref _colliders[c];
            float need;
            if (collider.Kind == ColliderKind.HalfSpace)
            {
                float cos = Vector3.Dot(u, collider.Normal);
                if (!(cos > 1e-3f))
                {
                    return float.PositiveInfinity;
                }

                need = -d / cos;
            }
            else
            {
                ColliderPoseAt(c, _time, out Double3 position, out Quaternion orientation);
                var body = new MappedShape(_shape[i], pose.Local);
                var solid = new MappedShape(_colliderShape[c], Affine.FromRotationScale(orientation, Vector3.One, (position - pose.Center).ToVector3()));
                need = DirectionalPenetration.Depth(body, solid, u);
            }

            push = MathF.Max(push, MathF.Max(need, ContactTolerance));
        }

        return push;
    }

    /// <summary>Direction <paramref name="k"/> of <paramref name="count"/>: evenly round the plane, or a Fibonacci sphere.</summary>
    private static Vector3 PlacementDirection(bool planar, int k, int count)
    {
        if (planar)
        {
            double angle = 2.0 * Math.PI * k / count;
            return new Vector3((float)Math.Cos(angle), (float)Math.Sin(angle), 0f);
        }

        double z = 1.0 - (2.0 * k + 1.0) / count;
        double r = Math.Sqrt(1.0 - z * z);
        double phi = Math.PI * (3.0 - Math.Sqrt(5.0)) * k;
        return new Vector3((float)(r * Math.Cos(phi)), (float)(r * Math.Sin(phi)), (float)z);
    }
}
