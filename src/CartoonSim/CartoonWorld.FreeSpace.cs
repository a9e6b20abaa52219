using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using CartoonSim.Collision;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.Shapes;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// Free space (paper §3.2): closed-form ballistic flight from the segment origin, stretch from speed, the principal
/// axis on the line of travel. The scalar evaluation here is the one definition of a free step: the SIMD pass repeats its
/// operations exactly, lane by lane.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Free-flight segments are re-based once their local time exceeds this (s)...</summary>
    internal const float RebaseSeconds = 30f;

    /// <summary>...or once the centre is this far from the segment origin along an axis (m), so float offsets stay exact to ~8 µm.</summary>
    internal const float RebaseDistance = 64f;

    /// <summary>
    /// Evaluates body <paramref name="i"/>'s ballistic segment at world time <paramref name="time"/>: centre, velocity,
    /// stretch and alignment, re-basing the segment when it grows old or long. Bit-identical to the SIMD pass.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void AdvanceFreeScalar(int i, double time)
    {
        float t = (float)(time - _ot[i]);
        float v0x = _ovx[i], v0y = _ovy[i], v0z = _ovz[i];
        float gx = _gravity.X, gy = _gravity.Y, gz = _gravity.Z;
        float ht = 0.5f * t;
        float dx = (v0x + ht * gx) * t;
        float dy = (v0y + ht * gy) * t;
        float dz = (v0z + ht * gz) * t;
        double cx = _ox[i] + dx, cy = _oy[i] + dy, cz = _oz[i] + dz;
        float vx = v0x + gx * t, vy = v0y + gy * t, vz = v0z + gz * t;
        _cx[i] = cx;
        _cy[i] = cy;
        _cz[i] = cz;
        float speed = MathF.Sqrt(vx * vx + vy * vy + vz * vz);
        float k = _stretchRate[i] * speed;
        _stretch[i] = (k * _maxStretch[i] + 1f) / (k + 1f);
        var q = new Quaternion(_qx[i], _qy[i], _qz[i], _qw[i]);
        float sign = _sign[i];
        if ((_body[i].Flags & BodyFlags.HoldAxis) == 0)
        {
            // (A held axis keeps its pose: such a body is never clear, so the SIMD pass never advances it.)
            Alignment.AlignAlongPath(ref q, ref sign, new Vector3(_vx[i], _vy[i], _vz[i]), new Vector3(vx, vy, vz), _gravity);
        }

        _qx[i] = q.X;
        _qy[i] = q.Y;
        _qz[i] = q.Z;
        _qw[i] = q.W;
        _sign[i] = sign;
        _vx[i] = vx;
        _vy[i] = vy;
        _vz[i] = vz;
        if (t > RebaseSeconds || MathF.Max(MathF.Abs(dx), MathF.Max(MathF.Abs(dy), MathF.Abs(dz))) > RebaseDistance)
        {
            _ox[i] = cx;
            _oy[i] = cy;
            _oz[i] = cz;
            _ovx[i] = vx;
            _ovy[i] = vy;
            _ovz[i] = vz;
            _ot[i] = time;
        }
    }

    /// <summary>Moves free body <paramref name="i"/> to world time <paramref name="time"/>, held out of its take-off plane while the lift is on.</summary>
    private void AdvanceFree(int i, double time)
    {
        AdvanceFreeScalar(i, time);
        if (_relax[i].Active)
        {
            // A freed squash relaxes toward the free stretch; once it has, its pose is the held-axis free pose.
            _stretch[i] = _relax[i].StretchAt(time, _stretch[i]);
            if (time >= _relax[i].End)
            {
                _relax[i].Active = false;
            }
        }

        if (_lift[i].Active)
        {
            float lift = LiftHeight(i, time);
            if (lift > 0f)
            {
                Vector3 n = SurfaceFrameAt(_lift[i].Surface, time).Rotate(_lift[i].Normal);
                SetCenter(i, CenterOf(i) + lift * LiftState.Direction(n, _gravity));
            }
        }
    }

    /// <summary>How far body <paramref name="i"/>'s free pose (centre as evaluated, unlifted) lies below its take-off plane at <paramref name="time"/> (m, 0 when clear).</summary>
    private float LiftHeight(int i, double time)
    {
        float s = _stretch[i];
        if (s >= 1f)
        {
            // No scale of a free pose exceeds s (s >= 1, lateral <= 1), so no point of the body lies further than
            // bounding radius x s from its centre: a centre that high above the plane leaves the whole body above it,
            // and the support query (and the pose's matrix) can be skipped. The same first term as below, so the
            // answer is the one the full test gives.
            ref readonly LiftState lift = ref _lift[i];
            SurfaceFrame f = SurfaceFrameAt(lift.Surface, time);
            Vector3 n = f.Rotate(lift.Normal);
            if ((float)Double3.Dot(CenterOf(i) - f.Origin, n) > _body[i].BoundingRadius * s * 1.001f + 1e-6f)
            {
                return 0f;
            }
        }

        return LiftHeight(i, CenterOf(i), LocalPoseOf(i), time, out _);
    }

    /// <summary>How far the free pose (<paramref name="center"/>, <paramref name="local"/>) of body <paramref name="i"/> lies below its take-off plane at <paramref name="time"/>, and the plane's normal.</summary>
    private float LiftHeight(int i, Double3 center, in Affine local, double time, out Vector3 n)
    {
        ref readonly LiftState lift = ref _lift[i];
        SurfaceFrame f = SurfaceFrameAt(lift.Surface, time);
        n = f.Rotate(lift.Normal);
        Vector3 deepest = ShapeSupport.SupportWorld(_shape[i], local, -n);
        float height = (float)Double3.Dot(center - f.Origin, n) + Vector3.Dot(deepest, n);
        if (!(height < 0f))
        {
            return 0f;
        }

        Vector3 direction = LiftState.Direction(n, _gravity);
        int c = LiftColliderOf(lift.Surface, direction);
        return c < 0 ? -height : LiftColliderDepth(_shape[i], center, local, c, time, direction, -height);
    }

    /// <summary>
    /// The box or hull a take-off lift off <paramref name="s"/> along <paramref name="direction"/> holds the body out of
    /// (docs/model.md, "Decision (take-off lift)"), or -1 where the lift holds it out of the plane itself: a half-space
    /// (its plane is the collider), a frame, and wherever the lift does not raise the centre (level, across gravity off a
    /// steep face, or down): only a lift that raises it gains energy, every metre it holds the body up kept when it ends.
    /// </summary>
    private int LiftColliderOf(in Surface s, Vector3 direction) =>
        s.Kind == SurfaceKind.Collider && !s.IsBody && Vector3.Dot(direction, _gravity) < 0f && SurfaceAlive(s)
        && _colliders[s.Index].Kind != ColliderKind.HalfSpace ? s.Index : -1;

    /// <summary>Passes of the lift's ray cast (conservative advancement back along the lift's direction).</summary>
    private const int LiftCastPasses = 24;

    /// <summary>The gap (m) the lift's ray cast stops within, a tenth of a contact tolerance; each pass aims at half of it (GJK reads a touch as an overlap).</summary>
    private const float LiftCastSkin = 0.1f * ContactTolerance;

    /// <summary>
    /// How far along <paramref name="direction"/> (per unit: its dot with the take-off normal is 1) the free pose
    /// (<paramref name="center"/>, <paramref name="local"/>) must move to leave collider <paramref name="c"/> as it is
    /// at <paramref name="time"/>: a ray cast of the Minkowski difference along the direction, from the pose moved by
    /// <paramref name="planeLift"/>, the lift out of the take-off plane (clear of the plane, so of the collider under
    /// it: the take-off normal's plane supports the convex collider), back toward the unlifted pose. Each pass moves it
    /// back by the gap over its closing rate along the gap's normal, which cannot cross the collider (the plane through
    /// the closest point of the collider with that normal separates them until then), aiming half a skin short, and
    /// stops within <see cref="LiftCastSkin"/> of it; 0 where the way back reaches the unlifted pose clear. Continuous
    /// in the pose where the body is in the collider through surfaces that face the direction (the take-off's side),
    /// the only side it can be left on: a tip swung past a corner's edge and below its plane, not in the collider, is
    /// not lifted (a diamond leaving a box's corner was carried 5 cm up by its flight's turn and flew on 0.49 J/kg
    /// above its energy: TakeOffTurnLiftTests).
    /// </summary>
    internal float LiftColliderDepth(in ShapeDef shape, Double3 center, in Affine local, int c, double time, Vector3 direction, float planeLift)
    {
        ColliderPoseAt(c, time, out Double3 position, out Quaternion orientation);
        Vector3 relative = (position - center).ToVector3();
        var body = new MappedShape(shape, local);
        float t = planeLift;
        float kept = planeLift;
        for (int pass = 0; pass < LiftCastPasses; pass++)
        {
            // The body moved by t along the direction is the collider moved back by it.
            var solid = new MappedShape(_colliderShape[c], Affine.FromRotationScale(orientation, Vector3.One, relative - t * direction));
            Simplex simplex = default;
            DistanceResult r = Gjk.Distance(body, solid, ref simplex);
            if (r.Overlap)
            {
                // (Round-off of the last pass, or a plane that does not quite support the collider: the last clear lift.)
                return kept;
            }

            kept = t;
            if (r.Distance <= LiftCastSkin)
            {
                return t;
            }

            float closing = Vector3.Dot(direction, r.Normal);
            if (!(closing > 0f))
            {
                // Moving back along the direction never closes this gap: the unlifted pose is clear.
                return 0f;
            }

            t -= (r.Distance - (0.5f * LiftCastSkin)) / closing;
            if (!(t > 0f))
            {
                return 0f;
            }
        }

        return kept;
    }

    /// <summary>Body <paramref name="i"/>'s free trajectory from its current state, relative to its current centre.</summary>
    private FreeTrajectory MakeFreeTrajectory(int i, double time)
    {
        ref readonly BodyState b = ref _body[i];
        var trajectory = new FreeTrajectory
        {
            Origin = CenterOf(i),
            Velocity = VelocityOf(i),
            Gravity = _gravity,
            Orientation = OrientationOf(i),
            ForwardSign = _sign[i],
            MaxStretch = _maxStretch[i],
            StretchRate = _stretchRate[i],
            BoundingRadius = b.BoundingRadius,
            Deformation = _deformation,
            Shape = _shape[i],
            FixedOrientation = (b.Flags & BodyFlags.HoldAxis) != 0,
        };
        if (_relax[i].Active)
        {
            ref readonly RelaxState relax = ref _relax[i];
            trajectory.Relax = true;
            trajectory.RelaxFrom = relax.From;
            trajectory.RelaxElapsed = time - relax.Start;
            trajectory.RelaxDuration = relax.Duration;
        }

        if (_lift[i].Active)
        {
            // The lift is measured from the unlifted ballistic centre: start from it.
            double t = time - _ot[i];
            var origin = new Double3(_ox[i], _oy[i], _oz[i]);
            Vector3 v0 = new(_ovx[i], _ovy[i], _ovz[i]);
            trajectory.Origin = origin + new Double3(v0.X * t + 0.5 * _gravity.X * t * t, v0.Y * t + 0.5 * _gravity.Y * t * t, v0.Z * t + 0.5 * _gravity.Z * t * t);
            SurfaceFrame f = SurfaceFrameAt(_lift[i].Surface, time);
            trajectory.Lift = true;
            trajectory.LiftNormal = f.Rotate(_lift[i].Normal);
            trajectory.LiftDirection = LiftState.Direction(trajectory.LiftNormal, _gravity);
            trajectory.LiftPoint = (f.Origin - trajectory.Origin).ToVector3();
            trajectory.LiftVelocity = f.Velocity;
            trajectory.LiftAngularVelocity = f.AngularVelocity;
            trajectory.LiftPivot = trajectory.LiftPoint + f.PivotOffset;
            trajectory.LiftTurnArm = f.AngularVelocity == Vector3.Zero ? 0f : LiftTurnArm(i, _lift[i].Surface, f);
            trajectory.LiftCollider = LiftColliderOf(_lift[i].Surface, trajectory.LiftDirection);
            trajectory.LiftStart = time;
            trajectory.LiftWorld = this;
        }

        return trajectory;
    }

    /// <summary>
    /// Predicts free body <paramref name="i"/>'s next event in [t, end]: the earliest closing contact with a collider
    /// (or the last proven-safe time when a search stalls), or the end of its take-off lift.
    /// </summary>
    private void PredictFree(StepLane lane, int i, double t, double end, out BodyEvent e)
    {
        e = default;
        e.Time = end;
        e.Collider = -1;
        double horizon = end - t;
        if (!(horizon > 0.0))
        {
            return;
        }

        FreeTrajectory trajectory = MakeFreeTrajectory(i, t);
        if (trajectory.FixedOrientation)
        {
            // A held axis retries its turn on the global grid (so the turn does not depend on the step length).
            double retry = NextGridTime(t);
            if (retry - t <= horizon)
            {
                e.Kind = BodyEventKind.AxisTurn;
                e.Time = retry;
                horizon = retry - t;
            }
        }

        int liftCollider = -1;
        if (trajectory.Lift)
        {
            ref readonly Surface ls = ref _lift[i].Surface;
            liftCollider = ls.Kind == SurfaceKind.Collider && !ls.IsBody ? ls.Index : -1;
            double liftEnd = LiftEndTime(trajectory);
            bool clears = false;
            if (trajectory.Relax)
            {
                // A relaxing squash is held out of the surface it squashed on until it has relaxed, whatever its
                // velocity: its stretch, not its flight, would carry it in.
                liftEnd = Math.Max(liftEnd, trajectory.RelaxDuration - trajectory.RelaxElapsed);
            }

            if (trajectory.LiftCollider >= 0 && !trajectory.Relax)
            {
                // Where the lift raises the centre (off a floor or a slope under 30 degrees: model.md, "Decision (take-off
                // lift)"), every metre it holds the body up is energy gained, kept when it ends: held out of a box or hull
                // only until the free pose is clear of it. From there on the time of impact meets whatever the flight
                // brings back onto it as a contact on its path (a turn that swings a face onto the corner it left). Level
                // or downward the lift costs nothing, and it holds the body while its turn goes on (ended so there, a
                // cylinder bouncing off a hull's underside was back in a collision with it where it should fly).
                double clear = LiftClearTime(trajectory, t, Math.Min(liftEnd, horizon));
                if (clear < liftEnd)
                {
                    liftEnd = clear;
                    clears = true;
                }
            }

            if (liftEnd <= horizon)
            {
                e.Kind = clears ? BodyEventKind.LiftClear : BodyEventKind.LiftEnd;
                e.Time = t + liftEnd;
                horizon = liftEnd;
            }
        }

        if (_colliderCount == 0)
        {
            return;
        }

        int candidates = _tree.ProxyCount == 0 ? GatherHalfSpaces(lane) : GatherCandidates(lane, SweptBounds(trajectory, (float)horizon));
        // The bounds below are built at the first candidate that needs them, so a body with nothing else in reach (a lifted
        // body over the one floor it left) pays for none of them. Until then the horizon is the one before the loop
        // (only a search shortens it), so they are the same bounds.
        bool bounded = false;
        float reach = 0f;
        float radius = 0f;
        bool holdsAxis = false;
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (c == liftCollider || !Touches(i, c))
            {
                continue;
            }

            if (!bounded)
            {
                // The cull below and each search's first advancement step bound the shape's change over this same horizon.
                trajectory.KeepBound(horizon);
                // One bound for the whole horizon: no point of the body gets further than this from where it starts.
                reach = trajectory.MaxDisplacement(0.0, horizon) + 2f * ContactTolerance;
                // The cull is about the unlifted centre: a lifted pose lies up to the lift's reach factor times the reach
                // from it already where the search starts (as the swept bounds have it). With the bare reach, a diamond
                // held 50 mm out of a hull's face plane toward a second hull, its unlifted centre 0.33 m from that hull's
                // bounds, had the hull culled as it fell onto it, and lay 9.1 mm in it (soak world 3J5lSfVKX9a2).
                radius = trajectory.Reach * trajectory.LiftReachFactor;
                holdsAxis = trajectory.MayHoldAxis(horizon);
                bounded = true;
            }

            float colliderTravel = ColliderTravelBound(c, (float)horizon);
            if (OutOfReach(trajectory.Origin, c, radius, reach + colliderTravel))
            {
                continue;
            }

            var pair = new ColliderPair<FreeTrajectory> { World = this, Trajectory = trajectory, Body = i, Collider = c, Start = t };
            // (The probe skip trusts the motion bound to the horizon: not where a steep path may hold its axis.)
            pair.ProbeMargin = holdsAxis ? 0f : ProbeMargin(c, trajectory.Origin, radius + reach);
            TimeOfImpact.Search(ref pair, horizon, out ToiResult r);
            if (r.Outcome == ToiOutcome.Separated)
            {
                continue;
            }

            // Strictly earlier only: equal times keep the lower slot, so the result never depends on the order of tests.
            if (r.Time < horizon || e.Kind == BodyEventKind.None || e.Kind == BodyEventKind.LiftEnd || e.Kind == BodyEventKind.LiftClear)
            {
                horizon = r.Time;
                e.Kind = r.Outcome == ToiOutcome.Hit ? BodyEventKind.Impact : BodyEventKind.Stall;
                e.Time = t + r.Time;
                e.Point = r.Point;
                e.Normal = r.Normal;
                e.Collider = c;
            }
        }
    }

    private bool OutOfReach(Double3 center, int c, float radius, float reach) => OutOfReach(c, center, radius, reach);

    /// <summary>An upper bound on how far collider <paramref name="c"/>'s points move in <paramref name="dt"/> seconds.</summary>
    private float ColliderTravelBound(int c, float dt)
    {
        ref readonly ColliderState k = ref _colliders[c];
        return k.IsMoving ? (k.LinearVelocity.Length() + k.AngularVelocity.Length() * k.BoundingRadius) * dt : 0f;
    }

    private int GatherHalfSpaces(StepLane lane)
    {
        int count = 0;
        for (int k = 0; k < _halfSpaceCount; k++)
        {
            lane.AddCandidate(ref count, _halfSpaces[k]);
        }

        lane.SortCandidates(count);
        return count;
    }

    /// <summary>
    /// How far past one reach the centre must be from the take-off plane before the lift ends (m): the free pass's
    /// clearance skin (4 contact tolerances, so the body is handed to it at once) and 1 mm for the height's rounding.
    /// </summary>
    internal const float LiftEndMargin = 4f * ContactTolerance + 1e-3f;

    /// <summary>
    /// Local time at which the take-off lift ends: when the centre starts back toward the plane (the apex along its
    /// normal; then the body either is clear or re-contacts), or once the centre is one reach (plus
    /// <see cref="LiftEndMargin"/>) from the plane. No point of a free pose lies further than its reach from the centre
    /// (stretch s at most max(1, s_max) along the axis, lateral scale at most 1), so from there on the lift is zero
    /// whatever the body does, and if the centre comes back the time of impact finds the contact. The height is
    /// measured from the plane itself, not from where this prediction starts (else a body leaving across gravity, whose
    /// every step predicts anew, would never end its lift). +inf when neither happens.
    /// </summary>
    private static double LiftEndTime(in FreeTrajectory trajectory)
    {
        Vector3 n = trajectory.LiftNormal;
        // The plane's own speed under the centre: off a turning collider its material point there moves with the turn.
        Vector3 planeVelocity = trajectory.LiftAngularVelocity == Vector3.Zero ? trajectory.LiftVelocity : trajectory.LiftVelocity - Vector3.Cross(trajectory.LiftAngularVelocity, trajectory.LiftPivot);
        float vn = Vector3.Dot(trajectory.Velocity - planeVelocity, n);
        float gn = Vector3.Dot(trajectory.Gravity, n);
        if (vn < 0f || (vn == 0f && !(gn > 0f)))
        {
            // Not leaving the plane: nothing to hold it off.
            return 0.0;
        }

        // (Leaving at zero normal speed from a surface gravity pulls it away from, like a ceiling: held while it falls
        // clear, as its stretch grows with its speed.)

        // The unlifted centre's height above the plane now (LiftPoint is the plane's anchor relative to it).
        double height = -(double)Vector3.Dot(trajectory.LiftPoint, n);
        double clearHeight = (double)trajectory.Reach + LiftEndMargin;
        if (height >= clearHeight)
        {
            return 0.0;
        }

        double apex = gn < 0f ? -vn / (double)gn : double.PositiveInfinity;
        // height + vn u + gn u^2 / 2 = clearHeight (the smaller root, if any, before the apex).
        double clear = Quadratic.FirstPositiveRoot(0.5 * gn, vn, height - clearHeight);

        return Math.Min(apex, clear);
    }

    /// <summary>How far (m) a lifted body's free pose must be from the box or hull it left before its lift ends there: the free pass's clearance skin.</summary>
    internal const float LiftClearance = 4f * ContactTolerance;

    /// <summary>Conservative-advancement passes of <see cref="LiftClearTime"/> in one prediction (a later prediction goes on).</summary>
    private const int LiftClearPasses = 8;

    /// <summary>
    /// The first local time in [0, <paramref name="horizon"/>] at which the unlifted free pose of
    /// <paramref name="trajectory"/> (from world time <paramref name="start"/>) is <see cref="LiftClearance"/> clear of the
    /// collider its lift holds it out of, if the take-off plane still cuts it there; +inf when none is found or the pose
    /// is clear of the plane too. The gap grows no faster than the body's points and
    /// the collider's move (the free pose's motion bound, unlifted), so each pass advances by what is still missing over
    /// that rate: no clear time is skipped. An overlapping pose counts as touching (a gap of 0 is a smaller gap, so a
    /// shorter advance).
    /// </summary>
    private double LiftClearTime(in FreeTrajectory trajectory, double start, double horizon)
    {
        FreeTrajectory free = trajectory;
        free.Lift = false;
        int c = trajectory.LiftCollider;
        double u = 0.0;
        for (int pass = 0; pass < LiftClearPasses && u <= horizon; pass++)
        {
            free.PoseAt(u, out TrajectoryPose pose);
            float gap = ColliderGap(free.Shape, pose, c, start + u);
            if (gap >= LiftClearance)
            {
                // Only where the plane still cuts the pose, reaching past the collider: clear of both, the lift is nil
                // and ends as it always has (a ball hopping on a box's top keeps its path to the bit).
                trajectory.LiftPlaneAt(u, out Vector3 plane, out Vector3 normal, out _);
                Vector3 deepest = ShapeSupport.SupportWorld(free.Shape, pose.Local, -normal);
                float height = (float)Double3.Dot(free.OffsetAt(u), normal) + Vector3.Dot(deepest - plane, normal);
                return height < 0f ? u : double.PositiveInfinity;
            }

            double rest = horizon - u;
            if (!(rest > 0.0))
            {
                break;
            }

            float rate = (free.MaxDisplacement(u, horizon) + ColliderTravelBound(c, (float)rest)) / (float)rest;
            double advance = (LiftClearance - MathF.Max(gap, 0f)) / (double)rate;
            if (!(advance > 0.0))
            {
                break;
            }

            u += advance;
        }

        return double.PositiveInfinity;
    }

    /// <summary>GJK's gap between a body of <paramref name="shape"/> at <paramref name="pose"/> and box or hull <paramref name="c"/> at <paramref name="time"/> (0 when they overlap).</summary>
    private float ColliderGap(in ShapeDef shape, in TrajectoryPose pose, int c, double time)
    {
        ColliderPoseAt(c, time, out Double3 position, out Quaternion orientation);
        var body = new MappedShape(shape, pose.Local);
        var solid = new MappedShape(_colliderShape[c], Affine.FromRotationScale(orientation, Vector3.One, (position - pose.Center).ToVector3()));
        Simplex simplex = default;
        DistanceResult r = Gjk.Distance(body, solid, ref simplex);
        return r.Overlap ? 0f : r.Distance;
    }

    /// <summary>
    /// Ends body <paramref name="i"/>'s take-off lift off a box or hull at <paramref name="time"/>, where its free pose is
    /// clear of it (<see cref="LiftClearTime"/>): nothing is lifted there, so the ballistic segment goes on as it is (a
    /// new one from the same state would round the path differently). A pose the lift still holds (round-off) ends as
    /// at any lift's end.
    /// </summary>
    private void ClearLift(StepLane lane, int i, double time)
    {
        if (LiftHeight(i, time) > 0f)
        {
            EndLift(lane, i, time);
            return;
        }

        _lift[i].Active = false;
    }

    /// <summary>
    /// Ends body <paramref name="i"/>'s take-off lift at <paramref name="time"/> (its state is there): if it is still
    /// held out of the plane it re-contacts the surface, otherwise it simply flies on.
    /// </summary>
    private void EndLift(StepLane lane, int i, double time)
    {
        ref LiftState lift = ref _lift[i];
        SurfaceFrame f = SurfaceFrameAt(lift.Surface, time);
        Vector3 n = f.Rotate(lift.Normal);
        Vector3 deepest = ShapeSupport.SupportPatchWorld(_shape[i], LocalPoseOf(i), -n);
        Double3 lowest = CenterOf(i) + deepest;
        float height = (float)Double3.Dot(lowest - f.Origin, n);
        lift.Active = false;
        // The stored centre may be lifted: the new segment starts from it, so the motion stays continuous.
        StartSegment(i, time);
        // Still touching, and coming back onto the plane (gravity presses it there, or it moves into it): a contact.
        Vector3 relative = VelocityOf(i) - f.PointVelocity(Vector3.Zero);
        bool returning = Vector3.Dot(_gravity, n) < 0f || Vector3.Dot(relative, n) < 0f;
        // (Held out of a box or hull, not its plane, the body may reach below the plane beside the collider: no contact
        // with the plane there; the time of impact meets the collider itself wherever it touches.)
        bool below = height < -2f * ContactTolerance && LiftColliderOf(lift.Surface, LiftState.Direction(n, _gravity)) >= 0;
        if (height > 2f * ContactTolerance || below || !returning || !SurfaceAlive(lift.Surface) || IsRemovedCollider(lift.Surface))
        {
            // (Nothing is there to land on where a removed collider was: model.md, "Decision (removed collider)".)
            return;
        }

        if (lift.Surface.Kind == SurfaceKind.Collider)
        {
            // The plane stands for the collider near where the body left it: the collider itself must be there.
            var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
            if (ColliderDistance(i, pose, lift.Surface.Index, time, out _, out _) > 2f * ContactTolerance)
            {
                return;
            }
        }

        Double3 point = lowest - height * n;
        BeginCollision(lane, i, time, point, n, RebasedSurface(lift.Surface, point, time), lift.Collider);
    }

    /// <summary>The same surface re-anchored at <paramref name="point"/> (a material point of it at <paramref name="time"/>).</summary>
    private Surface RebasedSurface(in Surface s, Double3 point, double time)
    {
        if (s.Kind == SurfaceKind.Collider)
        {
            return ColliderSurface(s.Index, point, time);
        }

        // A frame surface does not turn: re-anchored now, its vectors are given as they are now.
        return Surface.Moving(point, SurfaceFrameAt(s, time).Velocity, time);
    }
}
