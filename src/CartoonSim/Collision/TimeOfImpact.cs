using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Shapes;

namespace CartoonSim.Collision;

/// <summary>A body's motion over a time interval, as the time-of-impact search samples it.</summary>
internal interface ITrajectory
{
    /// <summary>The body's pose (world = M * local + T) at time <paramref name="t"/>.</summary>
    void PoseAt(float t, out Affine pose);

    /// <summary>
    /// An upper bound, in metres, on how far ANY point of the body moves from its position at <paramref name="t0"/>
    /// at any time in [t0, t1] (translation, rotation and stretch together). Must be non-decreasing in t1.
    /// </summary>
    float MaxDisplacement(float t0, float t1);
}

/// <summary>Which kind of collider a <see cref="TimeOfImpactCollider"/> holds.</summary>
internal enum ColliderKind : byte
{
    /// <summary>A half-space (<see cref="TimeOfImpactCollider.Plane"/>).</summary>
    HalfSpace = 0,
    /// <summary>A convex shape under an affine pose.</summary>
    Shape = 1,
}

/// <summary>
/// A collider for the time-of-impact search: static, or kinematic moving linearly (pose at time t = the pose at
/// t = 0 translated by Velocity · t, on the same clock as the trajectory).
/// </summary>
internal struct TimeOfImpactCollider
{
    /// <summary>Half-space or shape.</summary>
    public ColliderKind Kind;
    /// <summary>The half-space at t = 0 (for <see cref="ColliderKind.HalfSpace"/>).</summary>
    public HalfSpace Plane;
    /// <summary>The shape (for <see cref="ColliderKind.Shape"/>).</summary>
    public ShapeDef Shape;
    /// <summary>The shape's pose at t = 0.</summary>
    public Affine Pose;
    /// <summary>Linear velocity in m/s (zero for static colliders).</summary>
    public Vector3 Velocity;

    /// <summary>A half-space collider, optionally moving.</summary>
    public static TimeOfImpactCollider FromPlane(in HalfSpace plane, Vector3 velocity = default) =>
        new() { Kind = ColliderKind.HalfSpace, Plane = plane, Velocity = velocity };

    /// <summary>A shape collider (box, hull, sphere, ...) at <paramref name="pose"/>, optionally moving.</summary>
    public static TimeOfImpactCollider FromShape(in ShapeDef shape, in Affine pose, Vector3 velocity = default) =>
        new() { Kind = ColliderKind.Shape, Shape = shape, Pose = pose, Velocity = velocity };
}

/// <summary>How a time-of-impact search ended.</summary>
internal enum ImpactState : byte
{
    /// <summary>No contact in [t0, t1]; Time = t1.</summary>
    Separated = 0,
    /// <summary>Contact reached: separation at Time is within [skin/2, 2 skin] (or the fallback's time tolerance was met).</summary>
    Hit = 1,
    /// <summary>Already touching or overlapping at t0; Distance is the signed separation (negative = depth).</summary>
    Overlapping = 2,
}

/// <summary>Outcome of <see cref="TimeOfImpact.Solve"/>.</summary>
internal struct TimeOfImpactResult
{
    /// <summary>True for <see cref="ImpactState.Hit"/> and <see cref="ImpactState.Overlapping"/>.</summary>
    public bool Hit;
    /// <summary>How the search ended.</summary>
    public ImpactState State;
    /// <summary>The returned time: the time of impact, t0 when overlapping, t1 when separated.</summary>
    public float Time;
    /// <summary>Closest point on the collider's surface at Time (world).</summary>
    public Vector3 Point;
    /// <summary>Unit contact normal from the collider toward the body at Time.</summary>
    public Vector3 Normal;
    /// <summary>Signed separation at Time in metres: positive when apart, negative penetration depth when overlapping.</summary>
    public float Distance;
    /// <summary>Distance evaluations used.</summary>
    public int Iterations;
}

/// <summary>
/// Time of impact of a moving, turning, stretching body against a static or linearly moving collider, by
/// conservative advancement: at each time t the separation d is computed (GJK, or analytically for a half-space) and
/// time advances by the largest step h whose displacement bound, trajectory.MaxDisplacement(t, t+h) + |collider
/// velocity| · h, stays under d - skin. No point can cover more than the bound, so the body never passes through a
/// collider, however thin or fast: the search cannot tunnel.
/// Tolerances: a hit is reported at the first time found with separation in [skin/2, 2·skin] (skin defaults to
/// <see cref="LinearSlop"/> = 1e-4 m; advancement itself lands at >= skin, the lower half-skin only absorbs
/// rounding), so it is never penetrating and precedes the true contact by at most 2·skin / approach speed. If <see cref="MaxIterations"/> steps do not converge (grazing motion or a loose bound),
/// the remaining interval is marched in safe-or-1/64 steps and the crossing bisected with a distance sign test to
/// <see cref="TimeTolerance"/> = 1e-5 s. Allocation free.
/// </summary>
internal static class TimeOfImpact
{
    /// <summary>Default skin in metres: the separation the search aims to leave at the time of impact.</summary>
    public const float LinearSlop = 1e-4f;

    /// <summary>Time resolution of the fallback bisection, in seconds.</summary>
    public const float TimeTolerance = 1e-5f;

    /// <summary>Conservative-advancement step cap before the fallback takes over.</summary>
    public const int MaxIterations = 100;

    private const int MarchSteps = 64;

    /// <summary>
    /// First time in [<paramref name="t0"/>, <paramref name="t1"/>] at which <paramref name="bodyShape"/>, moving
    /// along <paramref name="trajectory"/>, comes within 2·<paramref name="skin"/> of <paramref name="collider"/>.
    /// </summary>
    public static TimeOfImpactResult Solve<TTrajectory>(in ShapeDef bodyShape, ref TTrajectory trajectory,
        in TimeOfImpactCollider collider, float t0, float t1, float skin = LinearSlop)
        where TTrajectory : struct, ITrajectory
    {
        var query = new Query<TTrajectory>(bodyShape, collider, t0);
        float target = 2f * skin;

        // Already touching at t0: report it, with the penetration depth if overlapping, so the caller can recover.
        Sample s = query.Evaluate(ref trajectory, t0, withPenetration: true);
        int evaluations = 1;
        if (s.Distance <= target)
        {
            return Finish(s, s.Distance < 0f || s.Overlap ? ImpactState.Overlapping : ImpactState.Hit, evaluations);
        }

        float colliderSpeed = collider.Velocity.Length();
        float t = t0;
        for (int iteration = 0; iteration < MaxIterations; ++iteration)
        {
            if (t >= t1)
            {
                return Finish(s, ImpactState.Separated, evaluations);
            }

            float h = SafeStep(ref trajectory, colliderSpeed, t, t1 - t, s.Distance - skin);
            float next = h >= t1 - t ? t1 : t + h;
            if (!(next > t))
            {
                break; // the step underflows the clock: stalled
            }

            Sample n = query.Evaluate(ref trajectory, next, withPenetration: false);
            ++evaluations;
            if (n.Distance <= target)
            {
                if (n.Distance >= 0.5f * skin && !n.Overlap)
                {
                    return Finish(n, ImpactState.Hit, evaluations);
                }

                // The caller's bound was violated (or rounding): recover the crossing by bisection from the safe side.
                return Bisect(ref query, ref trajectory, s, n, skin, evaluations);
            }

            s = n;
            t = next;
        }

        return March(ref query, ref trajectory, s, t1, skin, colliderSpeed, evaluations);
    }

    // Largest h in (0, span] with bound(h) <= available, to a 1% relative resolution (the bound is monotone in h).
    private static float SafeStep<TTrajectory>(ref TTrajectory trajectory, float colliderSpeed, float t, float span, float available)
        where TTrajectory : struct, ITrajectory
    {
        float whole = trajectory.MaxDisplacement(t, t + span) + colliderSpeed * span;
        if (whole <= available)
        {
            return span;
        }

        float lo = 0f, hi = span;
        // A convex bound with bound(0) = 0 lies under its chord, so the linear guess is usually safe and close.
        float guess = span * (available / whole);
        if (trajectory.MaxDisplacement(t, t + guess) + colliderSpeed * guess <= available)
        {
            lo = guess;
        }
        else
        {
            hi = guess;
        }

        for (int i = 0; i < 48 && hi - lo > 0.01f * hi; ++i)
        {
            float mid = 0.5f * (lo + hi);
            if (trajectory.MaxDisplacement(t, t + mid) + colliderSpeed * mid <= available)
            {
                lo = mid;
            }
            else
            {
                hi = mid;
            }
        }

        return lo;
    }

    // Fallback after the iteration cap: march forward in steps of max(safe step, interval / 64), bisecting the first
    // step that ends within the skin.
    private static TimeOfImpactResult March<TTrajectory>(ref Query<TTrajectory> query, ref TTrajectory trajectory,
        Sample safe, float t1, float skin, float colliderSpeed, int evaluations)
        where TTrajectory : struct, ITrajectory
    {
        float minimumStep = (t1 - safe.Time) / MarchSteps;
        while (safe.Time < t1)
        {
            float h = MathF.Max(SafeStep(ref trajectory, colliderSpeed, safe.Time, t1 - safe.Time, safe.Distance - skin), minimumStep);
            float next = h >= t1 - safe.Time ? t1 : safe.Time + h;
            if (!(next > safe.Time))
            {
                break;
            }

            Sample n = query.Evaluate(ref trajectory, next, withPenetration: false);
            ++evaluations;
            if (n.Distance <= 2f * skin)
            {
                if (n.Distance >= 0.5f * skin && !n.Overlap)
                {
                    return Finish(n, ImpactState.Hit, evaluations);
                }

                return Bisect(ref query, ref trajectory, safe, n, skin, evaluations);
            }

            safe = n;
        }

        return Finish(safe, ImpactState.Separated, evaluations);
    }

    // Bisection with a distance sign test on [safe, unsafe]: safe has separation > 2 skin, unsafe < skin/2 or
    // overlapping. Ends at a time with separation in [skin/2, 2 skin], or at the safe end within TimeTolerance.
    private static TimeOfImpactResult Bisect<TTrajectory>(ref Query<TTrajectory> query, ref TTrajectory trajectory,
        Sample safe, Sample unsafeSample, float skin, int evaluations)
        where TTrajectory : struct, ITrajectory
    {
        float lo = safe.Time, hi = unsafeSample.Time;
        for (int i = 0; i < 64 && hi - lo > TimeTolerance; ++i)
        {
            float mid = 0.5f * (lo + hi);
            if (!(mid > lo && mid < hi))
            {
                break;
            }

            Sample m = query.Evaluate(ref trajectory, mid, withPenetration: false);
            ++evaluations;
            if (m.Overlap || m.Distance < 0.5f * skin)
            {
                hi = mid;
            }
            else if (m.Distance > 2f * skin)
            {
                lo = mid;
                safe = m;
            }
            else
            {
                return Finish(m, ImpactState.Hit, evaluations);
            }
        }

        return Finish(safe, ImpactState.Hit, evaluations);
    }

    private static TimeOfImpactResult Finish(in Sample s, ImpactState state, int evaluations) => new()
    {
        Hit = state != ImpactState.Separated,
        State = state,
        Time = s.Time,
        Point = s.Point,
        Normal = s.Normal,
        Distance = s.Distance,
        Iterations = evaluations,
    };

    private struct Sample
    {
        public float Time;
        public float Distance; // signed; 0 for a GJK overlap unless the penetration was asked for
        public bool Overlap;
        public Vector3 Point;
        public Vector3 Normal;
    }

    // Distance evaluation with every position taken relative to the body's centre at t0: float GJK resolves
    // separations relative to the coordinates' magnitude, and the skin is 1e-4 m.
    private readonly struct Query<TTrajectory>
        where TTrajectory : struct, ITrajectory
    {
        private readonly ShapeDef _body;
        private readonly TimeOfImpactCollider _collider;
        private readonly Vector3 _origin;

        public Query(in ShapeDef body, in TimeOfImpactCollider collider, float t0)
        {
            _body = body;
            _collider = collider;
            _origin = collider.Kind == ColliderKind.Shape ? collider.Pose.T + collider.Velocity * t0 : Vector3.Zero;
        }

        public Sample Evaluate(ref TTrajectory trajectory, float t, bool withPenetration)
        {
            trajectory.PoseAt(t, out Affine pose);
            var sample = new Sample { Time = t };
            if (_collider.Kind == ColliderKind.HalfSpace)
            {
                var plane = new HalfSpace(_collider.Plane.Normal, _collider.Plane.Offset + Vector3.Dot(_collider.Plane.Normal, _collider.Velocity) * t);
                float d = PlaneDistance.Signed(new MappedShape(_body, pose), plane, out Vector3 p);
                sample.Distance = d;
                sample.Overlap = d <= 0f;
                sample.Normal = plane.Normal;
                sample.Point = p - d * plane.Normal;
                return sample;
            }

            // Relative frame: the collider's position at t0 is the origin.
            pose.T -= _origin;
            Affine colliderPose = _collider.Pose;
            colliderPose.T = colliderPose.T + _collider.Velocity * t - _origin;
            var a = new MappedShape(_body, pose);
            var b = new MappedShape(_collider.Shape, colliderPose);
            Simplex simplex = default;
            DistanceResult r = Gjk.Distance(a, b, ref simplex);
            if (!r.Overlap)
            {
                sample.Distance = r.Distance;
                sample.Normal = r.Normal;
                sample.Point = r.PointB + _origin;
                return sample;
            }

            sample.Overlap = true;
            if (withPenetration)
            {
                PenetrationResult p = Epa.Penetration(a, b, simplex);
                sample.Distance = -p.Depth;
                sample.Normal = p.Normal;
                sample.Point = p.PointB + _origin;
            }
            else
            {
                sample.Distance = 0f;
                sample.Normal = Vector3.Zero;
                sample.Point = r.PointB + _origin;
            }

            return sample;
        }
    }
}
