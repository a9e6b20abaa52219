using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// Slide (a small-angle contact, the paper's future work): a body whose contact would not give a visible bounce but
/// that keeps a tangential speed, or that settles on a slope steeper than friction holds, moves along the surface under
/// the surface's share of gravity and Coulomb friction, stretched along its motion with the free-space rule and with its
/// lowest point on the surface, so it enters and leaves the slide without a jump. It stops (and rests) when slow and
/// held, leaves the surface where the surface ends, and hits walls like a free body.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>While a slide's path curves, friction's direction is refreshed on this global time grid (s), so the path does not depend on the step length.</summary>
    internal const double SlideGrid = 1.0 / 60.0;

    /// <summary>
    /// Puts body <paramref name="i"/> (its pose is at <paramref name="time"/>) into a slide on <paramref name="support"/>;
    /// vectors in the support's frame at its reference time. With <paramref name="keepRelax"/> a freed squash's relax
    /// goes on in the slide (unless it slides rigid, on a body or picked up): see <see cref="RelaxingInSlide"/>.
    /// </summary>
    private void EnterSlide(StepLane lane, int i, double time, in Surface support, Vector3 normal, Vector3 velocity, ColliderId collider, bool keepRelax = false)
    {
        ref BodyState b = ref _body[i];
        SurfaceFrame frame = SurfaceFrameAt(support, time);
        SetVelocityState(i, frame.PointVelocity((CenterOf(i) - frame.Origin).ToVector3()) + frame.Rotate(velocity));
        // A slide on a body's plain contact frame slides on that body instead when it can hold it (it rests, or squashes
        // in place): carried by it, as a slide on a moving collider is; the velocity (world) is kept, and the segment
        // measures it against the body's own motion.
        Surface on = support;
        Vector3 onNormal = normal;
        AsBodySupport(i, time, ref on, ref onNormal);
        // Picked up by a kinematic collider that moves across under it faster than it moves itself (it lands on a moving
        // platform): undeformed, its axis held, as on a body (SlidesRigid). Its motion relative to the collider is the
        // collider's, not its own, so nothing stretches it; stretched and turned onto its line, a sphere could not hold
        // the box that landed on it, which bounced and kept its place while the platform carried the sphere away.
        bool pickedUp = on.Kind == SurfaceKind.Collider && SurfaceIsKinematic(on) && VelocityOf(i).Length() < velocity.Length();
        _slide[i] = new SlideState { Support = on, Normal = onNormal, Collider = collider, PickedUp = pickedUp };
        b.Mode = BodyMode.Slide;
        b.Flags &= ~(BodyFlags.HoldAxis | BodyFlags.HeldOffBody);
        ReleaseStretch(i);
        _pending[i].Clear();
        _lift[i].Active = false;
        if (!keepRelax || SlidesRigid(_slide[i]))
        {
            _relax[i].Active = false;
        }

        _clearUntil[i] = double.NegativeInfinity;
        lane.Push(new CartoonEvent(CartoonEventKind.SlideStarted, Handle(i), collider, time, CenterOf(i).ToVector3(), frame.Rotate(normal), velocity.Length()));
        if (!StartSlideSegment(lane, i, time))
        {
            EndSlideAtRest(lane, i, time);
        }
    }

    /// <summary>
    /// Starts a new constant-acceleration segment of body <paramref name="i"/>'s slide at <paramref name="time"/> from its
    /// current state. False when the body is too slow to slide and friction holds it on the slope (it rests). With
    /// <paramref name="holdAxis"/> the segment keeps the axis the body has (no turn at its start, none along a curving path).
    /// </summary>
    private bool StartSlideSegment(StepLane lane, int i, double time, bool holdAxis = false)
    {
        ref SlideState sl = ref _slide[i];
        ref readonly CartoonStyle style = ref _body[i].Style;
        SurfaceFrame frame = SurfaceFrameAt(sl.Support, time);
        // The extent toward the crease surface of the pose the body has as the segment starts (the previous segment's,
        // or the one it ran into the crease with), before this segment poses it anew; less the depth that pose reaches
        // into the crease surface, so the segment starts touching it (CreaseDepth).
        float creaseHad = sl.HasCrease ? CreaseExtentOf(i, LocalPoseOf(i), frame.Rotate(sl.CreaseNormal)) + CreaseDepth(i, time, frame) : 0f;
        Vector3 n = sl.Normal;
        Vector3 offset = frame.Unrotate((CenterOf(i) - frame.Origin).ToVector3());
        Vector3 v = frame.Unrotate(VelocityOf(i) - frame.PointVelocity(frame.Rotate(offset)));
        v -= Vector3.Dot(v, n) * n;
        Vector3 g = frame.Unrotate(_gravity);
        float press = -Vector3.Dot(g, n);
        Vector3 gt = g + press * n;
        bool dragged = false;
        Vector3 a = Vector3.Zero;
        if (sl.HasCrease)
        {
            // Dragged into the crease surface by a moving support, the body keeps that surface's pace across the line
            // while the support moves on under it (CartoonWorld.DraggedCrease.cs); once the support no longer drags it
            // there, the crease pressed by no gravity is left.
            dragged = DraggedSegment(i, time, frame, out Vector3 draggedVelocity, out a);
            if (dragged)
            {
                v = draggedVelocity;
            }
            else if (!(-Vector3.Dot(g, sl.CreaseNormal) > 0f || CreaseCarries(frame.Rotate(n), frame.Rotate(sl.CreaseNormal), 1e-4f)))
            {
                sl.HasCrease = false;
            }
        }

        if (sl.HasCrease && !dragged)
        {
            // Along the crease: the velocity and gravity keep to its line; both surfaces push back what is across it.
            Vector3 c = sl.Crease;
            v = Vector3.Dot(v, c) * c;
            gt = Vector3.Dot(g, c) * c;
            press = (g - gt).Length();
        }

        float mu = style.Rolls && _shape[i].Kind == Shapes.ShapeKind.Sphere ? style.RollingFriction : style.Friction;
        float speed = v.Length();
        if (dragged)
        {
            // DraggedSegment set the velocity and the acceleration.
        }
        else if (speed >= SlideSpeed)
        {
            a = gt - (mu * MathF.Max(press, 0f) / speed) * v;
        }
        else
        {
            float slope = gt.Length();
            if (slope <= style.Friction * press || !(slope > 0f))
            {
                // Held by friction, or nothing pulls it along the surface (a gravity pulling it off is the support's
                // loss, seen by the rest it comes to).
                return false;
            }

            // It starts from still: the speed it had is dropped with the velocity. Kept, the round-off a stop leaves
            // (1e-7 m/s, with the step length) made the path "curve" (the acceleration across that velocity's
            // direction), so the segment ended on the next grid time and the next one started from still again, for
            // ever: a slide turning back down a slope steeper than friction crept 0.05 mm a frame at 60 Hz where at
            // 30 Hz, stopped at exactly 0 m/s, it slid down (soak world 7fz1X_uEBis2).
            v = Vector3.Zero;
            speed = 0f;
            a = gt - (mu * press / slope) * gt;
        }

        sl.Offset = offset - Vector3.Dot(offset, n) * n;
        sl.Velocity = v;
        sl.Acceleration = a;
        sl.SegmentStart = time;
        sl.Orientation = frame.Unrotated ? OrientationOf(i) : Quaternion.Normalize(Quaternion.Conjugate(frame.Rotation) * OrientationOf(i));
        sl.ForwardSign = _sign[i];
        sl.HoldAxis = false;
        // A straight path (acceleration along the velocity) keeps friction's direction: one segment until it stops.
        // A curving one refreshes it on the global grid; so does a turning support (gravity turns in its frame).
        Vector3 perp = speed > 0f ? a - Vector3.Dot(a, v / speed) * (v / speed) : Vector3.Zero;
        // (A dragged crease follows its support's motion: refreshed on the grid too.)
        bool curving = perp.Length() > 1e-5f * (a.Length() + 1e-6f) || frame.AngularVelocity != Vector3.Zero || dragged;
        sl.SegmentEnd = curving ? NextGridTime(time) : double.PositiveInfinity;
        float along = speed > 0f ? Vector3.Dot(a, v / speed) : 0f;
        if (curving && along < 0f)
        {
            // Nor past the instant friction has taken its speed along the segment's start direction: there friction's
            // direction turns (on a level support, round-off in the normal makes a straight slide "curve"), and kept to
            // the grid it overshot: a box picked up by a platform went on between 5.7 cm/s behind it and 2.4 cm/s ahead
            // of it, never under the slide speed, for ever.
            double stop = time + speed / (double)-along;
            if (stop < sl.SegmentEnd)
            {
                sl.SegmentEnd = stop;
            }
        }
        // Where the segment starts its axis turns at once: from (almost) still onto the line it is about to slide along,
        // onto a straight path's line (then fixed: its direction is constant but for round-off, which would swing the
        // axis as the speed runs down to nothing), or onto a curving path's velocity (which it then follows).
        Quaternion turned = sl.Orientation;
        float turnedSign = sl.ForwardSign;
        bool relaxing = RelaxingInSlide(i, time);
        bool otherEnd = false;
        if (SlidesRigid(sl))
        {
            // On a body the slide is held undeformed with its axis where it is: no turn.
        }
        else if (holdAxis)
        {
            // Held where it is: its turn onto a curving path swung it into a surface it is leaving (LeavesSurfaceItTurnsInto).
        }
        else if (relaxing)
        {
            // A freed squash relaxing as it slides keeps the squash's axis until its relax ends (turned onto the line of
            // the slide, a ball squashed flat on the floor would stand its flattened shape up about its centre at once);
            // the segment ends with the relax, and the next one turns the axis as any segment start does.
            if (_relax[i].End < sl.SegmentEnd)
            {
                sl.SegmentEnd = _relax[i].End;
            }
        }
        else if (speed < Alignment.HoldSpeed)
        {
            // From still onto the line it is about to slide along (Alignment.AlignForStart), and, as from a speed, an axis
            // across that line onto its lower end: a body that squashed into a corner comes out of it with its axis on
            // the normal, across the crease line it then slides along (steady soak world boZUNVGgEeM2).
            Vector3 line = Alignment.StartLine(v, a);
            if (line.LengthSquared() >= Alignment.HoldSpeed * Alignment.HoldSpeed)
            {
                AlignSlideStart(i, time, line, ref turned, ref turnedSign);
            }
        }
        else
        {
            // (An axis across the line turns onto its lower end, not round-off's: AlignSlideStart.)
            otherEnd = AlignSlideStart(i, time, v, ref turned, ref turnedSign);
        }

        // Beside a second surface (the wall a collision has just left) that turn can swing the body into it: the
        // segment then turns only as far as keeps it out, and holds that axis until the next segment start.
        ClearTurn(lane, i, time, ref turned, ref turnedSign);
        // Keeping the lowest point on the surface, the turn moves the centre along the normal by the change of the body's
        // extent there: nothing pays for a rise against gravity (a rigid disc starting to slide on a hull face stood up
        // 36 degrees and rose 1.5 cm, 0.157 J/kg, soak world 4jGT7qR9QMx1), so the turn keeps only the part that does not.
        CutRisingSlideTurn(i, time, ref turned, ref turnedSign);
        sl.HoldAxis |= relaxing || holdAxis;
        if (speed < Alignment.HoldSpeed || !curving || sl.HoldAxis || otherEnd)
        {
            sl.Orientation = turned;
            sl.ForwardSign = turnedSign;
            SetOrientation(i, frame.Unrotated ? sl.Orientation : Quaternion.Normalize(frame.Rotation * sl.Orientation));
            _sign[i] = sl.ForwardSign;
        }

        if (sl.HasCrease)
        {
            // The reference for the centre's move across the crease: the extent the body had as the segment started. The
            // segment's own pose there can be wider toward the crease surface (its stretch follows the speed along the
            // crease line, less than the speed it ran in with), and measured from that pose the move held the widening in:
            // a hull sliding into a floor-wall crease at 0.97 m/s, 0.70 m/s along the line, un-stretched from 1.044 to
            // 1.033 at once, 0.79 mm into the wall, and rested there (soak world 4AS6hyyt3MK1). Measured from the pose it
            // had, the centre moves across by that widening too, at the segment's first instant.
            sl.CreaseExtent = creaseHad;
        }

        return true;
    }

    /// <summary>
    /// Cuts the turn that takes sliding body <paramref name="i"/>'s axis from the segment's start orientation
    /// (<see cref="SlideState.Orientation"/>) to <paramref name="turned"/> (frame coordinates) back to the largest part
    /// whose pose at <paramref name="time"/> reaches no collider deeper than the unturned pose does (nor below a tenth
    /// of the contact tolerance), and sets <see cref="SlideState.HoldAxis"/> when it cuts anything. The search that
    /// follows starts from that pose, so the turn never carries the body into a collider the search cannot see.
    /// </summary>
    private void ClearTurn(StepLane lane, int i, double time, ref Quaternion turned, ref float turnedSign)
    {
        ref SlideState sl = ref _slide[i];
        Quaternion from = sl.Orientation;
        float reach = _body[i].BoundingRadius * MathF.Max(1f, _body[i].Style.MaxStretch);
        // A turn that moves no point of the body by more than a tenth of the tolerance cannot carry it in: no query (the
        // usual case: a curving slide's axis already follows its velocity where one segment hands over to the next).
        if (!((Alignment.PrincipalAxis(turned) - Alignment.PrincipalAxis(from)).Length() * reach > 0.1f * ContactTolerance))
        {
            return;
        }

        // The turned pose keeps its lowest point on the support, so its centre moves along the normal by the change of the
        // body's extent there, up to one reach: a collider is within reach of the turned pose when it is within two of
        // the centre now (a rigid cylinder at rest on a hull's slope turned 86 degrees onto its line, its centre moved
        // 6 cm toward the floor it was 3 cm above: 1.2 cm in, culled as out of reach; soak world 1_gGaGd9MHg2).
        float turnedReach = 2f * reach;
        Vector3 p = CenterOf(i).ToVector3();
        float extent = turnedReach + 4f * ContactTolerance + BoundsSlack(p);
        int candidates = GatherCandidates(lane, new Aabb(p - new Vector3(extent), p + new Vector3(extent)));
        bool holdBefore = sl.HoldAxis;
        float creaseBefore = sl.CreaseExtent;
        float kept = 1f;
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (!Touches(i, c) || OutOfReach(c, CenterOf(i), turnedReach, 2f * ContactTolerance))
            {
                continue;
            }

            float floor = MathF.Min(TurnedDistance(i, time, c, from, from, 0f), 0f) - 0.1f * ContactTolerance;
            if (!(TurnedDistance(i, time, c, from, turned, kept) < floor))
            {
                continue;
            }

            // The part kept so far swings the body into this collider: halve back to the largest part that does not.
            float lo = 0f, hi = kept;
            for (int h = 0; h < ClearTurnHalvings; h++)
            {
                float mid = 0.5f * (lo + hi);
                if (TurnedDistance(i, time, c, from, turned, mid) < floor)
                {
                    hi = mid;
                }
                else
                {
                    lo = mid;
                }
            }

            kept = lo;
        }

        KeepSlideTurnPart(i, from, holdBefore, creaseBefore, kept, ref turned, ref turnedSign);
    }

    /// <summary>
    /// The distance from collider <paramref name="c"/> of sliding body <paramref name="i"/>'s segment-start pose at
    /// <paramref name="time"/> with its axis turned the part <paramref name="part"/> of the way from
    /// <paramref name="from"/> to <paramref name="to"/> (frame coordinates); leaves the slide state's orientation set to it.
    /// </summary>
    private float TurnedDistance(int i, double time, int c, Quaternion from, Quaternion to, float part)
    {
        TrajectoryPose pose = TurnedSlidePose(i, time, from, to, part);
        return ColliderDistance(i, pose, c, time, out _, out _);
    }

    /// <summary>
    /// Sliding body <paramref name="i"/>'s segment-start pose at <paramref name="time"/> with its axis turned the part
    /// <paramref name="part"/> of the way from <paramref name="from"/> to <paramref name="to"/> (frame coordinates); leaves
    /// the slide state's orientation set to it (the caller restores it with <see cref="KeepSlideTurnPart"/>).
    /// </summary>
    private TrajectoryPose TurnedSlidePose(int i, double time, Quaternion from, Quaternion to, float part)
    {
        ref SlideState sl = ref _slide[i];
        sl.Orientation = TurnPart(from, to, part);
        sl.HoldAxis = true;
        if (sl.HasCrease)
        {
            // At the segment start the centre has not moved across the crease: the reference extent is this pose's own.
            SlideShape(i, time, out SurfaceFrame start, out Affine local, out _, out _, out _, out _);
            sl.CreaseExtent = CreaseExtentOf(i, local, start.Rotate(sl.CreaseNormal));
        }

        SlidePose(i, time, out TrajectoryPose pose, out _, out _, out _, out _);
        return pose;
    }

    /// <summary>
    /// Puts back the slide state a turn search posed (its start orientation <paramref name="from"/>, axis hold and crease
    /// extent) and, when the search kept less than the whole turn, cuts <paramref name="turned"/> to the part
    /// <paramref name="kept"/> and holds the axis there (a turn cut to nothing keeps the segment's forward sign).
    /// </summary>
    private void KeepSlideTurnPart(int i, Quaternion from, bool holdBefore, float creaseBefore, float kept, ref Quaternion turned, ref float turnedSign)
    {
        ref SlideState sl = ref _slide[i];
        sl.Orientation = from;
        sl.HoldAxis = holdBefore;
        sl.CreaseExtent = creaseBefore;
        if (kept < 1f)
        {
            turned = TurnPart(from, turned, kept);
            turnedSign = kept > 0f ? turnedSign : sl.ForwardSign;
            sl.HoldAxis = true;
        }
    }

    /// <summary>
    /// How far (m, negative, or 0 when it is not in) sliding body <paramref name="i"/>'s current pose reaches into its
    /// crease surface's collider at <paramref name="time"/>, <paramref name="frame"/> its support's frame there. Counted
    /// from the extent it had less this depth, a crease segment's move across the crease starts the body touching that
    /// surface: counted from a pose already inside it, the move kept that depth to the segment's end and the rest after
    /// it. A take-off whose speed the energy correction cut (1.03 to 0.81 m/s) un-stretched a hull at once from the
    /// collision's 1.093 to the free 1.075, 2.9 mm into the wall and 1.5 mm into the ceiling queued beside it; the slide
    /// on the wall stood it on the wall, but the crease with the ceiling, met at the same instant, held it 1.5 mm in the
    /// ceiling, and it rested there (soak world aXsrzE1aioA2). A depth within the contact tolerance is round-off of a
    /// touch, left as it is. Both the crease plane and the collider must be entered (a box's face plane reaches past the
    /// box); the shallower of the two counts. Nor where the two surfaces are less than 30 degrees apart: the move out runs
    /// along the support, depth over the sine between them, and there it would carry the body more than twice the depth.
    /// </summary>
    private float CreaseDepth(int i, double time, in SurfaceFrame frame)
    {
        ref readonly SlideState sl = ref _slide[i];
        if (sl.CreaseSurface.Kind != SurfaceKind.Collider || sl.CreaseSurface.IsBody)
        {
            return 0f;
        }

        Vector3 m = frame.Rotate(sl.CreaseNormal);
        AcrossCrease(frame.Rotate(sl.Normal), m, out float sin);
        if (!(sin >= 0.5f))
        {
            return 0f;
        }

        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        Double3 lowest = pose.Center + ShapeSupport.SupportWorld(_shape[i], pose.Local, -m);
        float plane = (float)Double3.Dot(lowest - SurfaceFrameAt(sl.CreaseSurface, time).Origin, m);
        float gap = MathF.Max(plane, ColliderDistance(i, pose, sl.CreaseSurface.Index, time, out _, out _));
        return gap < -ContactTolerance ? gap : 0f;
    }

    /// <summary>Body <paramref name="i"/>'s extent along the crease normal <paramref name="m"/> (world) in shape pose <paramref name="local"/>.</summary>
    private float CreaseExtentOf(int i, in Affine local, Vector3 m) => -Vector3.Dot(ShapeSupport.SupportWorld(_shape[i], local, -m), m);

    /// <summary>
    /// The unit direction in the support plane, across the crease, away from the crease surface (world), and the sine of
    /// the angle between the two surfaces' normals (how far the centre moves along it per unit of extent).
    /// </summary>
    private static Vector3 AcrossCrease(Vector3 n, Vector3 m, out float sin)
    {
        Vector3 u = m - Vector3.Dot(m, n) * n;
        sin = u.Length();
        return sin > 0f ? u / sin : Vector3.Zero;
    }

    /// <summary>The first point of the global slide grid strictly after <paramref name="time"/> (by more than round-off).</summary>
    private static double NextGridTime(double time)
    {
        double k = Math.Floor(time / SlideGrid) + 1.0;
        double next = k * SlideGrid;
        while (next <= time + 1e-9 * Math.Max(1.0, Math.Abs(time)))
        {
            k += 1.0;
            next = k * SlideGrid;
        }

        return next;
    }

    /// <summary>Local time (from the segment start) at which the segment's speed reaches zero along a straight path; +inf if never.</summary>
    private double SlideStopTime(in SlideState sl)
    {
        float speed = sl.Velocity.Length();
        if (!double.IsPositiveInfinity(sl.SegmentEnd) || !(speed > 0f))
        {
            return double.PositiveInfinity;
        }

        float along = Vector3.Dot(sl.Acceleration, sl.Velocity / speed);
        return along < 0f ? speed / (double)-along : double.PositiveInfinity;
    }

    /// <summary>Body <paramref name="i"/>'s slide shape at <paramref name="time"/> (within the current segment): the support's frame, the shape's pose about its centre, and the in-plane offset and velocity (frame coordinates).</summary>
    private void SlideShape(int i, double time, out SurfaceFrame frame, out Affine local, out Quaternion q, out float stretch, out float sign, out Vector3 v)
    {
        ref readonly SlideState sl = ref _slide[i];
        frame = SurfaceFrameAt(sl.Support, time);
        float tau = (float)(time - sl.SegmentStart);
        v = sl.Velocity + sl.Acceleration * tau;
        ref readonly BodyState b = ref _body[i];
        bool rigid = SlidesRigid(sl);
        stretch = rigid ? 1f : Stretch.FreeSpace(v.Length(), b.Style);
        if (!rigid && _relax[i].Active)
        {
            // A freed squash sliding on relaxes from its squash's stretch to the slide's (see RelaxingInSlide).
            stretch = _relax[i].StretchAt(time, stretch);
        }

        Quaternion turn = sl.Orientation;
        sign = sl.ForwardSign;
        if (!rigid && !double.IsPositiveInfinity(sl.SegmentEnd) && !sl.HoldAxis)
        {
            Alignment.Align(ref turn, ref sign, v);
        }

        q = frame.Unrotated ? turn : Quaternion.Normalize(frame.Rotation * turn);
        local = Affine.FromRotationScale(q, Stretch.Scale(stretch, _deformation), Vector3.Zero);
    }

    /// <summary>
    /// True when sliding body <paramref name="i"/> is still relaxing at <paramref name="time"/> from a squash a pair
    /// contact cut short (docs/model.md, "Decision (freed squash)"): freed, it met its collider at once and slid on
    /// (a grazing touch slides at once), and its stretch goes on from the squash's to the slide's, its axis held, so the
    /// slide's pose (its lowest point on the surface) does not jump. Not on a body or picked up (those slide rigid).
    /// </summary>
    private bool RelaxingInSlide(int i, double time) => _relax[i].Active && time < _relax[i].End && !SlidesRigid(_slide[i]);

    /// <summary>
    /// True when a slide is on a body support: there the body slides undeformed with its axis held, as it rests on a body
    /// (the stacking rules never deform what a body carries). Stretched along its motion and turned onto it, as on a
    /// collider, a box sliding on a box stood up on its side, twice as tall, into the box above it.
    /// </summary>
    private static bool SlidesRigid(in SlideState sl) => sl.Support.Kind == SurfaceKind.Body || sl.PickedUp;

    /// <summary>Body <paramref name="i"/>'s slide pose at <paramref name="time"/> (within the current segment).</summary>
    private void SlidePose(int i, double time, out TrajectoryPose pose, out Quaternion q, out float stretch, out float sign, out Vector3 velocity)
    {
        ref readonly SlideState sl = ref _slide[i];
        SlideShape(i, time, out SurfaceFrame frame, out pose.Local, out q, out stretch, out sign, out Vector3 v);
        float tau = (float)(time - sl.SegmentStart);
        Vector3 x = sl.Offset + (sl.Velocity + 0.5f * tau * sl.Acceleration) * tau;
        Vector3 n = frame.Rotate(sl.Normal);
        // The lowest point lies on the surface: the centre's height follows the shape's extent along the normal.
        float height = -Vector3.Dot(ShapeSupport.SupportWorld(_shape[i], pose.Local, -n), n);
        Vector3 offset = frame.Rotate(x) + height * n;
        if (sl.HasCrease)
        {
            // In a crease the body also keeps touching the second surface: as its stretch runs down it widens toward
            // that surface too (un-stretching a cylinder sliding along a wall-ceiling crease dug 7.9 mm into the
            // ceiling), so the centre moves across the crease, in the support plane, by the change of its extent.
            Vector3 m = frame.Rotate(sl.CreaseNormal);
            Vector3 across = AcrossCrease(n, m, out float sin);
            if (sin > 0f)
            {
                offset += ((CreaseExtentOf(i, pose.Local, m) - sl.CreaseExtent) / sin) * across;
            }
        }

        if (_deformation == DeformationMode.Planar)
        {
            offset.Z = (float)(_cz[i] - frame.Origin.Z);
        }

        pose.Center = frame.Origin + offset;
        velocity = frame.PointVelocity(offset) + frame.Rotate(v);
    }

    /// <summary>Sets sliding body <paramref name="i"/>'s state to its slide pose at <paramref name="time"/>.</summary>
    private void AdvanceSlide(int i, double time)
    {
        ref readonly Surface support = ref _slide[i].Support;
        if (support.Kind == SurfaceKind.Body && BodySupportAlive(support) && !CanSupport(support.Index))
        {
            // A body support that stopped holding it carried it up to that instant: it is about to fall from there.
            return;
        }

        SlidePose(i, time, out TrajectoryPose pose, out Quaternion q, out float s, out float sign, out Vector3 v);
        if (_relax[i].Active && time >= _relax[i].End)
        {
            // Run its course: the stretch is the slide's own from here (ending it changes nothing).
            _relax[i].Active = false;
        }

        SetCenter(i, pose.Center);
        SetOrientation(i, q);
        _stretch[i] = s;
        _sign[i] = sign;
        SetVelocityState(i, v);
    }

    /// <summary>
    /// Predicts sliding body <paramref name="i"/>'s next event in [t, end]: it stops, friction's direction is refreshed,
    /// its support is gone or ends under it, or it hits another collider.
    /// </summary>
    private void PredictSlide(StepLane lane, int i, double t, double end, out BodyEvent e)
    {
        e = default;
        e.Collider = -1;
        e.Time = end;
        ref readonly SlideState sl = ref _slide[i];
        if (!SurfaceAlive(sl.Support) || (sl.HasCrease && !SurfaceAlive(sl.CreaseSurface)) ||
            (sl.Support.Kind == SurfaceKind.Body && !BodySupportHolds(sl.Support)) ||
            Vector3.Dot(_gravity, SurfaceFrameAt(sl.Support, t).Rotate(sl.Normal)) > 0f)
        {
            // Gone, or (a body) no longer holding it (it takes off, slides, is knocked away), or gravity (which the game
            // may change) pulls the body off it: it leaves the surface.
            e.Kind = BodyEventKind.SupportLost;
            e.Time = t;
            return;
        }

        double stop = sl.SegmentStart + SlideStopTime(sl);
        if (stop <= e.Time)
        {
            e.Kind = BodyEventKind.SlideStop;
            e.Time = Math.Max(stop, t);
        }

        if (sl.SegmentEnd <= e.Time)
        {
            e.Kind = BodyEventKind.SlideSegment;
            e.Time = Math.Max(sl.SegmentEnd, t);
        }

        double horizon = e.Time - t;
        if (!(horizon > 0.0))
        {
            return;
        }

        var trajectory = new SlideTrajectory { World = this, Body = i, Start = t };
        trajectory.Bind();
        int supportCollider = sl.Support.Kind == SurfaceKind.Collider && !sl.Support.IsBody ? sl.Support.Index : -1;
        int creaseCollider = sl.HasCrease && sl.CreaseSurface.Kind == SurfaceKind.Collider && !sl.CreaseSurface.IsBody ? sl.CreaseSurface.Index : -1;
        // The crease ends where its second surface does (there the body leaves it and finds its support again), and a
        // finite support can end under the body: where the body no longer touches either, it falls.
        LeaveFiniteSurface(i, creaseCollider, t, ref horizon, ref e);
        LeaveFiniteSurface(i, supportCollider, t, ref horizon, ref e);
        LeaveBodySurface(i, t, ref horizon, ref e);

        // Nothing to search when every collider is the support or the crease surface: a slide on a body (or a frame)
        // searches even a world's only collider.
        int skipped = (supportCollider >= 0 ? 1 : 0) + (creaseCollider >= 0 && creaseCollider != supportCollider ? 1 : 0);
        if (_colliderCount <= skipped || !(horizon > 0.0))
        {
            return;
        }

        Double3 center = CenterOf(i);
        float radius = trajectory.Reach;
        float travel = trajectory.MaxDisplacement(0.0, horizon);
        Vector3 p = center.ToVector3();
        float extent = radius + travel + 4f * ContactTolerance + BoundsSlack(p);
        int candidates = GatherCandidates(lane, new Aabb(p - new Vector3(extent), p + new Vector3(extent)));
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (c == supportCollider || c == creaseCollider || !Touches(i, c) || BelowSupportPlane(c, supportCollider, sl, t, center, extent))
            {
                continue;
            }

            if (OutOfReach(c, center, radius, trajectory.MaxDisplacement(0.0, horizon) + ColliderTravelBound(c, (float)horizon) + 2f * ContactTolerance))
            {
                continue;
            }

            var pair = new ColliderPair<SlideTrajectory> { World = this, Trajectory = trajectory, Body = i, Collider = c, Start = t };
            TimeOfImpact.Search(ref pair, horizon, out ToiResult r);
            if (r.Outcome != ToiOutcome.Separated && (r.Time < horizon || e.Kind == BodyEventKind.None))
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

    /// <summary>
    /// True when collider <paramref name="c"/> lies wholly on the inner side of the slide's support plane (within the
    /// contact tolerance), both colliders standing still: the next tile of a tiled floor, or a box sunk in it. The slide
    /// keeps the body on the outer side of that plane until it leaves its support (the horizon ends there), and a convex
    /// collider below the plane can meet it only along the plane, at no normal speed: such a collider is skipped as the
    /// support itself is. Searching it instead reported a hit at the joint, with the normal of whichever feature GJK
    /// found (the tile's side face: a bounce back off a flat floor; its top: a slide on it, whose search met the first
    /// tile the same way, for ever). A half-space's plane crosses every plane it is not parallel to: it counts as below
    /// over the stretch of the support plane the body can reach before the horizon, the disc of radius
    /// <paramref name="reach"/> about the foot of <paramref name="center"/>.
    /// </summary>
    private bool BelowSupportPlane(int c, int supportCollider, in SlideState sl, double t, Double3 center, float reach)
    {
        if (supportCollider < 0 || _colliders[supportCollider].IsMoving || _colliders[c].IsMoving)
        {
            return false;
        }

        SurfaceFrame frame = SurfaceFrameAt(sl.Support, t);
        Vector3 n = frame.Rotate(sl.Normal);
        ref readonly ColliderState k = ref _colliders[c];
        ColliderPoseAt(c, t, out Double3 position, out Quaternion orientation);
        Vector3 relative = (position - frame.Origin).ToVector3();
        if (k.Kind == ColliderKind.HalfSpace)
        {
            // Its plane rises over the support plane, from its height at the centre's foot, by the reach times its tilt's
            // tangent. (Taken for the plane's own half by a float cosine within 1e-6 of 1, a tilt of up to 1.4 mrad: a
            // wide disc sliding on a floor hull whose top dips into the floor at 1.06 mrad was not searched against the
            // floor and sank 0.15 mm into it over 0.14 m, soak world 9ZAUilcGBVH1.)
            Vector3 m = k.Normal;
            float cos = Vector3.Dot(m, n);
            if (!(cos > 0f))
            {
                return false;
            }

            float sin = Vector3.Cross(m, n).Length();
            Double3 foot = center - Double3.Dot(center - frame.Origin, n) * new Double3(n);
            // The half-space's height over the support plane at the foot, times the cosine (no division near 0).
            double rise = Double3.Dot(position - foot, m);
            return rise + ((double)reach * sin) <= (double)ContactTolerance * cos;
        }

        var solid = new MappedShape(_colliderShape[c], Affine.FromRotationScale(orientation, Vector3.One, relative));
        return Vector3.Dot(solid.Support(n), n) <= ContactTolerance;
    }

    /// <summary>
    /// When sliding body <paramref name="i"/> stops touching box or hull <paramref name="c"/> (none: -1; a half-space never
    /// ends) within [<paramref name="t"/>, t + <paramref name="horizon"/>], the event becomes the support's loss at that
    /// time (bisected to round-off) and the horizon shrinks to it.
    /// </summary>
    private void LeaveFiniteSurface(int i, int c, double t, ref double horizon, ref BodyEvent e)
    {
        if (c < 0 || _colliders[c].Kind == ColliderKind.HalfSpace)
        {
            return;
        }

        SlidePose(i, t + horizon, out TrajectoryPose last, out _, out _, out _, out _);
        if (!(ColliderDistance(i, last, c, t + horizon, out _, out _) > 4f * ContactTolerance))
        {
            return;
        }

        double lo = 0.0, hi = horizon;
        for (int k = 0; k < 48; k++)
        {
            double mid = 0.5 * (lo + hi);
            SlidePose(i, t + mid, out TrajectoryPose m, out _, out _, out _, out _);
            if (ColliderDistance(i, m, c, t + mid, out _, out _) > 4f * ContactTolerance)
            {
                hi = mid;
            }
            else
            {
                lo = mid;
            }
        }

        e.Kind = BodyEventKind.SupportLost;
        e.Time = t + lo;
        horizon = lo;
    }

    /// <summary>
    /// When sliding body <paramref name="i"/>, sliding on a body support, stops touching that body (as the body is posed
    /// then) within [<paramref name="t"/>, t + <paramref name="horizon"/>], the event becomes the support's loss at that
    /// time (bisected to round-off) and the horizon shrinks to it: it slid off the body's edge, and falls.
    /// </summary>
    private void LeaveBodySurface(int i, double t, ref double horizon, ref BodyEvent e)
    {
        ref readonly Surface s = ref _slide[i].Support;
        if (s.Kind != SurfaceKind.Body || !BodySupportAlive(s) || !(horizon > 0.0))
        {
            return;
        }

        if (!(SlideBodyGap(i, s.Index, t + horizon) > 4f * ContactTolerance))
        {
            return;
        }

        double lo = 0.0, hi = horizon;
        for (int k = 0; k < 48; k++)
        {
            double mid = 0.5 * (lo + hi);
            if (SlideBodyGap(i, s.Index, t + mid) > 4f * ContactTolerance)
            {
                hi = mid;
            }
            else
            {
                lo = mid;
            }
        }

        e.Kind = BodyEventKind.SupportLost;
        e.Time = t + lo;
        horizon = lo;
    }

    /// <summary>The distance between sliding body <paramref name="i"/>'s slide pose and body <paramref name="j"/>'s pose as a support at <paramref name="time"/>.</summary>
    private float SlideBodyGap(int i, int j, double time)
    {
        SlidePose(i, time, out TrajectoryPose pose, out _, out _, out _, out _);
        BodySupportPose(j, time, out Double3 center, out _, out Affine local);
        return BodyDistance(i, pose, j, new TrajectoryPose { Center = center, Local = local }, out _, out _);
    }

    /// <summary>Ends body <paramref name="i"/>'s slide at <paramref name="time"/> (its state is there) with a rest on its support.</summary>
    private void EndSlideAtRest(StepLane lane, int i, double time)
    {
        ref readonly SlideState sl = ref _slide[i];
        lane.Push(new CartoonEvent(CartoonEventKind.SlideEnded, Handle(i), sl.Collider, time, CenterOf(i).ToVector3(), SurfaceFrameAt(sl.Support, time).Rotate(sl.Normal), 0f));
        // The slide has slowed to (almost) nothing: stand still, undeformed, where it is, the lowest point kept on the
        // surface (rounding up from the last of the slide stretch widens the body across its axis).
        Vector3 n = SurfaceFrameAt(sl.Support, time).Rotate(sl.Normal);
        float before = -Vector3.Dot(ShapeSupport.SupportWorld(_shape[i], LocalPoseOf(i), -n), n);
        SetVelocityState(i, Vector3.Zero);
        _stretch[i] = 1f;
        float after = -Vector3.Dot(ShapeSupport.SupportWorld(_shape[i], LocalPoseOf(i), -n), n);
        if (_deformation == DeformationMode.Planar)
        {
            n.Z = 0f;
        }

        SetCenter(i, CenterOf(i) + (after - before) * n);
        DropOntoSupport(i, time, sl.Support, n);
        EnterRest(lane, i, time, sl.Support, sl.Normal, sl.Collider);
    }

    /// <summary>
    /// A slide that runs into a second surface without a visible bounce, both pressed by gravity (a crease: floor and
    /// wedge) or the second pressed through the first (a slope running down into a wall, <see cref="CreaseCarries"/>):
    /// sliding on either alone, the two would hand the body to each other at the same instant for ever. If it still
    /// moves along the crease, or gravity along the crease line beats friction, it slides along that line (both surfaces
    /// push back what is across it); otherwise it rests on the surface pressed hardest (a rest there that friction alone
    /// cannot hold is kept by the crease, <see cref="HeldInCrease(StepLane, int, Vector3, double)"/>). A second surface
    /// the body is leaving, met by its axis's turn, is left whether or not it makes a crease (<see cref="LeavesSurfaceItTurnsInto"/>).
    /// True when handled.
    /// </summary>
    private bool RestInCrease(StepLane lane, int i, in BodyEvent e, ColliderId collider)
    {
        ref SlideState sl = ref _slide[i];
        if (!SurfaceAlive(sl.Support))
        {
            return false;
        }

        SurfaceFrame frame = SurfaceFrameAt(sl.Support, e.Time);
        Vector3 n1 = frame.Rotate(sl.Normal);
        Vector3 n2 = e.Normal;
        Surface other = ColliderSurface(e.Collider, e.Point, e.Time);
        SurfaceFrame otherFrame = SurfaceFrameAt(other, e.Time);
        Vector3 relative = VelocityOf(i) - otherFrame.PointVelocity(Vector3.Zero);
        float press1 = -Vector3.Dot(_gravity, n1), press2 = -Vector3.Dot(_gravity, n2);
        Vector3 line = Vector3.Cross(n1, n2);
        float sin = line.Length();
        // A surface the body is leaving, met by its axis's turn onto its curving path, is not collided with either, crease
        // or not: gravity pressing the body into the wall it slides on (not into the one it met) had the collision start
        // with the body moving away from that one. A cylinder bounced off a wall at 1.0 m/s onto the wall beside it, where
        // gravity along that wall curved its slide and its turn swept its flat end's rim into the first wall at 1.2 m/s:
        // collided there, taken off and slid again every 0.09 ms, it lagged for good (soak world c3nyQrv0Fsq2). (Not a
        // surface parallel to the support: a slide along it neither leaves nor meets it.)
        if (!(sin < 1e-3f) && LeavesSurfaceItTurnsInto(lane, i, e, frame, relative))
        {
            return true;
        }

        // Nor one it is leaving that only its growing stretch reaches back to (CartoonWorld.SlideAwayStretch.cs).
        if (!(sin < 1e-3f) && EasesStretchAwayFrom(lane, i, e, frame, n2, relative))
        {
            return true;
        }

        // (Gravity need not press the second surface itself: a slope running down into a wall presses the body into the
        // wall through the slope. Left to hand the body over, a box slid from still into such a wall, left it at the
        // bounce floor, met the slope again and slid back into the wall at one instant until its budget ran out, every
        // step: soak world 6yt_ffk8BTz2. The share floor keeps a floor meeting a wall, which round-off tilts by 1e-8,
        // what it was: no crease.)
        // Faster than the bounce floor it bounces, but not a contact slower than SlideSpeed that the collision plays
        // without a bounce (slower than the rest speed, or too low to see): that slides on the second surface, whose
        // slide brings the body back onto the first at a few mm/s, and so on. Refused by the floor alone, a hull body
        // created in a V between a box's face and a hull's face (129 degrees apart) met each at 2-4 mm/s, was squashed
        // for 0.03 ms and slid on the other for 0.8 ms, 80-160 events a step, lagging every other step (soak world
        // 2FSWJ8G0LBk2).
        // (Only under the slide's own stop speed: a faster contact squashes visibly, and taken at once into the crease
        // without that squash, bodies slid 3.5 mm and rested 1.5 mm inside hulls.)
        float approach = -Vector3.Dot(relative, n2);
        // (Nor a bounce too low to see against the slide's own push into the surface, for a body that cannot squash: the
        // collision measures it against gravity's press alone, and bounces off a wall gravity does not press however
        // slowly, at the floor at least, though the steep slope running down into it pushes the body there. Bounced, a rigid hexagon slid from still on a 76 degree slope into a box's face 4 um away, met it at
        // 2 mm/s, bounced onto the slope and slid back, every 1.3 ms, 152 events a step, for ever: TakeOffTurnTests.)
        bool bounces = approach > MinBounceSpeed && (approach >= SlideSpeed ||
            (ClassifyContact(i, relative, n2, Vector3.Dot(otherFrame.PointVelocity(Vector3.Zero), n2) > 0f, out _) != CollisionOutcome.Slide &&
             !BounceHiddenBySlidePush(i, approach, frame.Rotate(sl.Acceleration), n2)));
        if (bounces || !(press1 > 0f) || sin < 1e-3f)
        {
            return false;
        }

        line /= sin;
        // A moving support that carries the body into the second surface presses it there by friction, gravity or not:
        // left to bounce, a box carried into a wall by the box under it met the wall at 0.4, 0.2, 0.1 ... m/s, then at the
        // 1 mm/s bounce floor, 174 events in one step, and hung on the wall in a collision while its support slid away.
        bool dragged = SupportDragsInto(i, e.Time, sl.Support, frame, n1, other, n2, line);
        if (!dragged && !(press2 > 0f || CreaseCarries(n1, n2, 1e-4f)))
        {
            return false;
        }

        // Two faces within the grazing slope of one plane make no crease to stop in: a grazing touch that carries the
        // body across their line onto the second face slides on along it, as a grazing touch from free flight does
        // (BeginCollision). Taken for a crease, a disc sliding at 1.13 m/s off a floor hull whose top dips under the
        // floor at 1.06 mrad stopped dead where the two meet, its speed across the line lost (found tracing soak world
        // 9ZAUilcGBVH1). (Steeper creases keep their rule: handed over, a body would ride up the one and back.)
        // Only a touch its motion carries it onto (its centre closing on the second face): handed across, it leaves the
        // first at once, and a body whose own widening (its stretch easing as friction slows it) meets the face it just
        // left is not crossing onto that one. Handed back there, a sphere sliding at 2.27 m/s off a 1.08 degree floor
        // wedge's foot met the floor again at once, and so on, losing 0.8 mm/s a round: 387 events a step, lagging for
        // good (soak world 4HSjPGcattH1, with this rule as first written).
        Vector3 onto = relative - Vector3.Dot(relative, n2) * n2;
        Vector3 across = onto - Vector3.Dot(onto, line) * line;
        if (approach > 0f && sin <= GrazingSlope && approach <= GrazingSlope * onto.Length() && across.LengthSquared() >= SlideSpeed * SlideSpeed && OnFace(other, n2, e.Time))
        {
            return false;
        }

        float along = MathF.Abs(Vector3.Dot(_gravity, line));
        float pressed = (_gravity - Vector3.Dot(_gravity, line) * line).Length();
        if (dragged || along > _body[i].Style.Friction * pressed || Vector3.Dot(relative, line) * Vector3.Dot(relative, line) > SlideSpeed * SlideSpeed)
        {
            // Gravity or the body's own speed carries it along the crease, or its support drags it into the second surface:
            // it slides along the line both surfaces share.
            if (sl.HasCrease)
            {
                return false;
            }

            sl.HasCrease = true;
            sl.CreaseSurface = other;
            sl.Crease = frame.Unrotate(line);
            sl.CreaseNormal = frame.Unrotate(n2);
            if (StartSlideSegment(lane, i, e.Time))
            {
                return true;
            }

            // Nothing pulls it along the line after all (gravity along it, 1e-28 m/s^2, beats a frictionless body's
            // friction, but its square is 0 in float): it rests in the crease as below, on the surface pressed hardest.
            // Rested on the support it slid on, a frictionless cylinder in a box's wall-wall crease, gravity pressing that
            // wall by 1e-9 of its weight and the other by all of it, was let go at once (the support carried no share of
            // the weight), met the wall again at no speed and rested there again, at one instant until its budget ran
            // out, every step (soak world 63N8ucl0hMR2).
            sl.HasCrease = false;
        }

        RestInCreaseOn(lane, i, e.Time, press2 > press1, other, e.Collider, collider, n1, n2);
        return true;
    }

    /// <summary>
    /// Ends body <paramref name="i"/>'s slide at <paramref name="time"/> (its state is there) with a rest in the crease its
    /// support (unit normal <paramref name="n1"/>, world) makes with collider <paramref name="other"/> (index
    /// <paramref name="otherIndex"/>, handle <paramref name="collider"/>, unit normal <paramref name="n2"/>): on the
    /// support, or with <paramref name="onOther"/> on the other surface, standing on it; the undeformed body is kept out
    /// of the surface beside it.
    /// </summary>
    private void RestInCreaseOn(StepLane lane, int i, double time, bool onOther, in Surface other, int otherIndex, ColliderId collider, Vector3 n1, Vector3 n2)
    {
        ref SlideState sl = ref _slide[i];
        Vector3 restOn = n1, beside = n2;
        int besideCollider = otherIndex;
        if (onOther)
        {
            besideCollider = sl.Support.Kind == SurfaceKind.Collider && !sl.Support.IsBody ? sl.Support.Index : -1;
            sl.Support = other;
            sl.Normal = SurfaceFrameAt(other, time).Unrotate(n2);
            sl.Collider = collider;
            (restOn, beside) = (n2, n1);
        }

        EndSlideAtRest(lane, i, time);
        bool moved = false;
        if (onOther)
        {
            // The slide kept the lowest point on the surface it slid along, posed for that surface (turned onto its line):
            // that pose can reach into the surface it now rests on. The rest stands on its support.
            var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
            float d = ColliderDistance(i, pose, otherIndex, time, out _, out _);
            if (d < 0f)
            {
                Vector3 up = restOn;
                if (_deformation == DeformationMode.Planar)
                {
                    up.Z = 0f;
                }

                SetCenter(i, CenterOf(i) - d * up);
                moved = true;
            }
        }

        if (besideCollider >= 0)
        {
            // Undeformed, the body is wider across its old axis: keep it out of the crease's other surface by moving it
            // along the surface it rests on, away from the other one.
            var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
            float d = ColliderDistance(i, pose, besideCollider, time, out _, out _);
            Vector3 away = beside - Vector3.Dot(beside, restOn) * restOn;
            float spread = away.Length();
            if (d < 0f && spread > 1e-3f)
            {
                away /= spread;
                SetCenter(i, CenterOf(i) + (-d / Vector3.Dot(away, beside)) * away);
                moved = true;
            }
        }

        if (moved)
        {
            SurfaceFrame rest = SurfaceFrameAt(_rest[i].Support, time);
            _rest[i].CenterOffset = rest.Unrotate((CenterOf(i) - rest.Origin).ToVector3());
        }
    }

    /// <summary>
    /// Ends body <paramref name="i"/>'s slide at <paramref name="time"/> (its state is there), stopped, with a rest: along a
    /// crease whose support carries no share of the weight there and the crease surface all of it
    /// (<see cref="SupportCarriesShare"/>), on the crease surface (<see cref="RestInCreaseOn"/>); otherwise on its support.
    /// </summary>
    private void EndStoppedSlideAtRest(StepLane lane, int i, double time)
    {
        ref readonly SlideState sl = ref _slide[i];
        if (sl.HasCrease && IsLiveCollider(sl.CreaseSurface) && SurfaceAlive(sl.Support))
        {
            SurfaceFrame frame = SurfaceFrameAt(sl.Support, time);
            Vector3 n1 = frame.Rotate(sl.Normal), n2 = frame.Rotate(sl.CreaseNormal);
            if (!SupportCarriesShare(n1, n2) && SupportCarriesShare(n2, n1))
            {
                // The rest's test keeps a rest in a crease only on a support that carries a share of the weight in it:
                // rested on its support, a ball sliding on a wall along its crease with the floor, gravity then turned
                // onto the floor (the wall pressed by 1e-7 of the weight), was let go as it stopped and met the floor at
                // no speed (GravityTurnRestTests).
                Surface crease = sl.CreaseSurface;
                RestInCreaseOn(lane, i, time, onOther: true, crease, crease.Index, ColliderHandle(crease.Index), n1, n2);
                return;
            }
        }

        EndSlideAtRest(lane, i, time);
    }

    /// <summary>
    /// True when sliding body <paramref name="i"/>, meeting the surface of <paramref name="e"/> (<paramref name="relative"/>
    /// its velocity against that surface, world), is leaving it and was handled: its centre moves away from the surface
    /// and its slide would not bring it back within <see cref="SupportReach"/> (the excursion <c>v² / 2a</c> along the
    /// normal, <c>a</c> the slide's acceleration toward the surface), so what met the surface is its axis's turn onto its
    /// curving path, not its motion. The slide then goes on from here with its axis held (its speed away from the surface
    /// kept) until its segment ends; it meets the surface again when its motion brings it back, by the usual rules. A
    /// crease taking it dropped that speed at once: a hull that left a wall at 0.97 m/s onto the floor slid on along the
    /// crease at the 0.70 m/s it had along the crease line, its 0.67 m/s away from the wall lost (soak world 4AS6hyyt3MK1);
    /// a collision taking it, where gravity does not press the body into that surface, started with the body leaving it.
    /// False (the crease and collision rules decide) when it approaches or touches the surface, or its axis does not turn.
    /// </summary>
    private bool LeavesSurfaceItTurnsInto(StepLane lane, int i, in BodyEvent e, in SurfaceFrame frame, Vector3 relative)
    {
        ref readonly SlideState sl = ref _slide[i];
        Vector3 n2 = e.Normal;
        float away = Vector3.Dot(relative, n2);
        if (!(away > 0f) || sl.HoldAxis || SlidesRigid(sl) || RelaxingInSlide(i, e.Time) || double.IsPositiveInfinity(sl.SegmentEnd))
        {
            // (A straight segment's axis is fixed, and a held, rigid or relaxing one does not turn: what met the surface
            // then is not a turn, and holding the axis again would meet it again at once.)
            return false;
        }

        float back = -Vector3.Dot(frame.Rotate(sl.Acceleration), n2);
        if (away * away <= 2f * MathF.Max(back, 0f) * SupportReach)
        {
            // Gravity brings it back within the contact reach at once: it is touching the surface, as a crease has it.
            return false;
        }

        if (!StartSlideSegment(lane, i, e.Time, holdAxis: true))
        {
            EndSlideAtRest(lane, i, e.Time);
        }

        return true;
    }

    /// <summary>Ends body <paramref name="i"/>'s slide at <paramref name="time"/> into free flight (its support ended or is gone, or something hit it).</summary>
    private void EndSlideToFree(StepLane lane, int i, double time)
    {
        ref BodyState b = ref _body[i];
        ref readonly SlideState sl = ref _slide[i];
        lane.Push(new CartoonEvent(CartoonEventKind.SlideEnded, Handle(i), sl.Collider, time, CenterOf(i).ToVector3(), Vector3.Zero, VelocityOf(i).Length()));
        b.Mode = BodyMode.FreeSpace;
        if (_relax[i].Active && time < _relax[i].End)
        {
            // Still relaxing from a freed squash (see RelaxingInSlide): the axis stays held where the squash had it, as
            // in the free flight it slid from, rather than swinging the squashed shape onto the velocity at once.
            b.Flags |= BodyFlags.HoldAxis;
        }
        else
        {
            AlignForStart(lane, i, time);
        }

        RebaseFree(i, time);
    }

    /// <summary>A sliding body's pose over local time (the current segment).</summary>
    private struct SlideTrajectory : IBodyTrajectory
    {
        public CartoonWorld World;
        public int Body;
        public double Start;
        private FreeTrajectory _bound;
        private float _frameSpeed;
        private float _across;

        /// <summary>Prepares the motion bound from the body's state at <see cref="Start"/>.</summary>
        public void Bind()
        {
            ref readonly SlideState sl = ref World._slide[Body];
            SurfaceFrame frame = World.SurfaceFrameAt(sl.Support, Start);
            float tau = (float)(Start - sl.SegmentStart);
            ref readonly BodyState b = ref World._body[Body];
            // The in-plane motion is a parabola like free flight's; the centre's height change is bounded by the shape's.
            _bound = new FreeTrajectory
            {
                Velocity = frame.Rotate(sl.Velocity + sl.Acceleration * tau),
                Gravity = frame.Rotate(sl.Acceleration),
                Orientation = World.OrientationOf(Body),
                ForwardSign = World._sign[Body],
                MaxStretch = b.Style.MaxStretch,
                StretchRate = b.Style.StretchRate,
                BoundingRadius = b.BoundingRadius,
                Deformation = World._deformation,
                FixedOrientation = double.IsPositiveInfinity(sl.SegmentEnd) || sl.HoldAxis || SlidesRigid(sl),
            };
            if (World._relax[Body].Active && !SlidesRigid(sl))
            {
                // The relax's stretch, between the squash's and the slide's own, bounded as free flight bounds it.
                ref readonly RelaxState relax = ref World._relax[Body];
                _bound.Relax = true;
                _bound.RelaxFrom = relax.From;
                _bound.RelaxElapsed = Start - relax.Start;
                _bound.RelaxDuration = relax.Duration;
            }

            _frameSpeed = World.SurfaceSpeedBound(sl.Support, (float)(World.CenterOf(Body) - frame.Origin).Length() + _bound.Reach);
            // In a crease the centre also moves across it by the change of the extent toward the crease surface over
            // the sine of the angle between the surfaces (at least 1e-3: a crease needs a line).
            _across = 0f;
            if (sl.HasCrease)
            {
                AcrossCrease(sl.Normal, sl.CreaseNormal, out float sin);
                _across = sin > 0f ? 1f / sin : 0f;
            }
        }

        public readonly float Reach => _bound.Reach;

        public readonly double JumpTime => _bound.JumpTime;

        public readonly void PoseAt(double tau, out TrajectoryPose pose) => World.SlidePose(Body, Start + tau, out pose, out _, out _, out _, out _);

        public readonly Vector3 CenterVelocity(double tau)
        {
            World.SlidePose(Body, Start + tau, out _, out _, out _, out _, out Vector3 v);
            return v;
        }

        public readonly Vector3 CenterVelocity(double tau, in TrajectoryPose at, in TrajectoryPose after) => CenterVelocity(tau);

        public readonly Vector3 ShapeShiftVelocity(double tau, in TrajectoryPose at, in TrajectoryPose after) =>
            World.SlideShapeShiftVelocity(Body, Start + tau, at.Local, after.Local);

        /// <summary>
        /// Along <paramref name="n"/>: the centre's in-plane parabola drops along it by exactly its lowest point there;
        /// the points' motion about the centre, the centre's shift along the support normal (the lowest point is kept on
        /// the surface, so the centre follows the shape's extent) and across a crease (that extent's change over the
        /// crease's sine) are each bounded by the shape's change, as in <see cref="MaxDisplacement"/>. A body sliding along
        /// a wall it touches, not toward it, so crosses the search's touching steps at once: bounded by its whole speed,
        /// each step went 5e-5 m / 6.6 m/s, and 4,096 of them fell short of a frame (soak world eU0NsEZn7Du2 lagged for good).
        /// </summary>
        public readonly float MaxApproach(Vector3 n, double t0, double t1) =>
            (_bound.CenterDrop(n, t0, t1) + (2f + _across) * _bound.ShapeChange(t0, t1)) * 1.0001f + 1e-7f + _frameSpeed * (float)(t1 - t0) * 1.0001f;

        public readonly float MaxDisplacement(double t0, double t1) => (2f + _across) * _bound.MaxDisplacement(t0, t1) + _frameSpeed * (float)(t1 - t0) * 1.0001f;
    }
}
