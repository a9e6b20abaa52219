using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The cheap proof that a colliding body stays clear of a still collider over an interval, before any distance query:
/// a collision's searches against the colliders beside the one it squashes on (a ball on one block of a wall of
/// blocks) are almost all against colliders it never comes near, and each costs a handful of GJK distances.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Whether the clearance proofs stand for the searches and checks they prove would find nothing (tests switch them off to compare).</summary>
    internal bool ClearanceProofs { get; set; } = true;

    /// <summary>Second-surface searches and slot-turn checks a clearance proof stood for, over every lane (tests).</summary>
    internal long ProvedClearCount
    {
        get
        {
            long sum = 0;
            foreach (StepLane lane in _lanes)
            {
                sum += lane.ProvedClear;
            }

            return sum;
        }
    }

    /// <summary>
    /// True when colliding body <paramref name="trajectory"/> (centre <paramref name="center"/>, bounding radius
    /// <paramref name="radius"/>) is certain to stay more than <paramref name="skin"/> plus the distance's round-off from
    /// still collider <paramref name="k"/> over an interval whose <see cref="CollisionTrajectory.DirectionalMotion"/> gave
    /// <paramref name="shape"/> and <paramref name="contact"/> (<paramref name="dt"/> long, the body moving within
    /// <paramref name="span"/> of its centre): every distance measured in it then exceeds the skin. Only where the
    /// trajectory is <see cref="CollisionTrajectory.Directional"/>; false leaves the pair to the exact check.
    /// </summary>
    private bool ProvedClearOfCollider(int k, in CollisionTrajectory trajectory, Double3 center, float radius, float span, float shape, float contact, float dt, float skin)
    {
        ref readonly ColliderState collider = ref _colliders[k];
        if (collider.IsMoving)
        {
            return false;
        }

        // A separating plane of the collider: a half-space's own, or the side of a solid's bounds (which contain it) the
        // centre lies furthest outside. The body's distance from the collider is at least its lowest extent along that
        // plane's normal m above it, which starts above the centre's height less the radius and drops by at most the
        // collision's approach along m (ApproachAlong, the bound the half-space proof uses).
        Vector3 m;
        double gap;
        if (collider.Kind == ColliderKind.HalfSpace)
        {
            m = collider.Normal;
            gap = Double3.Dot(center - collider.Position, m);
        }
        else
        {
            ref readonly Aabb b = ref collider.Bounds;
            m = Vector3.UnitX;
            gap = center.X - b.Max.X;
            Side(b.Min.X - center.X, -Vector3.UnitX, ref gap, ref m);
            Side(center.Y - b.Max.Y, Vector3.UnitY, ref gap, ref m);
            Side(b.Min.Y - center.Y, -Vector3.UnitY, ref gap, ref m);
            Side(center.Z - b.Max.Z, Vector3.UnitZ, ref gap, ref m);
            Side(b.Min.Z - center.Z, -Vector3.UnitZ, ref gap, ref m);
        }

        float approach = trajectory.ApproachAlong(m, shape, contact, dt);
        float margin = MeasuredDistanceMargin(k, center, span);
        return (float)gap - radius - approach > skin + margin && float.IsFinite(margin);
    }

    /// <summary>
    /// The round-off of a distance measured between a body within <paramref name="span"/> of <paramref name="center"/> and
    /// still collider <paramref name="k"/>: as <see cref="ProbeMargin"/> for a half-space (a hundred times a float's
    /// relative error over the coordinates involved, and a tenth of a millimetre more), which also covers GJK's relative
    /// stop (1e-6) and the bounds' own slack.
    /// </summary>
    private float MeasuredDistanceMargin(int k, Double3 center, float span)
    {
        Vector3 offset = (center - _colliders[k].Position).ToVector3();
        return 1e-4f + 1e-6f * (MathF.Abs(offset.X) + MathF.Abs(offset.Y) + MathF.Abs(offset.Z) + 2f * span);
    }

    /// <summary>Poses of a collision shared by the searches against every collider in its reach (<see cref="ProvedClearAlongPoses"/>).</summary>
    private const int SharedPoses = 8;

    /// <summary>
    /// True when colliding body <paramref name="i"/> (its trajectory from world time <paramref name="from"/>) is certain to
    /// stay more than <paramref name="skin"/> plus the distance's round-off from still collider <paramref name="k"/> over
    /// [0, <paramref name="horizon"/>], proved by conservative advancement over the grid of <see cref="SharedPoses"/>
    /// poses (<paramref name="poses"/>, posed on first use, <paramref name="posed"/> marking them): from a grid point
    /// whose distance is d it jumps to the furthest one the motion bound over the interval keeps within d less the skin.
    /// The bound is the swept one (<see cref="CollisionTrajectory.SweptDisplacement(double, double)"/>: the search's own
    /// with pending pushes, where the directional proof does not hold, and tighter without); the poses are shared, so a
    /// collider costs a distance per jump and no pose. <paramref name="d0"/> is its distance at 0, already measured. False leaves the pair to the search.
    /// </summary>
    private bool ProvedClearAlongPoses(int i, in CollisionTrajectory trajectory, int k, double from, double horizon, float d0, float skin, float margin, Span<TrajectoryPose> poses, Span<bool> posed)
    {
        if (_colliders[k].IsMoving)
        {
            return false;
        }

        int at = 0;
        float d = d0;
        while (at < SharedPoses)
        {
            double t0 = horizon * at / SharedPoses;
            int next = at;
            while (next < SharedPoses && trajectory.SweptDisplacement(t0, horizon * (next + 1) / SharedPoses) < d - skin - margin)
            {
                next++;
            }

            if (next == at)
            {
                return false;
            }

            if (next == SharedPoses)
            {
                return true;
            }

            double t = horizon * next / SharedPoses;
            if (!posed[next])
            {
                trajectory.PoseAt(t, out poses[next]);
                posed[next] = true;
            }

            d = ColliderDistance(i, poses[next], k, from + t, out _, out _);
            if (!float.IsFinite(d))
            {
                return false;
            }

            at = next;
        }

        return true;
    }

    /// <summary>Keeps the side with the larger gap.</summary>
    private static void Side(double gap, Vector3 normal, ref double best, ref Vector3 m)
    {
        if (gap > best)
        {
            best = gap;
            m = normal;
        }
    }
}
