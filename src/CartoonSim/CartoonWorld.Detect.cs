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

    /// <summary>
    /// How much deeper than the current gap (m) one advancement step may reach before bisection takes over: walls
    /// thinner than twice this could be stepped through; anything thicker, at any speed, cannot.
    /// </summary>
    private const float ProbeSlack = 2e-3f;

    /// <summary>Iteration cap of the conservative advancement for one body against one collider.</summary>
    private const int MaxAdvanceIterations = 256;

    private double _stepStart;

    /// <summary>Finds the earliest impact of free-flying body <paramref name="i"/> in [t, end].</summary>
    private bool FindImpact(StepLane lane, int i, double t, double end, out Impact impact)
    {
        impact = default;
        if (_colliderCount == 0)
        {
            return false;
        }

        FreeTrajectory trajectory = MakeTrajectory(i);
        float horizon = (float)(end - t);
        bool found = false;
        // Without boxes or hulls there is no tree to query: every half-space is a candidate.
        int candidates = _tree.ProxyCount == 0 ? GatherHalfSpaces(lane) : GatherCandidates(lane, SweptBounds(trajectory, horizon));
        // One bound for the whole step: no point of the body gets further than this from where it starts.
        float reach = trajectory.MaxDisplacement(0f, horizon) + 2f * ContactTolerance;
        float radius = trajectory.BoundingRadius * MathF.Max(1f, trajectory.MaxStretch);
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (OutOfReach(c, trajectory.Center, radius, reach + (_colliders[c].Velocity.Length() * horizon)))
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
                };
            }
        }

        return found;
    }

    /// <summary>
    /// True when collider <paramref name="c"/> is certainly further than <paramref name="reach"/> from a body bounded by
    /// a sphere of <paramref name="radius"/> about <paramref name="center"/>: the cheap cull before any support query.
    /// </summary>
    private bool OutOfReach(int c, Vector3 center, float radius, float reach)
    {
        ref readonly ColliderState collider = ref _colliders[c];
        float gap;
        if (collider.Kind == ColliderKind.HalfSpace)
        {
            gap = Vector3.Dot(center - collider.Position, collider.Normal) - radius;
        }
        else
        {
            // Distance from the centre to the collider's bounds (which cover its travel over the step).
            Vector3 outside = Vector3.Max(Vector3.Max(collider.Bounds.Min - center, center - collider.Bounds.Max), Vector3.Zero);
            gap = outside.Length() - radius;
        }

        return gap > reach;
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
    private bool Advance<T>(int i, int c, in T trajectory, double t, float horizon, out float toi, out Vector3 point, out Vector3 normal, out float separation)
        where T : struct, IBodyTrajectory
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
                // A long step that may close the gap by up to ProbeSlack more than it is: it cannot carry the body
                // through anything thicker than 2 ProbeSlack, and where it ends in contact the first touch lies
                // inside it and is found by bisection. Far from contact this is plain conservative advancement.
                if (tau == 0f && trajectory.MaxDisplacement(0f, horizon) + colliderSpeed * horizon <= d - 0.5f * ContactTolerance)
                {
                    // Nothing of the body can reach the collider within the horizon: the common case for far walls.
                    break;
                }

                float step = SafeStep(in trajectory, tau, horizon, d + ProbeSlack, colliderSpeed);
                float next = MathF.Min(tau + step, horizon);
                trajectory.PoseAt(next, out Affine probe);
                float dNext = Distance(i, c, probe, (float)(t - _stepStart) + next, out Vector3 pointNext, out Vector3 normalNext);
                if (dNext > ContactTolerance)
                {
                    tau = next;
                }
                else
                {
                    float lo = tau;
                    float hi = next;
                    point = pointNext;
                    normal = normalNext;
                    float dHi = dNext;
                    // Invariant: d(lo) > tolerance >= d(hi). Stop once d(hi) lies inside the skin (no penetration).
                    for (int b = 0; b < 40 && !(dHi >= 0f && dHi <= ContactTolerance) && hi - lo > 1e-9f; b++)
                    {
                        float mid = 0.5f * (lo + hi);
                        trajectory.PoseAt(mid, out Affine m);
                        float dMid = Distance(i, c, m, (float)(t - _stepStart) + mid, out Vector3 pm, out Vector3 nm);
                        if (dMid > ContactTolerance)
                        {
                            lo = mid;
                        }
                        else
                        {
                            hi = mid;
                            dHi = dMid;
                            point = pm;
                            normal = nm;
                        }
                    }

                    if (IsClosing(i, c, in trajectory, hi, dHi, (float)(t - _stepStart) + hi))
                    {
                        toi = hi;
                        separation = dHi;
                        return true;
                    }

                    tau = hi;
                }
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
    private static float SafeStep<T>(in T trajectory, float tau, float horizon, float gap, float colliderSpeed)
        where T : struct, IBodyTrajectory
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

    private bool IsClosing<T>(int i, int c, in T trajectory, float tau, float d, float colliderTime)
        where T : struct, IBodyTrajectory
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

    /// <summary>
    /// Pushes a body that the game created, moved or re-velocitied (its stretch and alignment change at once) out of
    /// any collider it overlaps, along the separating normal, before it is stepped: bodies never start a step inside.
    /// </summary>
    private void Depenetrate(StepLane lane, int i)
    {
        for (int pass = 0; pass < 4; pass++)
        {
            ref MotionState m = ref _motion[i];
            Affine pose = Affine.FromRotationScale(_deform[i].Orientation, Model.Stretch.Scale(_deform[i].Stretch, _deformation), m.Center);
            int candidates = GatherCandidates(lane, Aabb.OfMapped(_shape[i].Shape, pose).Expand(ContactTolerance));
            bool moved = false;
            for (int k = 0; k < candidates; k++)
            {
                int c = lane.Candidates[k];
                float d = Distance(i, c, pose, 0f, out _, out Vector3 normal);
                if (d < 0f)
                {
                    if (_deformation == DeformationMode.Planar)
                    {
                        normal = InPlane(normal);
                    }

                    pose.T -= (d - 0.5f * ContactTolerance) * normal;
                    moved = true;
                }
            }

            m.Center = pose.T;
            if (!moved)
            {
                break;
            }
        }

        Rebase(i);
    }

    private void InsertColliderProxy(int index)
    {
        ref ColliderState c = ref _colliders[index];
        if (c.Kind == ColliderKind.HalfSpace)
        {
            // Half-spaces are unbounded: they are kept in a short list that every query tests.
            if (_halfSpaceCount == _halfSpaces.Length)
            {
                Array.Resize(ref _halfSpaces, _halfSpaces.Length * 2);
            }

            _halfSpaces[_halfSpaceCount++] = index;
            return;
        }

        c.Bounds = ColliderBounds(index, Vector3.Zero);
        c.Proxy = _tree.CreateProxy(c.Bounds, index);
    }

    private void RemoveColliderProxy(int index)
    {
        ref ColliderState c = ref _colliders[index];
        if (c.Kind == ColliderKind.HalfSpace)
        {
            for (int k = 0; k < _halfSpaceCount; k++)
            {
                if (_halfSpaces[k] == index)
                {
                    _halfSpaces[k] = _halfSpaces[--_halfSpaceCount];
                    break;
                }
            }

            return;
        }

        _tree.DestroyProxy(c.Proxy);
        c.Proxy = -1;
    }

    /// <summary>Refits a kinematic collider's proxy to cover its sweep over the coming step.</summary>
    private void UpdateColliderProxy(int index)
    {
        ref ColliderState c = ref _colliders[index];
        if (c.Proxy >= 0)
        {
            Vector3 travel = c.TargetPosition - c.Position;
            c.Bounds = ColliderBounds(index, travel);
            _tree.MoveProxy(c.Proxy, c.Bounds, travel);
        }
    }

    /// <summary>The collider's bounds at the start of the step, extended by <paramref name="travel"/>.</summary>
    private Aabb ColliderBounds(int index, Vector3 travel)
    {
        ref readonly ColliderState c = ref _colliders[index];
        Aabb box = Aabb.OfMapped(c.Shape, Affine.FromRotationScale(c.Orientation, Vector3.One, c.Position));
        box.Min += Vector3.Min(travel, Vector3.Zero);
        box.Max += Vector3.Max(travel, Vector3.Zero);
        return box;
    }

    /// <summary>
    /// Fills the lane's candidate buffer with the colliders that may touch a body: every half-space,
    /// plus the tree's colliders whose bounds overlap <paramref name="bounds"/>. O(log M + k), not O(M).
    /// </summary>
    private int GatherCandidates(StepLane lane, in Aabb bounds)
    {
        var gather = new CandidateGather { Lane = lane };
        _tree.Query(bounds, ref gather);
        int count = gather.Count;
        for (int k = 0; k < _halfSpaceCount; k++)
        {
            lane.AddCandidate(ref count, _halfSpaces[k]);
        }

        return count;
    }

    private int GatherHalfSpaces(StepLane lane)
    {
        int count = 0;
        for (int k = 0; k < _halfSpaceCount; k++)
        {
            lane.AddCandidate(ref count, _halfSpaces[k]);
        }

        return count;
    }

    /// <summary>Bounds of everything a free-flying body can cover from local time 0 to <paramref name="horizon"/>.</summary>
    private static Aabb SweptBounds(in FreeTrajectory trajectory, float horizon)
    {
        Vector3 c0 = trajectory.Center;
        Vector3 c1 = Model.Ballistic.Position(trajectory.Center, trajectory.Velocity, trajectory.Gravity, horizon);
        Vector3 min = Vector3.Min(c0, c1);
        Vector3 max = Vector3.Max(c0, c1);
        // Per axis the path is a parabola: its extreme lies at the vertex when that falls inside the interval.
        for (int axis = 0; axis < 3; axis++)
        {
            float g = trajectory.Gravity[axis];
            if (g != 0f)
            {
                float tv = -trajectory.Velocity[axis] / g;
                if (tv > 0f && tv < horizon)
                {
                    float x = trajectory.Center[axis] + trajectory.Velocity[axis] * tv + 0.5f * g * tv * tv;
                    min[axis] = MathF.Min(min[axis], x);
                    max[axis] = MathF.Max(max[axis], x);
                }
            }
        }

        // In free space the stretch never exceeds s_max and the lateral scale never exceeds 1.
        float reach = trajectory.BoundingRadius * MathF.Max(1f, trajectory.MaxStretch) + 4f * ContactTolerance;
        return new Aabb(min - new Vector3(reach), max + new Vector3(reach));
    }

    private DynamicTree _tree = new(margin: 0.05f, capacity: 64);
    private int[] _halfSpaces = new int[8];
    private int _halfSpaceCount;

    /// <summary>Collects tree hits into the world's candidate buffer without allocating.</summary>
    private struct CandidateGather : ITreeQueryCallback
    {
        public StepLane Lane;
        public int Count;

        public bool QueryCallback(int proxyId, int userData)
        {
            Lane.AddCandidate(ref Count, userData);
            return true;
        }
    }
}
