using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

public sealed partial class CartoonWorld
{
    /// <summary>
    /// A body and a surface closer than this (m) are in contact. Time of impact stops inside this skin, so contact is
    /// made without penetration; the stated tolerance of an impact is this distance (1e-5 m).
    /// </summary>
    public const float ContactTolerance = 1e-5f;

    /// <summary>Iteration cap of the conservative advancement for one body against one collider.</summary>
    private const int MaxAdvanceIterations = 256;

    private double _stepStart;

    /// <summary>Finds the earliest impact of free-flying body <paramref name="i"/> in [t, end].</summary>
    private bool FindImpact(int i, double t, double end, out Impact impact)
    {
        impact = default;
        if (_colliderCount == 0)
        {
            return false;
        }

        FreeTrajectory trajectory = MakeTrajectory(i);
        float horizon = (float)(end - t);
        bool found = false;
        for (int c = 0; c < _colliderHighWater; c++)
        {
            if (!_colliderSlots[c].Alive)
            {
                continue;
            }

            if (Advance(i, c, in trajectory, t, horizon, out float toi, out Vector3 point, out Vector3 normal, out float separation))
            {
                horizon = toi;
                found = true;
                impact = new Impact
                {
                    Time = t + toi,
                    Point = point,
                    Normal = normal,
                    Collider = c,
                    ColliderVelocity = _colliders[c].Velocity,
                    Separation = separation,
                };
            }
        }

        return found;
    }

    private FreeTrajectory MakeTrajectory(int i)
    {
        ref readonly CartoonStyle style = ref _style[i];
        return new FreeTrajectory
        {
            Center = _motion[i].Center,
            Velocity = _motion[i].Velocity,
            Gravity = _gravity,
            Orientation = _deform[i].Orientation,
            ForwardSign = _deform[i].ForwardSign,
            MaxStretch = style.MaxStretch,
            StretchRate = style.StretchRate,
            BoundingRadius = _shape[i].BoundingRadius,
            Deformation = _deformation,
        };
    }

    /// <summary>
    /// Conservative advancement of body <paramref name="i"/> toward collider <paramref name="c"/> over local time
    /// [0, horizon]: each step is short enough that no point of either can close the current gap, so it cannot
    /// pass through a thin wall whatever the speed or step length. Stops when the gap is under
    /// <see cref="ContactTolerance"/> and closing.
    /// </summary>
    private bool Advance(int i, int c, in FreeTrajectory trajectory, double t, float horizon, out float toi, out Vector3 point, out Vector3 normal, out float separation)
    {
        ref readonly ColliderState collider = ref _colliders[c];
        float colliderSpeed = collider.Velocity.Length();
        float tau = 0f;
        toi = 0f;
        for (int iteration = 0; iteration < MaxAdvanceIterations; iteration++)
        {
            trajectory.PoseAt(tau, out Affine pose);
            float colliderTime = (float)(t - _stepStart) + tau;
            float d = Distance(i, c, pose, colliderTime, out point, out normal);
            if (d <= ContactTolerance)
            {
                if (IsClosing(i, c, in trajectory, tau, d, colliderTime))
                {
                    toi = tau;
                    separation = d;
                    return true;
                }

                // Touching but opening (a take-off from this surface): step through the skin.
                float opening = MathF.Max(Vector3.Dot(trajectory.VelocityAt(tau) - collider.Velocity, normal), 1e-3f);
                tau += MathF.Max(2f * ContactTolerance / opening, 1e-6f);
            }
            else
            {
                tau += SafeStep(in trajectory, tau, horizon, d - 0.5f * ContactTolerance, colliderSpeed);
            }

            if (tau >= horizon)
            {
                break;
            }
        }

        point = default;
        normal = default;
        separation = 0f;
        return false;
    }

    /// <summary>The largest step from <paramref name="tau"/> over which neither body nor collider can move <paramref name="gap"/>.</summary>
    private static float SafeStep(in FreeTrajectory trajectory, float tau, float horizon, float gap, float colliderSpeed)
    {
        float step = horizon - tau;
        for (int k = 0; k < 24; k++)
        {
            float reach = trajectory.MaxDisplacement(tau, tau + step) + colliderSpeed * step;
            if (reach <= gap)
            {
                return step;
            }

            // The bound grows at least linearly with the step, so scaling by gap/reach converges from above.
            step *= 0.95f * gap / reach;
        }

        return step;
    }

    private bool IsClosing(int i, int c, in FreeTrajectory trajectory, float tau, float d, float colliderTime)
    {
        const float Probe = 1e-4f;
        trajectory.PoseAt(tau + Probe, out Affine later);
        float dLater = Distance(i, c, later, colliderTime + Probe, out _, out _);
        return dLater < d;
    }

    /// <summary>Signed distance from body <paramref name="i"/> at <paramref name="pose"/> to collider <paramref name="c"/> at local step time <paramref name="colliderTime"/>.</summary>
    private float Distance(int i, int c, in Affine pose, float colliderTime, out Vector3 point, out Vector3 normal)
    {
        ref readonly ColliderState collider = ref _colliders[c];
        Vector3 offset = collider.Velocity * colliderTime;
        switch (collider.Kind)
        {
            case ColliderKind.HalfSpace:
            {
                normal = collider.Normal;
                Vector3 deepest = ShapeSupport.SupportWorld(_shape[i].Shape, pose, -normal);
                float d = Vector3.Dot(deepest - (collider.Position + offset), normal);
                point = deepest - d * normal;
                return d;
            }

            default:
            {
                var body = new MappedShape(_shape[i].Shape, pose);
                Affine colliderPose = Affine.FromRotationScale(collider.Orientation, Vector3.One, collider.Position + offset);
                var solid = new MappedShape(collider.Shape, colliderPose);
                Simplex simplex = default;
                DistanceResult r = Gjk.Distance(body, solid, ref simplex);
                if (!r.Overlap)
                {
                    normal = r.Normal;
                    point = r.PointB;
                    return r.Distance;
                }

                // Overlapping (a recovery case: the game placed the body inside, or float round-off): the separating
                // direction and depth come from the expanding polytope.
                PenetrationResult p = Epa.Penetration(body, solid, simplex);
                normal = p.Normal;
                point = p.PointB;
                return -p.Depth;
            }
        }
    }

    private void InsertColliderProxy(int index)
    {
        _ = index;
    }

    private void RemoveColliderProxy(int index)
    {
        _ = index;
    }

    private void UpdateColliderProxy(int index)
    {
        _ = index;
    }
}
