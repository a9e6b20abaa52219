using System.Numerics;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// A pinch: a body settling on an edge or a corner while another collider touches it on the far side, so that skimming
/// off the edge at the bounce floor would close on that collider at once (model.md, "Decision (a pinch)"). Where no
/// crease of the two holds the body, it leaves along the surface only and falls between them. And a pinch at take-off:
/// a body leaving a surface closes at once on a touched queued wall or ceiling (model.md, "Decision (a pinch at
/// take-off)"); it leaves both, whether or not the collision queued that surface. Across a slot (the queued surface facing
/// the one it leaves) it leaves along them only.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// Two surfaces whose normals' dot product is below this face each other across a slot (within about 6 degrees of
    /// opposite): the complement of the pinch at take-off's <c>1 - c^2 >= 0.01</c>, where no velocity leaves both.
    /// </summary>
    private const float PinchSlotFacing = -0.99498744f;

    /// <summary>A speed no more than this above the bounce floor is the floor itself, with its round-off (a fraction of it).</summary>
    private const float BounceFloorRoundOff = 1e-3f;

    /// <summary>A skim closing on a touched collider slower than this fraction of its speed runs along it: the normals' round-off.</summary>
    private const float PinchRoundOff = 1e-6f;

    /// <summary>
    /// True when body <paramref name="i"/> (its state at <paramref name="time"/>), settling on an edge or a corner of
    /// <paramref name="support"/>, touches within <see cref="PendingTouchDistance"/> (the reach at which a collision's end
    /// hands the body to a queued surface) another collider that leaving at <paramref name="skim"/> (world) would close on
    /// at once: pinched between the two. <paramref name="farNormal"/> is that collider's normal toward the body.
    /// </summary>
    private bool PinchedAcross(StepLane lane, int i, double time, in Surface support, Vector3 skim, out Vector3 farNormal)
    {
        farNormal = Vector3.Zero;
        int supportCollider = support.Kind == SurfaceKind.Collider && !support.IsBody ? support.Index : -1;
        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        int candidates = GatherCandidates(lane, LocalBounds(i, pose).Expand(PendingTouchDistance + 4f * ContactTolerance));
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (c == supportCollider || !Touches(i, c))
            {
                continue;
            }

            float d = ColliderDistance(i, pose, c, time, out _, out Vector3 m);
            if (!(d <= PendingTouchDistance) || !(m.LengthSquared() > 0.5f))
            {
                continue;
            }

            // Closing by more than round-off: a skim built to run along the far collider's plane (its part along that
            // normal zero by construction) read -2.9e-11 m/s of its 1 mm/s against GJK's normal there and counted as
            // closing, so a never-rest cylinder on a hull's edge under a box's corner left from still, met the edge again
            // at once at zero speed, and hung there 5 s, 258 events a step (soak world aXxd1Z7zQAR1).
            Vector3 relative = skim - ColliderPointVelocity(c, pose.Center, time);
            if (-Vector3.Dot(relative, Vector3.Normalize(m)) > PinchRoundOff * relative.Length())
            {
                farNormal = Vector3.Normalize(m);
                return true;
            }
        }

        return false;
    }

    /// <summary>
    /// The pinch at take-off (<see cref="LeavesPinchedTakeOff"/>) against the colliders body <paramref name="i"/> touches
    /// within <see cref="PendingTouchDistance"/> at <paramref name="time"/> other than <paramref name="left"/>, queued or
    /// not: a collision that plays in no time queues nothing. True when <paramref name="velocity"/> changed.
    /// </summary>
    private bool LeavesTouchedPinch(StepLane lane, int i, double time, in Surface left, Vector3 n, ref Vector3 velocity)
    {
        int leftCollider = left.Kind == SurfaceKind.Collider && !left.IsBody ? left.Index : -1;
        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        int candidates = GatherCandidates(lane, LocalBounds(i, pose).Expand(PendingTouchDistance + 4f * ContactTolerance));
        bool changed = false;
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (c == leftCollider || !Touches(i, c))
            {
                continue;
            }

            float d = ColliderDistance(i, pose, c, time, out _, out Vector3 m);
            if (!(d <= PendingTouchDistance) || !(m.LengthSquared() > 0.5f))
            {
                continue;
            }

            if (_deformation == DeformationMode.Planar)
            {
                // In a plane the velocity must stay in it: GJK's normal carries float noise out of it.
                m = InPlane(m);
                m.Z = 0f;
            }

            Vector3 n2 = Vector3.Normalize(m);
            float closing = -Vector3.Dot(velocity - ColliderPointVelocity(c, pose.Center, time), n2);
            changed |= closing > 0f && LeavesPinchedTakeOff(ref velocity, n, n2, closing);
        }

        return changed;
    }

    /// <summary>
    /// True when a take-off at <paramref name="velocity"/> (world) off a surface of normal <paramref name="n"/> closes on a
    /// queued surface of normal <paramref name="n2"/>, touching, slower than the bounce floor (<paramref name="closing"/>,
    /// relative to it) while gravity does not press the body onto it (a wall or a ceiling): pinched between the two. The
    /// velocity then leaves the queued surface at the bounce floor too, keeping its speed off the surface it leaves, so
    /// that neither is met again at once (false, unchanged, where the two face each other too nearly for that).
    /// </summary>
    private bool LeavesPinchedTakeOff(ref Vector3 velocity, Vector3 n, Vector3 n2, float closing)
    {
        if (!(closing < MinBounceSpeed) || Vector3.Dot(_gravity, n2) < 0f)
        {
            return false;
        }

        // The change lies in the plane of the two normals, nothing along n, (closing + floor) along n2.
        float c = Vector3.Dot(n, n2);
        float across = 1f - c * c;
        if (!(across >= 0.01f))
        {
            return false;
        }

        float beta = (closing + MinBounceSpeed) / across;
        velocity += beta * (n2 - c * n);
        return true;
    }

    /// <summary>
    /// True when a take-off off a wall or ceiling of normal <paramref name="n"/>, leaving it (relative to it) at no more
    /// than the bounce floor along the normal (<paramref name="off"/>), closes no faster than the bounce floor
    /// (<paramref name="closing"/>) on a touched queued wall or ceiling of normal <paramref name="n2"/> facing it across a
    /// slot (<see cref="PinchSlotFacing"/>): the body fills the slot, pinched across it. The velocity then loses its part
    /// along <paramref name="n"/>, so that it leaves along the two surfaces only and neither takes it over at once
    /// (model.md, "Decision (a pinch across a slot)").
    /// </summary>
    private bool LeavesSlotPinch(ref Vector3 velocity, Vector3 n, Vector3 n2, float off, float closing)
    {
        const float floorSpeed = MinBounceSpeed * (1f + BounceFloorRoundOff);
        if (!(Vector3.Dot(n, n2) < PinchSlotFacing) || !(off <= floorSpeed) || !(closing <= floorSpeed) ||
            Vector3.Dot(_gravity, n) < 0f || Vector3.Dot(_gravity, n2) < 0f)
        {
            return false;
        }

        velocity -= off * n;
        return true;
    }
}
