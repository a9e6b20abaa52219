using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// A body resting on another body (body–body contact): its support is a material point of the body under it, and that
/// body's pose at any time (its rest in its own support's frame, or the squash it is playing) gives the support frame.
/// So the body above is carried by the body below (through its squash, on a moving platform, down a stack) as a body at
/// rest is carried by a kinematic collider, and it falls when the body below stops holding it: takes off, slides, is
/// knocked away or removed. A landing on a body too slow for a visible bounce goes straight to rest on it.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Longest chain of bodies resting on bodies that a body may join on top (a longer or looping chain is refused).</summary>
    private const int MaxSupportChain = 64;

    /// <summary>
    /// True when body <paramref name="j"/> can hold a body resting on it: it rests, plays a squash in place, or slides
    /// keeping its shape (<see cref="SlideHolds"/>). A body sliding on a collider is stretched along its motion and turns
    /// onto it: unless neither changes, it holds nothing.
    /// </summary>
    private bool CanSupport(int j) =>
        (_body[j].Mode is BodyMode.Rest or BodyMode.Collision || (_body[j].Mode == BodyMode.Slide && SlideHolds(j))) && (_body[j].Flags & BodyFlags.Driven) == 0;

    /// <summary>
    /// True when sliding body <paramref name="j"/> moves as a rigid body: it slides undeformed with its axis held (on a
    /// body, or picked up: <see cref="SlidesRigid"/>), or on a collider along a straight segment (its axis fixed where the
    /// segment starts), out of a crease, with a stretch that cannot change (its style does not stretch, or no
    /// acceleration changes its speed). Such a slide holds what rests on it as a slide on a body does.
    /// </summary>
    private bool SlideHolds(int j)
    {
        ref readonly SlideState sl = ref _slide[j];
        if (SlidesRigid(sl))
        {
            return true;
        }

        // A rigid box sliding on the floor was treated as stretched and turning: a box dropped on it could neither rest
        // nor bounce off it held, shared each landing with it (the box under it met the floor again at once) and hopped
        // 3 mm above it for as long as it slid.
        ref readonly CartoonStyle style = ref _body[j].Style;
        bool fixedStretch = style.MaxStretch == 1f || style.StretchRate == 0f || sl.Acceleration == Vector3.Zero;
        return fixedStretch && double.IsPositiveInfinity(sl.SegmentEnd) && !sl.HasCrease;
    }

    /// <summary>
    /// True when body <paramref name="j"/> can take a body landing on it at rest: it can support one (it rests, slides on
    /// a body, or squashes), and a collision it plays ends in rest (it squashes in place). One that ends in a take-off or a slide carries the body away under it,
    /// turning about its own contact point as it goes: a body set on it there, carried undeformed, sank into it (1.3 cm
    /// in a crowd).
    /// </summary>
    private bool CanTakeLanding(int j) => CanSupport(j) && (_body[j].Mode != BodyMode.Collision || _collision[j].Outcome == CollisionOutcome.Rest);

    /// <summary>True while the body a body surface names is the same live body.</summary>
    private bool BodySupportAlive(in Surface s) =>
        s.Index >= 0 && s.Index < _bodyHighWater && _bodySlots[s.Index].Alive && _bodySlots[s.Index].Generation == s.Generation;

    /// <summary>True when body <paramref name="i"/> is <paramref name="j"/> or one of the bodies <paramref name="j"/> rests or slides on, down its chain (or the chain is too long).</summary>
    private bool SupportChainContains(int j, int i)
    {
        for (int k = 0; k < MaxSupportChain; k++)
        {
            if (j == i)
            {
                return true;
            }

            if (!OnBodySupport(j, out int under))
            {
                return false;
            }

            j = under;
        }

        return true;
    }

    /// <summary>
    /// True when body <paramref name="j"/> rests or slides on a body support (its pose is carried by a live body, whose
    /// slot is <paramref name="under"/>).
    /// </summary>
    private bool OnBodySupport(int j, out int under)
    {
        under = -1;
        BodyMode mode = _body[j].Mode;
        if (mode is not (BodyMode.Rest or BodyMode.Slide))
        {
            return false;
        }

        ref readonly Surface s = ref mode == BodyMode.Rest ? ref _rest[j].Support : ref _slide[j].Support;
        if (s.Kind != SurfaceKind.Body || !BodySupportAlive(s))
        {
            return false;
        }

        under = s.Index;
        return true;
    }

    /// <summary>
    /// Body <paramref name="j"/>'s pose at world <paramref name="time"/> as a support sees it: at rest, where its own
    /// support carries it (exactly where <see cref="AdvanceRest"/> puts it); in a collision, its squash pose; otherwise
    /// its state as it is.
    /// </summary>
    private void BodySupportPose(int j, double time, out Double3 center, out Quaternion q, out Affine local)
    {
        switch (_body[j].Mode)
        {
            case BodyMode.Rest:
            {
                ref readonly RestState r = ref _rest[j];
                SurfaceFrame f = SurfaceFrameAt(r.Support, time);
                if (!SurfaceAlive(r.Support) || (f.Unrotated && f.Velocity == Vector3.Zero && f.AngularVelocity == Vector3.Zero && f.Origin == r.Support.Anchor))
                {
                    // AdvanceRest leaves such a body where it is.
                    center = CenterOf(j);
                    q = OrientationOf(j);
                }
                else
                {
                    center = f.Origin + f.Rotate(r.CenterOffset);
                    q = f.Unrotated ? r.Orientation : Quaternion.Normalize(f.Rotation * r.Orientation);
                }

                local = Affine.FromRotationScale(q, Stretch.Scale(1f, _deformation), Vector3.Zero);
                return;
            }

            case BodyMode.Collision:
            {
                CollisionPose(j, time, out TrajectoryPose pose, out q, out _);
                center = pose.Center;
                local = pose.Local;
                return;
            }

            case BodyMode.Slide when SlideHolds(j):
            {
                SlidePose(j, time, out TrajectoryPose pose, out q, out _, out _, out _);
                center = pose.Center;
                local = pose.Local;
                return;
            }

            default:
                center = CenterOf(j);
                q = OrientationOf(j);
                local = LocalPoseOf(j);
                return;
        }
    }

    /// <summary>
    /// A support on body <paramref name="j"/> for a body resting or sliding on it on the contact plane through
    /// <paramref name="point"/> (normal <paramref name="n"/>, from j toward the body it holds) at <paramref name="time"/>,
    /// anchored where j itself touches that plane (<see cref="SupportAnchor"/>).
    /// </summary>
    private Surface BodySupportSurface(int j, Double3 point, Vector3 n, double time)
    {
        Surface s = BodySupportSurface(j, SupportAnchor(j, point, n, time), time);
        BodySupportPose(j, time, out _, out _, out Affine local);
        s.ReferenceNormal = n;
        s.BodyNormal = local.TransposeMultiply(n);
        return s;
    }

    /// <summary>
    /// The turn of body support <paramref name="s"/>'s frame since its reference time, the body posed with orientation
    /// <paramref name="q"/> and rest-to-world map <paramref name="local"/>: the body's own turn, then, for a support with a
    /// contact plane, the least turn from that turned normal onto the normal the body's surface has there now. A squash
    /// maps the plane of the body's material points through the anchor to a plane whose normal turns with the squash (by
    /// the inverse transpose of the map), not with the body alone: turned with the body only, the plane of a box resting
    /// on a ball's side 20 degrees off level cut 1.7 mm into the ball as it rose out of its squash on the floor.
    /// </summary>
    private static Quaternion BodySupportTurn(in Surface s, Quaternion q, in Affine local)
    {
        Quaternion turn = q == s.ColliderOrientation ? Quaternion.Identity : Quaternion.Normalize(q * Quaternion.Conjugate(s.ColliderOrientation));
        if (s.BodyNormal == Vector3.Zero)
        {
            return turn;
        }

        Vector3 m = s.BodyNormal;
        Vector3 now = Vector3.Cross(local.Y, local.Z) * m.X + Vector3.Cross(local.Z, local.X) * m.Y + Vector3.Cross(local.X, local.Y) * m.Z;
        Vector3 turned = Vector3.Transform(s.ReferenceNormal, turn);
        float length = now.Length();
        if (!(length > 0f))
        {
            return turn;
        }

        now /= length;
        Vector3 axis = Vector3.Cross(turned, now);
        float sin = axis.Length();
        // Round-off of an unsquashed body's map (a rigid turn) is no tilt.
        if (!(sin > 1e-6f))
        {
            return turn;
        }

        Quaternion tilt = Quaternion.CreateFromAxisAngle(axis / sin, MathF.Atan2(sin, Vector3.Dot(turned, now)));
        return Quaternion.Normalize(tilt * turn);
    }

    /// <summary>
    /// The anchor of a support on body <paramref name="j"/> on the contact plane through <paramref name="point"/> (unit
    /// <paramref name="n"/> from j toward the body it holds, j posed as a support at <paramref name="time"/>): the point
    /// itself where j's surface reaches it (a flat face under it), else the nearest point of j's face at the plane (the
    /// point lies past the face's edge), else the point where j touches the plane (a curved surface), each moved onto
    /// the plane. The anchor is a material point of j that the plane is carried by; one off j's surface is carried by
    /// the squash as if j reached out to it, and the squash turns j's surface about the point where it touches, not
    /// about that one: a box sliding on a ball that rose out of its squash on the floor, anchored 9 cm from where the ball
    /// touched it, sank 0.57 mm into the ball.
    /// </summary>
    private Double3 SupportAnchor(int j, Double3 point, Vector3 n, double time)
    {
        BodySupportPose(j, time, out Double3 center, out _, out Affine local);
        local.T = (center - point).ToVector3();
        var shape = new MappedShape(_shape[j], local);
        DistanceResult r = Gjk.Distance(shape, new Segment(Vector3.Zero, Vector3.Zero));
        if (r.Overlap || !(r.Distance > ContactTolerance))
        {
            return point;
        }

        // Both offsets are from the point; moved onto the plane they keep its height.
        Vector3 onPlane = Vector3.Dot(r.PointA, n) >= -ContactTolerance ? r.PointA : shape.Support(n);
        return point + (onPlane - Vector3.Dot(onPlane, n) * n);
    }

    /// <summary>A support on body <paramref name="j"/> anchored at <paramref name="point"/> (a point of its surface) at <paramref name="time"/>.</summary>
    private Surface BodySupportSurface(int j, Double3 point, double time)
    {
        BodySupportPose(j, time, out Double3 center, out Quaternion q, out Affine local);
        return new Surface
        {
            Kind = SurfaceKind.Body,
            Index = j,
            Generation = _bodySlots[j].Generation,
            IsBody = true,
            Anchor = point,
            ReferenceTime = time,
            ColliderPosition = center,
            ColliderOrientation = q,
            FrameRotation = Quaternion.Identity,
            BodyPoint = local.InverseTransform((point - center).ToVector3()),
        };
    }

    /// <summary>
    /// The frame of body support <paramref name="s"/> at <paramref name="time"/>: the anchor is the material point carried
    /// by the body's centre, turn and squash; the frame turns with the body (not squashed: what rests on it keeps its
    /// shape), and moves with that point's velocity and the body's spin.
    /// </summary>
    private SurfaceFrame BodySupportFrameAt(in Surface s, double time)
    {
        if (!BodySupportAlive(s))
        {
            return SurfaceFrame.Fixed(s.Anchor);
        }

        int j = s.Index;
        BodySupportPose(j, time, out Double3 center, out Quaternion q, out Affine local);
        Double3 origin = center + local.TransformDirection(s.BodyPoint);
        Quaternion turn = BodySupportTurn(s, q, local);
        Vector3 velocity = Vector3.Zero;
        Vector3 spin = Vector3.Zero;
        switch (_body[j].Mode)
        {
            case BodyMode.Rest:
            {
                // Rigid in its own support's frame: that frame's motion at the point.
                SurfaceFrame f = SurfaceFrameAt(_rest[j].Support, time);
                velocity = f.PointVelocity((origin - f.Origin).ToVector3());
                spin = f.AngularVelocity;
                break;
            }

            case BodyMode.Collision:
            {
                // The squash has no closed-form rates: a forward difference of the pose (exact to O(H) in the step).
                const double H = 1e-4;
                BodySupportPose(j, time + H, out Double3 center2, out Quaternion q2, out Affine local2);
                Double3 origin2 = center2 + local2.TransformDirection(s.BodyPoint);
                velocity = ((origin2 - origin) * (1.0 / H)).ToVector3();
                // A squash pose can step (a pending contact's push starts): that is no speed. The point moves with the
                // surface the body squashes against plus its own squash, timed no faster than its approach, its take-off
                // or a just-visible bounce; beyond twice that the difference is a step, and only the surface's speed is kept.
                ref readonly CollisionState c = ref _collision[j];
                SurfaceFrame under = SurfaceFrameAt(c.Surface, time);
                Vector3 surface = under.PointVelocity((origin - under.Origin).ToVector3());
                float squashRate = _body[j].Extent * MathF.Abs(c.Interpolation.StretchIn - c.Interpolation.StretchMid) / MathF.Max(c.Interpolation.TimeMid, 1e-3f);
                float squash = 2f * (VisibleBounceSpeed(j) + (VelocityOf(j) - surface).Length() + squashRate);
                if (!((velocity - surface).Length() <= squash))
                {
                    velocity = surface;
                }

                Quaternion dq = BodySupportTurn(s, q2, local2) * Quaternion.Conjugate(turn);
                if (dq.W < 0f)
                {
                    dq = -dq;
                }

                spin = new Vector3(dq.X, dq.Y, dq.Z) * (float)(2.0 / H);
                break;
            }

            case BodyMode.Slide when SlideHolds(j):
            {
                // Held in its own support's frame but for its slide: that frame's turn, and the slide's velocity at its centre.
                SlidePose(j, time, out _, out _, out _, out _, out Vector3 centerVelocity);
                spin = SurfaceFrameAt(_slide[j].Support, time).AngularVelocity;
                velocity = centerVelocity + Vector3.Cross(spin, (origin - center).ToVector3());
                break;
            }
        }

        bool unrotated = turn == Quaternion.Identity;
        return new SurfaceFrame
        {
            Origin = origin,
            Rotation = turn,
            Unrotated = unrotated,
            Velocity = velocity,
            AngularVelocity = spin,
            PivotOffset = Vector3.Zero,
        };
    }

    /// <summary>
    /// An upper bound on the speed of any point within <paramref name="reach"/> of body support <paramref name="s"/>'s
    /// anchor over the next two steps: the supporting body's own support's bound at the longer reach when it rests, its
    /// squash's displacement bound over two steps (spread over one) when it collides.
    /// </summary>
    private float BodySupportSpeedBound(in Surface s, float reach)
    {
        if (!BodySupportAlive(s))
        {
            return 0f;
        }

        int j = s.Index;
        float reachJ = _body[j].BoundingRadius * KeptMaxScale(j);
        switch (_body[j].Mode)
        {
            case BodyMode.Rest:
                return SurfaceSpeedBound(_rest[j].Support, _rest[j].CenterOffset.Length() + reachJ + reach);
            case BodyMode.Collision:
            {
                float h = MathF.Max(_stepDt, 1e-3f);
                return MakeCollisionTrajectory(j, ClockOf(j)).MaxDisplacement(0.0, 2.0 * h) / h * (1f + reach / _body[j].BoundingRadius);
            }

            case BodyMode.Slide when SlideHolds(j):
            {
                // Its support's bound at the longer reach, plus the slide's own speed (it only slows, but may turn) and
                // what its acceleration adds over two steps.
                ref readonly SlideState sl = ref _slide[j];
                float h = MathF.Max(_stepDt, 1e-3f);
                float far = (float)(CenterOf(j) - SurfaceFrameAt(sl.Support, ClockOf(j)).Origin).Length() + reachJ + reach;
                return SurfaceSpeedBound(sl.Support, far) + sl.Velocity.Length() + sl.Acceleration.Length() * (float)(ClockOf(j) - sl.SegmentStart + 2.0 * h);
            }

            default:
                return VelocityOf(j).Length() + _gravity.Length() * MathF.Max(_stepDt, 1e-3f);
        }
    }

    /// <summary>
    /// An upper bound on how far any point within <paramref name="reach"/> of body support <paramref name="s"/>'s anchor
    /// moves between world times <paramref name="t0"/> and <paramref name="t1"/>. The supporting body's points move by
    /// its own bound; a point farther from its centre moves by at most that bound scaled by its distance over the body's
    /// radius (the turn; the squash moves the anchor only as a point of the body, and the resting body is not squashed).
    /// </summary>
    private float BodySupportDisplacement(in Surface s, float reach, double t0, double t1)
    {
        if (!BodySupportAlive(s))
        {
            return 1e-7f;
        }

        int j = s.Index;
        float reachJ = _body[j].BoundingRadius * KeptMaxScale(j);
        float span = (float)(t1 - t0);
        switch (_body[j].Mode)
        {
            case BodyMode.Rest:
            {
                ref readonly RestState r = ref _rest[j];
                float far = r.CenterOffset.Length() + reachJ + reach;
                float d = r.Support.Kind == SurfaceKind.Body ? BodySupportDisplacement(r.Support, far, t0, t1) : SurfaceSpeedBound(r.Support, far) * span;
                return d * 1.0001f + 1e-7f;
            }

            case BodyMode.Collision:
                return MakeCollisionTrajectory(j, t0).MaxDisplacement(0.0, t1 - t0) * (1f + reach / _body[j].BoundingRadius) + 1e-7f;
            case BodyMode.Slide when SlideHolds(j):
            {
                // Undeformed and unturned in its support's frame: its centre's slide, and its support's displacement at the
                // longer reach (a body support's own bound, down the stack).
                ref readonly SlideState sl = ref _slide[j];
                float far = (float)(CenterOf(j) - SurfaceFrameAt(sl.Support, t0).Origin).Length() + reachJ + reach;
                float slide = (sl.Velocity.Length() + sl.Acceleration.Length() * (float)Math.Max(t1 - sl.SegmentStart, 0.0)) * span;
                float under = sl.Support.Kind == SurfaceKind.Body ? BodySupportDisplacement(sl.Support, far, t0, t1) : SurfaceSpeedBound(sl.Support, far) * span;
                return (slide + under) * 1.0001f + 1e-7f;
            }

            default:
                return (VelocityOf(j).Length() + _gravity.Length() * span) * span * 1.0001f + 1e-7f;
        }
    }

    /// <summary>
    /// Body <paramref name="i"/> (free or sliding) lands on body <paramref name="j"/> at <paramref name="point"/>, normal
    /// <paramref name="n"/> from j toward i: when gravity presses it on, friction holds it on the slope and the bounce
    /// (the pair's restitution times the approach speed relative to the point it lands on) would rise less than a visible
    /// bounce (the rule colliders use), it rests on j at once, or slides on it (in j's frame, slowed by friction, to rest
    /// on it) when it moves along j's surface at the slide speed or faster: no squash, and j is not disturbed (its
    /// support takes the landing and the friction, as a collider's would). Returns false, changing nothing, otherwise.
    /// </summary>
    private bool TryLandOnBody(StepLane lane, int i, int j, double time, Double3 point, Vector3 n)
    {
        BodyMode mode = _body[i].Mode;
        if (mode is not (BodyMode.FreeSpace or BodyMode.Slide) || !CanTakeLanding(j) || SupportChainContains(j, i))
        {
            return false;
        }

        float gn = Vector3.Dot(_gravity, n);
        if (!(gn < 0f))
        {
            return false;
        }

        ref readonly CartoonStyle style = ref _body[i].Style;
        float press = -gn;
        float slope = (_gravity - gn * n).Length();
        if (slope > style.Friction * press + 1e-6f)
        {
            return false;
        }

        point = UnderCenter(i, point, n);
        Surface support = BodySupportSurface(j, point, n, time);
        SurfaceFrame frame = SurfaceFrameAt(support, time);
        Vector3 relative = VelocityOf(i) - frame.PointVelocity(Vector3.Zero);
        float vn = Vector3.Dot(relative, n);
        Vector3 vt = relative - vn * n;
        // Moving along the surface of the body below (it is carried across under the landing body, or the body lands
        // moving): the body slides on it, in its frame, slowed by Coulomb friction as on a moving collider, and rests
        // on it (carried) once it has come to the body's speed.
        bool slides = vt.Length() >= SlideSpeed;
        if (slides && _deformation == DeformationMode.Planar)
        {
            vt.Z = 0f;
        }

        float outNormal = PairRestitution(style.Restitution, _body[j].Style.Restitution) * MathF.Max(-vn, 0f);
        bool invisible = style.NeverRest ? outNormal < MinBounceSpeed : outNormal * outNormal < 2f * press * VisibleBounceHeight(i);
        if (!invisible)
        {
            return false;
        }

        LoosenForImpact(lane, i, time);
        float closing = MathF.Max(-vn, 0f);
        lane.Push(new CartoonEvent(CartoonEventKind.Impact, Handle(i), default, time, point.ToVector3(), n, closing, Handle(j)));
        lane.Push(new CartoonEvent(CartoonEventKind.Impact, Handle(j), default, time, point.ToVector3(), -n, closing, Handle(i)));
        if (slides)
        {
            // The frame is the body support's at its reference time (unrotated): the slide's vectors are world vectors.
            // Undeformed, as it would rest (SlidesRigid).
            _stretch[i] = 1f;
            EnterSlide(lane, i, time, support, n, vt, default);
            return true;
        }

        _stretch[i] = 1f;
        SeatOnBody(i, j, time, n);
        EnterRest(lane, i, time, BodySupportSurface(j, point, n, time), n, default);
        return true;
    }

    /// <summary>
    /// The point of the contact plane (through <paramref name="point"/>, normal <paramref name="n"/>) under body
    /// <paramref name="i"/>'s centre: the anchor of its rest on a body. A closest point of two flat faces may be any
    /// point of the face (a corner); the squash of the body below spreads its face sideways, and a point under the
    /// centre of what rests on it keeps its place there (exactly, for a centred stack).
    /// </summary>
    private Double3 UnderCenter(int i, Double3 point, Vector3 n)
    {
        Vector3 offset = (CenterOf(i) - point).ToVector3();
        return point + (offset - Vector3.Dot(offset, n) * n);
    }

    /// <summary>
    /// Undeformed for its rest (its stretch just set to 1), body <paramref name="i"/> is moved along <paramref name="n"/>
    /// until it stands on body <paramref name="j"/> (as that body is posed at <paramref name="time"/>) in the middle of the
    /// contact skin: the stretch it landed with would otherwise leave it hanging above (or in) the body below.
    /// </summary>
    private void SeatOnBody(int i, int j, double time, Vector3 n)
    {
        var pi = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        BodySupportPose(j, time, out Double3 center, out _, out Affine local);
        var pj = new TrajectoryPose { Center = center, Local = local };
        float d = BodyDistance(i, pi, j, pj, out _, out _);
        if (float.IsFinite(d) && MathF.Abs(d) < 0.5f * _body[i].BoundingRadius)
        {
            SetCenter(i, CenterOf(i) + (0.5f * ContactTolerance - d) * n);
        }
    }

    /// <summary>
    /// Body <paramref name="i"/> (free or sliding) hits resting body <paramref name="j"/> (or one whose slide holds, <see cref="SlideHolds"/>) at <paramref name="point"/>,
    /// normal <paramref name="n"/> from j toward i, so that the push would press j onto its support (within 45 degrees of
    /// its support normal): j stays at rest (its support takes the push, as a collider's) and i bounces off it with the
    /// pair's restitution, its motion along j's surface slowed by friction over the impact (<see cref="FrictionBounce"/>),
    /// squashing against the plane through the contact point that moves with j's point there. Returns false, changing
    /// nothing, otherwise.
    /// </summary>
    private bool TryBounceOffResting(StepLane lane, int i, int j, double time, Double3 point, Vector3 n)
    {
        bool sliding = _body[j].Mode == BodyMode.Slide && SlideHolds(j);
        if (!(_body[j].Mode == BodyMode.Rest || sliding) || _body[i].Mode is not (BodyMode.FreeSpace or BodyMode.Slide))
        {
            return false;
        }

        // (A body sliding on a body is held on it as a resting one is: its support takes the push, and it slides on.)
        SurfaceFrame support = SurfaceFrameAt(sliding ? _slide[j].Support : _rest[j].Support, time);
        if (!(Vector3.Dot(n, support.Rotate(sliding ? _slide[j].Normal : _rest[j].Normal)) > 0.7071f))
        {
            return false;
        }

        Vector3 pointVelocity = sliding ? SurfaceFrameAt(BodySupportSurface(j, point, time), time).PointVelocity(Vector3.Zero)
            : support.PointVelocity((point - support.Origin).ToVector3());
        Vector3 relative = VelocityOf(i) - pointVelocity;
        float closing = -Vector3.Dot(relative, n);
        if (!(closing > 0f))
        {
            return false;
        }

        LoosenForImpact(lane, i, time);
        float e = PairRestitution(_body[i].Style.Restitution, _body[j].Style.Restitution);
        Vector3 relativeOut = FrictionBounce(relative, n, closing, e, _body[i].Style.Friction);
        lane.Push(new CartoonEvent(CartoonEventKind.Impact, Handle(j), default, time, point.ToVector3(), -n, closing, Handle(i)));
        // The squash plays against j's own motion (a body support surface), not a plane at its speed now: j may be carried
        // by a body that squashes under it, and a plane that kept today's speed would run into it or away from it.
        Surface surface = BodySupportSurface(j, point, time);
        SurfaceFrame frame = SurfaceFrameAt(surface, time);
        BuildBodyCollision(i, time, point, n, surface, frame, relative, relativeOut);
        SetVelocityState(i, frame.Rotate(_collision[i].Interpolation.VelocityOut) + frame.PointVelocity(Vector3.Zero));
        lane.Push(new CartoonEvent(CartoonEventKind.Impact, Handle(i), default, time, point.ToVector3(), n, closing, Handle(j)));
        return true;
    }

    /// <summary>
    /// Velocity <paramref name="relative"/> (relative to the point hit, closing at <paramref name="closing"/> along unit
    /// <paramref name="n"/>) after a bounce off a body its support holds: the approach reversed and scaled by
    /// <paramref name="e"/>, and the motion along the surface slowed by Coulomb friction over the impact, by
    /// <c>μ (1 + e) v_n</c> (the friction impulse is at most μ times the normal impulse), never past rest relative to the
    /// point. The support under the body hit takes the friction, as it does for a slide on a body.
    /// </summary>
    internal static Vector3 FrictionBounce(Vector3 relative, Vector3 n, float closing, float e, float mu)
    {
        Vector3 vt = relative + closing * n;
        float speed = vt.Length();
        float slowed = mu * (1f + e) * closing;
        Vector3 kept = speed > slowed ? vt * ((speed - slowed) / speed) : Vector3.Zero;
        return kept + e * closing * n;
    }

    /// <summary>
    /// A support named by a body's contact frame (a collision against a body that ends at rest, a slide on a body) becomes
    /// a body support when that body can hold it, so the resting body is carried by it; otherwise it stays the plain frame.
    /// </summary>
    private void AsBodySupport(int i, double time, ref Surface support, ref Vector3 normal)
    {
        if (!support.IsBody || support.Kind == SurfaceKind.Body || !BodySupportAlive(support) || !CanSupport(support.Index) || SupportChainContains(support.Index, i))
        {
            return;
        }

        SurfaceFrame f = SurfaceFrameAt(support, time);
        normal = f.Rotate(normal);
        support = BodySupportSurface(support.Index, f.Origin, normal, time);
    }

    /// <summary>
    /// Island hook, before body <paramref name="i"/>'s motion changes at <paramref name="time"/>: every body resting or
    /// sliding on it (directly or down a stack) is carried to that instant first, along the motion it had, and the frame
    /// of every body squashing against it is noted (<see cref="HoldSupportFrame"/>; kept by <see cref="KeepHeldFrames"/> after the event).
    /// </summary>
    private void CarrySupported(int first, int last, int i, double time)
    {
        for (int k = first; k < last; k++)
        {
            int j = _islandMembers[k];
            if (j != i && OnBodySupport(j, out int under) && SupportChainContains(under, i))
            {
                EnsureAt(j, time);
            }
            else if (j != i && _body[j].Mode == BodyMode.Collision)
            {
                HoldSupportFrame(j, i, time);
            }
        }
    }

    /// <summary>
    /// Body <paramref name="i"/>'s motion changed: every body resting or sliding on it, directly or up a stack, reads its
    /// motion (it is carried), so each is marked changed too (its prediction and its pairs' searches are void). A body
    /// resting or sliding on <paramref name="i"/> touches it, so their pair is in <paramref name="i"/>'s island adjacency; chains are at
    /// most <see cref="MaxSupportChain"/> long.
    /// </summary>
    private void MarkSupportedChanged(int i, int depth)
    {
        if (depth >= MaxSupportChain)
        {
            return;
        }

        for (int k = _adjStart[i]; k < _adjStart[i + 1]; k++)
        {
            long key = _islandPairs[_adjPairs[k]];
            int j = (int)(key >> 32) == i ? (int)(uint)key : (int)(key >> 32);
            if (OnBodySupport(j, out int under) && under == i)
            {
                MarkChanged(j);
                MarkSupportedChanged(j, depth + 1);
            }
        }
    }
}
