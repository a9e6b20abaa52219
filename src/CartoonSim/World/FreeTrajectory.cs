using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.Shapes;

namespace CartoonSim.World;

/// <summary>
/// A body's free-space pose as a function of local time from a start state (paper §3.2): ballistic centre, stretch from
/// speed, principal axis turned onto the velocity by minimal rotation from the start orientation (with the forward-sign
/// flip), and, right after a take-off, held out of the plane it left (<see cref="LiftState"/>).
/// </summary>
internal struct FreeTrajectory : IBodyTrajectory
{
    public Double3 Origin;
    public Vector3 Velocity;
    public Vector3 Gravity;
    public Quaternion Orientation;
    public float ForwardSign;
    public float MaxStretch;
    public float StretchRate;
    public float BoundingRadius;
    public DeformationMode Deformation;
    public ShapeDef Shape;

    /// <summary>The orientation does not follow the path (a straight slide keeps its axis on its line, a held axis stays off it): nothing turns.</summary>
    public bool FixedOrientation;

    /// <summary>
    /// Take-off lift: the plane (a point relative to <see cref="Origin"/> at tau 0, its velocity and normal) and the way
    /// the centre is moved per metre of overlap (<see cref="LiftState.Direction"/>: its dot with the normal is 1).
    /// </summary>
    public bool Lift;
    public Vector3 LiftPoint;
    public Vector3 LiftVelocity;
    public Vector3 LiftNormal;
    public Vector3 LiftDirection;

    /// <summary>
    /// The lift's plane turns with its collider: at <see cref="LiftAngularVelocity"/> (rad/s, world; zero for a collider
    /// that does not turn) about <see cref="LiftPivot"/> (the collider's centre relative to <see cref="Origin"/> at tau 0,
    /// moving at <see cref="LiftVelocity"/>). No point the lift reads lies further than <see cref="LiftTurnArm"/> from
    /// that centre, so the plane under the body moves by at most the turn times that arm.
    /// </summary>
    public Vector3 LiftAngularVelocity;
    public Vector3 LiftPivot;
    public float LiftTurnArm;

    /// <summary>
    /// The box or hull the lift holds the body out of (an index into <see cref="LiftWorld"/>'s colliders, -1 for the plane
    /// itself) and the world time at tau 0: the lift is the pose's depth into that collider along
    /// <see cref="LiftDirection"/> (<see cref="CartoonWorld.LiftColliderDepth"/>), never more than its depth into the plane.
    /// </summary>
    public int LiftCollider;
    public double LiftStart;
    public CartoonWorld? LiftWorld;

    /// <summary>How far a point of the body may be from the unlifted centre, in reaches: 1, or 1 + |LiftDirection| while lifted (the lift is at most one reach of overlap).</summary>
    public readonly float LiftReachFactor => Lift ? LiftState.ReachFactor(LiftNormal, LiftDirection) : 1f;

    /// <summary>
    /// A freed squash's relax (<see cref="RelaxState"/>): the stretch goes from <see cref="RelaxFrom"/> to the free
    /// stretch of the speed, <see cref="RelaxElapsed"/> seconds into its <see cref="RelaxDuration"/> at tau 0.
    /// </summary>
    public bool Relax;
    public float RelaxFrom;
    public double RelaxElapsed;
    public float RelaxDuration;

    /// <summary>
    /// <see cref="ShapeChange"/> over [0, horizon], kept once computed (<see cref="KeepBound"/>): the
    /// reach cull and every search's first advancement step ask for that interval, and its turn bound (an arc cosine or
    /// an arc tangent) is the dearest part of a motion bound. The same value the computation gives.
    /// </summary>
    private double _boundHorizon;
    private float _boundShapeChange;
    private bool _hasBound;

    /// <summary>Computes and keeps the shape-change bound over [0, <paramref name="horizon"/>].</summary>
    public void KeepBound(double horizon)
    {
        _hasBound = false;
        _boundShapeChange = ShapeChange(0.0, horizon);
        _boundHorizon = horizon;
        _hasBound = true;
    }

    public readonly float Reach => BoundingRadius * MathF.Max(MathF.Max(1f, MaxStretch), Relax ? Stretch.MaxLateral(MathF.Min(RelaxFrom, 1f), Deformation) : 1f);

    /// <summary>The stretch at local time tau for the free-space stretch <paramref name="free"/> there (the relax applied).</summary>
    private readonly float StretchAt(double tau, float free) => Relax ? RelaxState.Blend(RelaxFrom, free, RelaxState.Weight(RelaxElapsed + tau, RelaxDuration)) : free;

    /// <summary>
    /// True when the axis may be held somewhere in [0, <paramref name="horizon"/>] on a steep path (a superset, checked
    /// within <see cref="Alignment.HoldSpeed"/> of the apex along gravity): a stretch that starts where the velocity itself
    /// is under the hold speed near the apex keeps its orientation (<see cref="Alignment.Align"/>), and the axis snaps
    /// onto the lean as it leaves that band (one that starts faster follows the lean through it). No jump time reports that snap and <see cref="MaxApproach"/> does not bound it (before the apex's
    /// lean took its vertical limit, a body set moving sideways at its apex, squashed upright on a floor, swung from
    /// along its velocity to upright there and dug 6.5 cm in), so a search over such a horizon must check the pose at its
    /// end rather than trust the bound to the horizon.
    /// </summary>
    public readonly bool MayHoldAxis(double horizon)
    {
        if (FixedOrientation || !Alignment.HasDirection(Gravity))
        {
            return false;
        }

        float g = Gravity.Length();
        Vector3 down = Gravity / g;
        float along0 = Vector3.Dot(Velocity, down);
        Vector3 across = Velocity - along0 * down;
        float steep = Alignment.SteepSpeed(g);
        if (!(across.LengthSquared() < steep * steep))
        {
            // Not steep: the axis follows the velocity itself, held only by a held body's jump time.
            return false;
        }

        // The speed along gravity grows linearly; its smallest magnitude over the horizon is at an end or 0 at the apex.
        float along1 = along0 + g * (float)horizon;
        float least = (along0 < 0f) == (along1 < 0f) ? MathF.Min(MathF.Abs(along0), MathF.Abs(along1)) : 0f;
        return !(least >= Alignment.HoldSpeed);
    }

    public readonly double JumpTime
    {
        get
        {
            float speed = Velocity.Length();
            if (speed >= Alignment.HoldSpeed || Gravity == Vector3.Zero)
            {
                return double.PositiveInfinity;
            }

            // |v0 + g u| = hold: the larger root of |g|² u² + 2 (v0·g) u + |v0|² - hold² = 0.
            double gg = Gravity.LengthSquared();
            double vg = Vector3.Dot(Velocity, Gravity);
            if (!(gg > 0.0))
            {
                // A gravity of 1e-30 has a square that underflows in float (0 / 0 would make the time NaN and stall every
                // search): in double.
                double gx = Gravity.X, gy = Gravity.Y, gz = Gravity.Z;
                gg = (gx * gx) + (gy * gy) + (gz * gz);
                vg = (Velocity.X * gx) + (Velocity.Y * gy) + (Velocity.Z * gz);
            }

            double c = (double)speed * speed - (double)Alignment.HoldSpeed * Alignment.HoldSpeed;
            double disc = vg * vg - gg * c;
            return (-vg + Math.Sqrt(Math.Max(disc, 0.0))) / gg;
        }
    }

    public readonly Vector3 VelocityAt(double tau) => Velocity + Gravity * (float)tau;

    public readonly Vector3 CenterVelocity(double tau) => VelocityAt(tau);

    public readonly Vector3 CenterVelocity(double tau, in TrajectoryPose at, in TrajectoryPose after) => VelocityAt(tau);

    public readonly Vector3 ShapeShiftVelocity(double tau, in TrajectoryPose at, in TrajectoryPose after) => Vector3.Zero;

    /// <summary>Centre offset from <see cref="Origin"/> at local time tau, in double.</summary>
    public readonly Double3 OffsetAt(double tau) =>
        new(Velocity.X * tau + 0.5 * Gravity.X * tau * tau, Velocity.Y * tau + 0.5 * Gravity.Y * tau * tau, Velocity.Z * tau + 0.5 * Gravity.Z * tau * tau);

    public readonly void PoseAt(double tau, out TrajectoryPose pose)
    {
        Vector3 v = VelocityAt(tau);
        float s = StretchAt(tau, Stretch.FreeSpace(v.Length(), MaxStretch, StretchRate));
        Quaternion q = Orientation;
        float sign = ForwardSign;
        if (!FixedOrientation)
        {
            Alignment.AlignAlongPath(ref q, ref sign, Velocity, v, Gravity);
        }

        pose.Local = Affine.FromRotationScale(q, Stretch.Scale(s, Deformation), Vector3.Zero);
        Double3 offset = OffsetAt(tau);
        pose.Center = Origin + offset;
        if (Lift)
        {
            // Signed height of the lowest point above the plane left at take-off; lift by what is missing.
            LiftPlaneAt(tau, out Vector3 plane, out Vector3 normal, out Vector3 direction);
            float above = (float)Double3.Dot(offset, normal);
            // No point of the body lies further than bounding radius x s from its centre (s >= 1 in free space, lateral
            // <= 1): a centre that far above the plane (with the float error of the sum below covered) needs no lift,
            // and no support query.
            float span = MathF.Max(s, 1f) * BoundingRadius * 1.001f + 1e-6f;
            if (!(s >= 1f) || !(above - Vector3.Dot(plane, normal) > span + 1e-5f * (span + plane.Length())))
            {
                Vector3 deepest = ShapeSupport.SupportWorld(Shape, pose.Local, -normal);
                float height = above + Vector3.Dot(deepest - plane, normal);
                if (height < 0f)
                {
                    float lift = LiftWorld is null || LiftCollider < 0 ? -height : LiftWorld.LiftColliderDepth(Shape, pose.Center, pose.Local, LiftCollider, LiftStart + tau, direction, -height);
                    pose.Center = pose.Center + lift * direction;
                }
            }
        }
    }

    /// <summary>The lift's plane at local time tau: a point of it (relative to <see cref="Origin"/>), its normal and the lift's direction, turned with its collider.</summary>
    public readonly void LiftPlaneAt(double tau, out Vector3 point, out Vector3 normal, out Vector3 direction)
    {
        point = LiftPoint + (LiftVelocity * (float)tau);
        normal = LiftNormal;
        direction = LiftDirection;
        float rate = LiftAngularVelocity.Length();
        if (rate > 0f)
        {
            // The collider turns about its centre as it moves (its kinematic pose at any time): so do the plane's point,
            // its normal and the direction taken from it. Carried unturned, the plane was off the collider's by the turn
            // times the distance along it, and a body was met again at its take-off point the instant it left.
            Quaternion turn = Quaternion.CreateFromAxisAngle(LiftAngularVelocity / rate, (float)(rate * tau));
            point = LiftPivot + (LiftVelocity * (float)tau) + Vector3.Transform(LiftPoint - LiftPivot, turn);
            normal = Vector3.Transform(LiftNormal, turn);
            direction = Vector3.Transform(LiftDirection, turn);
        }
    }

    /// <summary>The orientation, forward sign and stretch at local time tau (the same rule as <see cref="PoseAt"/>).</summary>
    public readonly void DeformationAt(double tau, out Quaternion q, out float sign, out float stretch)
    {
        Vector3 v = VelocityAt(tau);
        stretch = StretchAt(tau, Stretch.FreeSpace(v.Length(), MaxStretch, StretchRate));
        q = Orientation;
        sign = ForwardSign;
        if (!FixedOrientation)
        {
            Alignment.AlignAlongPath(ref q, ref sign, Velocity, v, Gravity);
        }
    }

    public readonly float MaxApproach(Vector3 n, double t0, double t1)
    {
        // The centre's drop along n is exact (a parabola); the shape's change about the centre is bounded as a whole.
        float dt = (float)(t1 - t0);
        float approach = CenterDrop(n, t0, t1) + ShapeChange(t0, t1);
        if (Lift)
        {
            // The lift's overlap changes by at most what the free pose moves; the centre moves by that along LiftDirection.
            approach += MaxDisplacement(t0, t1) * MathF.Abs(Vector3.Dot(n, LiftDirection)) + MathF.Abs(Vector3.Dot(LiftVelocity, n)) * dt;
            approach += LiftTurnMove(dt);
        }

        return approach * 1.0001f + 1e-7f;
    }

    /// <summary>
    /// An upper bound (m/s) on how fast any point of the body moves about its centre at any time after the start: the
    /// axis turns no faster than <see cref="Alignment.MaxFreeTurnRate"/> (a path's velocity turns at g·a/|v|², at most
    /// g/a, under <see cref="Alignment.MaxApexTurnRate"/> off a steep path; a steep path's lean at most 16 times it) and
    /// the stretch changes no faster than k (s_max - 1) |g| (ds/d|v| is at most k (s_max - 1), and |v| changes at most
    /// at |g|), so no point moves faster than radius × (turn rate × max(1, s_max) + stretch rate). A pose that jumps
    /// (the start turn onto a new velocity at tau = 0 is in the pose there; a hold released at its jump time) is not
    /// motion and is not bounded by this.
    /// </summary>
    public readonly float MaxShapeSpeed
    {
        get
        {
            float turn = FixedOrientation ? 0f : Alignment.MaxFreeTurnRate * MathF.Max(1f, MaxStretch);
            float stretch = StretchRate * MathF.Abs(MaxStretch - 1f) * Gravity.Length();
            if (Relax)
            {
                // s = from + w (f - from): |ds/dt| <= |dw/dt| |f - from| + |df/dt|, with |dw/dt| <= 1.5 / duration and f
                // within [1, s_max]. Below 1 the lateral scale changes faster than s does (d(1/sqrt s) = -ds / (2 s^1.5),
                // d(1/s) = -ds / s^2), and it is then the largest scale a turn moves points by.
                float low = MathF.Min(RelaxFrom, 1f);
                float lateral = Deformation == DeformationMode.Volume ? 0.5f / (low * MathF.Sqrt(low)) : 1f / (low * low);
                float gap = MathF.Max(MathF.Abs(MathF.Max(MaxStretch, 1f) - RelaxFrom), MathF.Abs(1f - RelaxFrom));
                float largest = MathF.Max(MathF.Max(1f, MaxStretch), Stretch.MaxLateral(low, Deformation));
                turn = FixedOrientation ? 0f : Alignment.MaxFreeTurnRate * largest;
                stretch = MathF.Max(1f, lateral) * (1.5f / RelaxDuration * gap + stretch);
            }

            return BoundingRadius * (turn + stretch);
        }
    }

    /// <summary>
    /// An upper bound on how far any point of the body moves between local times t0 and t1: the centre's path length,
    /// plus what the shape's turn and change of stretch move its points about the centre.
    /// </summary>
    public readonly float MaxDisplacement(double t0, double t1)
    {
        Vector3 v0 = VelocityAt(t0);
        Vector3 v1 = VelocityAt(t1);
        // Speed along a parabola is convex in time, so its maximum over [t0, t1] is at an end.
        float maxSpeed = MathF.Max(v0.Length(), v1.Length());
        float bound = maxSpeed * (float)(t1 - t0) + ShapeChange(t0, t1);
        if (Lift)
        {
            // The overlap changes by at most what the free pose moves, and the centre by |LiftDirection| times that.
            bound *= LiftReachFactor;
            bound += LiftTurnMove((float)(t1 - t0));
        }

        return bound * 1.0001f + 1e-7f;
    }

    /// <summary>
    /// How far (m) at most the lifted centre moves in dt from the turn of the lift's plane: the plane under the body
    /// moves by at most the turn times the arm, so the overlap and its direction change by at most that times
    /// 1 + |direction| (zero for a collider that does not turn).
    /// </summary>
    private readonly float LiftTurnMove(float dt)
    {
        float rate = LiftAngularVelocity.Length();
        return rate > 0f ? rate * dt * LiftTurnArm * (1f + LiftDirection.Length()) * 2f : 0f;
    }

    /// <summary>How far the centre's parabola drops along unit <paramref name="n"/> at most between local times t0 and t1 (exact: its lowest point along n).</summary>
    public readonly float CenterDrop(Vector3 n, double t0, double t1)
    {
        float dt = (float)(t1 - t0);
        float vn = Vector3.Dot(VelocityAt(t0), n);
        float gn = Vector3.Dot(Gravity, n);
        float end = vn * dt + 0.5f * gn * dt * dt;
        float lowest = MathF.Min(0f, end);
        if (gn > 0f && vn < 0f)
        {
            float u = -vn / gn;
            if (u < dt)
            {
                lowest = MathF.Min(lowest, 0.5f * vn * u);
            }
        }

        return -lowest;
    }

    /// <summary>Bound on the displacement of any point about the centre: radius times (turn times largest scale, plus the stretch change).</summary>
    public readonly float ShapeChange(double t0, double t1)
    {
        if (_hasBound && t0 == 0.0 && t1 == _boundHorizon)
        {
            return _boundShapeChange;
        }

        Vector3 v0 = VelocityAt(t0);
        Vector3 v1 = VelocityAt(t1);
        float speed0 = v0.Length();
        float speed1 = v1.Length();
        float maxSpeed = MathF.Max(speed0, speed1);
        float tMin = (float)t0 + Ballistic.TimeOfMinSpeed(v0, Gravity, (float)(t1 - t0));
        float minSpeed = VelocityAt(tMin).Length();
        float sHigh = Stretch.FreeSpace(maxSpeed, MaxStretch, StretchRate);
        float sLow = Stretch.FreeSpace(minSpeed, MaxStretch, StretchRate);
        if (Relax)
        {
            // s = from + w (f - from) is bilinear in the relax's weight w (rising over [w0, w1]) and the free stretch f
            // (within [sLow, sHigh]): its range over the interval lies between the four corners. The axis scale moves
            // points by at most its range, the lateral scale (largest below s = 1) by its own.
            float w0 = RelaxState.Weight(RelaxElapsed + t0, RelaxDuration);
            float w1 = RelaxState.Weight(RelaxElapsed + t1, RelaxDuration);
            float a = RelaxState.Blend(RelaxFrom, sLow, w0), b = RelaxState.Blend(RelaxFrom, sHigh, w0);
            float c = RelaxState.Blend(RelaxFrom, sLow, w1), d = RelaxState.Blend(RelaxFrom, sHigh, w1);
            float hi = MathF.Max(MathF.Max(a, b), MathF.Max(c, d));
            float lo = MathF.Min(MathF.Min(a, b), MathF.Min(c, d));
            float latHi = Stretch.MaxLateral(lo, Deformation), latLo = Stretch.MaxLateral(hi, Deformation);
            float largest = MathF.Max(MathF.Max(hi, 1f), latHi);
            return (BoundingRadius * (largest * TurnAngle(t0, t1, v0, v1) + MathF.Max(hi - lo, latHi - latLo))) * 1.0001f + 1e-7f;
        }

        // In free space s >= 1, so no lateral scale exceeds 1 and the largest scale is sHigh; the lateral scale changes
        // by at most as much as s does (|d(1/s)| <= |ds| for s >= 1).
        return BoundingRadius * (sHigh * TurnAngle(t0, t1, v0, v1) + (sHigh - sLow));
    }

    /// <summary>
    /// An upper bound on the angle the principal axis turns between local times t0 and t1. The axis follows the line of
    /// travel (a sign flip turns nothing): along one parabola the direction sweeps monotonically in one plane, so the sweep
    /// is the angle between the ends, and angle &lt;= (pi/2) chord for angles up to pi (no trigonometry on this hot path);
    /// a vertical path keeps its line. A start axis not yet on the line of travel (a slow body held, then aligned when
    /// it moves) first turns onto it: that angle counts for the interval in which it happens. Bodies start aligned
    /// (<see cref="Alignment.AlignForStart"/>), so it is round-off.
    /// </summary>
    private readonly float TurnAngle(double t0, double t1, Vector3 v0, Vector3 v1)
    {
        if (FixedOrientation)
        {
            return 0f;
        }

        float speed = Velocity.Length();
        bool held = speed < Alignment.HoldSpeed;
        if (held && Gravity == Vector3.Zero)
        {
            // Held for ever: nothing turns.
            return 0f;
        }

        float turn = 0f;
        double alignAt = held ? JumpTime : 0.0;
        if (held ? t0 < alignAt && alignAt < t1 : t0 <= 0.0)
        {
            turn = InitialMisalignment(held ? VelocityAt(alignAt) : Velocity);
        }

        if (held && t1 <= alignAt)
        {
            // Still held over the whole interval.
            return 0f;
        }

        if (Gravity == Vector3.Zero)
        {
            return turn;
        }

        if (!Alignment.HasDirection(Gravity))
        {
            // Gravity too weak for a direction in float: the pose follows the velocity itself (Alignment.AlignAlongPath).
            Vector3 from = t0 < alignAt ? VelocityAt(alignAt) : v0;
            float f0 = from.Length(), f1 = v1.Length();
            return f0 > 0f && f1 > 0f ? turn + MathF.Min(MathF.PI, 0.5f * MathF.PI * (from / f0 - v1 / f1).Length()) : turn + MathF.PI;
        }

        Vector3 start = held ? VelocityAt(alignAt) : Velocity;
        float g = Gravity.Length();
        Vector3 down = Gravity / g;
        float steep = Alignment.SteepSpeed(g);
        Vector3 across = start - Vector3.Dot(start, down) * down;
        if (across.LengthSquared() < steep * steep)
        {
            // A steep path: the axis stays on a line leaning from the vertical by SteepTilt, which moves monotonically on
            // either side of the apex (and is upright at it).
            float a0 = Vector3.Dot(t0 < alignAt ? start : v0, down);
            float a1 = Vector3.Dot(v1, down);
            float window = Alignment.SteepWindowFrom(Orientation, down, Vector3.Dot(Velocity, down), across.Length(), g);
            float p0 = SteepTilt(a0, across.Length(), window), p1 = SteepTilt(a1, across.Length(), window);
            float lean = (a0 < 0f) == (a1 < 0f) ? MathF.Abs(p0 - p1) : p0 + p1;
            // (A margin for the float round-off of the poses' minimal rotations, vanishing with the interval.)
            return turn + lean * 1.001f + 1e-7f;
        }

        Vector3 cross = Vector3.Cross(start, Gravity);
        if (cross.LengthSquared() <= 1e-12f * start.LengthSquared() * Gravity.LengthSquared())
        {
            // A vertical path: the axis stays on the vertical line (the reversal flips the forward sign, not the body).
            return turn;
        }

        if (t0 < alignAt)
        {
            v0 = start;
        }

        float l0 = v0.Length();
        float l1 = v1.Length();
        return turn + MathF.Min(MathF.PI, 0.5f * MathF.PI * (v0 / l0 - v1 / l1).Length());
    }

    /// <summary>The lean (radians) of a steep path's axis from the vertical line at along-gravity speed <paramref name="along"/>.</summary>
    private static float SteepTilt(float along, float across, float window)
    {
        float u = MathF.Abs(along);
        float k = !(u < window) ? 1f : (u / window) * (u / window);
        return MathF.Atan2(across * k, u);
    }

    /// <summary>Angle between the start axis line and the line of <paramref name="direction"/> it turns onto (radians, at most pi/2).</summary>
    private readonly float InitialMisalignment(Vector3 direction)
    {
        float length = direction.Length();
        if (!(length > 0f))
        {
            return 0f;
        }

        Vector3 axis = Alignment.PrincipalAxis(Orientation);
        float cos = MathF.Min(1f, MathF.Abs(Vector3.Dot(axis, direction / length)));
        // The angle itself, with a margin for round-off (acos near 1 is ill-conditioned in float).
        return MathF.Acos(cos) + 2e-4f;
    }
}
