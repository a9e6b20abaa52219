using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// Stepping a driven body: follow the host (stretch s(|v|), minimal-rotation alignment with the forward switch), play
/// the collision phases from a reported impact, rest while the host rests on a support; in every mode keep the drawn
/// shape out of the active planes and blend the drawn centre's offset from the host's back to zero once nothing holds it.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Steps driven body <paramref name="i"/> from <paramref name="start"/> to <paramref name="end"/> (its host state is at <paramref name="end"/>).</summary>
    private void StepDriven(StepLane lane, int i, double start, double end)
    {
        ref DrivenState d = ref _driven[i];
        _previous[i] = SampleOf(i);
        KeepPreviousShapeRotation(i);
        // The host's velocity at the last step: every driven step ends by storing it as the body's velocity.
        Vector3 from = VelocityOf(i);
        if (d.PlanesStep != _stepCount)
        {
            d.Planes.Clear();
            d.PlanesStep = _stepCount;
        }

        if (_body[i].Mode == BodyMode.FreeSpace && d.Planes.Count == 0 && !d.HasPendingImpact && d.Offset == Vector3.Zero &&
            (_colliderCount == 0 || !ColliderWithinReach(i, ref d)))
        {
            FollowHost(i, from);
            MarkFlight(i, ref d);
            return;
        }

        int firstEvent = lane.EventCount;
        if (_colliderCount > 0 && ColliderWithinReach(i, ref d))
        {
            DetectDrivenColliders(lane, i, ref d, from, end);
        }

        if (d.HasPendingImpact)
        {
            d.HasPendingImpact = false;
            BeginDrivenCollision(lane, i, start, d.PendingImpact);
        }

        double since = start;
        if (_body[i].Mode == BodyMode.Collision)
        {
            ref DrivenCollision c = ref d.Collision;
            double mid = c.StartTime + c.Interpolation.TimeMid;
            if (!c.MaxSquashReported && mid <= end)
            {
                c.MaxSquashReported = true;
                lane.Push(new CartoonEvent(CartoonEventKind.MaxSquash, Handle(i), c.Plane.Collider, mid, c.Plane.Point.ToVector3(), c.Plane.Normal, 0f));
            }

            if (c.EndTime > end)
            {
                DrivenCollisionPose(i, end, HostOf(i), HostVelocityOf(i), HostOrientationOf(i), out Double3 center, out Quaternion q, out float s, out Quaternion shape);
                PushOutOfPlanes(i, ref d, ref center, q, s, shape, includeCollision: true);
                Publish(i, ref d, center, q, s, shape);
                FinishDrivenStep(lane, i, firstEvent);
                return;
            }

            // The collision ends inside the step: the drawn pose there (the host's, pushed out) is where free flight or rest takes over.
            double endTime = c.EndTime;
            float alpha = end > start ? (float)((endTime - start) / (end - start)) : 1f;
            // The host then: back from its state now along its velocity (the step's only record of its path).
            Vector3 hostVelocity = HostVelocityOf(i);
            Vector3 velocityThen = Vector3.Lerp(from, hostVelocity, alpha);
            Double3 hostThen = HostOf(i) - 0.5f * (velocityThen + hostVelocity) * (float)(end - endTime);
            DrivenCollisionPose(i, endTime, hostThen, velocityThen, HostOrientationOf(i), out Double3 atEnd, out Quaternion qEnd, out float sEnd, out _);
            PushOutOfPlanes(i, ref d, ref atEnd, qEnd, sEnd, ShapeRotationAt(i), includeCollision: true);
            d.Offset = (atEnd - hostThen).ToVector3();
            SetOrientation(i, qEnd);
            _stretch[i] = sEnd;
            _sign[i] = c.ForwardSignOut;
            Vector3 support = SupportNormal(ref d, true);
            if (support != Vector3.Zero && velocityThen.Length() < DrivenRestSpeed)
            {
                _body[i].Mode = BodyMode.Rest;
                lane.Push(new CartoonEvent(CartoonEventKind.CameToRest, Handle(i), c.Plane.Collider, endTime, atEnd.ToVector3(), support, 0f));
            }
            else
            {
                _body[i].Mode = BodyMode.FreeSpace;
                lane.Push(new CartoonEvent(CartoonEventKind.TakeOff, Handle(i), c.Plane.Collider, endTime, atEnd.ToVector3(), c.Plane.Normal, velocityThen.Length()));
            }

            since = endTime;
        }

        float decay = OffsetDecay((float)(end - since));
        Double3 drawn = HostOf(i) + d.Offset * decay;
        Quaternion frame = OrientationOf(i);
        float stretch;
        float sign = _sign[i];
        Vector3 v = HostVelocityOf(i);
        if (_body[i].Mode == BodyMode.Rest)
        {
            if (v.Length() > DrivenWakeSpeed || SupportNormal(ref d, false) == Vector3.Zero)
            {
                _body[i].Mode = BodyMode.FreeSpace;
                lane.Push(new CartoonEvent(CartoonEventKind.WokeUp, Handle(i), default, start, drawn.ToVector3(), Vector3.Zero, v.Length()));
            }
        }

        if (_body[i].Mode == BodyMode.Rest)
        {
            // Held: the frame does not follow the host's jitter, and what stretch is left relaxes to none.
            stretch = 1f + (_stretch[i] - 1f) * decay;
        }
        else
        {
            Alignment.AlignAlongPath(ref frame, ref sign, from, v, _gravity);
            stretch = Stretch.FreeSpace(v.Length(), _maxStretch[i], _stretchRate[i]);
        }

        Quaternion shapeRotation = ShapeRotationOf(i, frame);
        PushOutOfPlanes(i, ref d, ref drawn, frame, stretch, shapeRotation, includeCollision: false);
        _sign[i] = sign;
        Publish(i, ref d, drawn, frame, stretch, shapeRotation);
        if (_body[i].Mode == BodyMode.FreeSpace && v.Length() < DrivenRestSpeed)
        {
            Vector3 support = SupportNormal(ref d, false);
            if (support != Vector3.Zero)
            {
                _body[i].Mode = BodyMode.Rest;
                lane.Push(new CartoonEvent(CartoonEventKind.CameToRest, Handle(i), default, end, drawn.ToVector3(), support, 0f));
            }
        }

        FinishDrivenStep(lane, i, firstEvent);
    }

    /// <summary>
    /// Steady flight, nothing near: the drawn pose is the host's, stretched along its velocity and aligned along its path
    /// from velocity <paramref name="from"/> at the last step (the common case; the driven pass repeats it lane by lane).
    /// </summary>
    private void FollowHost(int i, Vector3 from)
    {
        Vector3 v = HostVelocityOf(i);
        Quaternion q = OrientationOf(i);
        float sign = _sign[i];
        Alignment.AlignAlongPath(ref q, ref sign, from, v, _gravity);
        SetOrientation(i, q);
        _sign[i] = sign;
        _stretch[i] = Stretch.FreeSpace(v.Length(), _maxStretch[i], _stretchRate[i]);
        SetCenter(i, HostOf(i));
        SetVelocityState(i, v);
        if (FollowsHostOrientation(i))
        {
            SetShapeRotation(i, Quaternion.Conjugate(q) * HostOrientationOf(i));
        }
    }

    private void Publish(int i, ref DrivenState d, Double3 center, Quaternion q, float s, Quaternion shapeRotation)
    {
        SetCenter(i, center);
        SetOrientation(i, q);
        _stretch[i] = s;
        SetVelocityState(i, HostVelocityOf(i));
        SetShapeRotation(i, shapeRotation);
        Vector3 offset = (center - HostOf(i)).ToVector3();
        // A residue under a micron is round-off: drop it so the body returns to the steady path.
        d.Offset = offset.LengthSquared() < 1e-12f ? Vector3.Zero : offset;
    }

    private void FinishDrivenStep(StepLane lane, int i, int firstEvent)
    {
        MarkFlight(i, ref _driven[i]);
        if (lane.EventCount - firstEvent > 1)
        {
            lane.SortEventsByTime(firstEvent);
        }

        AssertBodyInvariants(i);
    }

    /// <summary>The factor by which the offset shrinks over <paramref name="dt"/> seconds (time constant <see cref="DrivenBlendTime"/>).</summary>
    private static float OffsetDecay(float dt) => dt > 0f ? MathF.Exp(-dt / DrivenBlendTime) : 1f;

    /// <summary>The rest shape's rotation inside deformation frame <paramref name="frame"/>: the host's orientation seen from it, or none.</summary>
    private Quaternion ShapeRotationOf(int i, Quaternion frame) =>
        FollowsHostOrientation(i) ? Quaternion.Normalize(Quaternion.Conjugate(frame) * HostOrientationOf(i)) : Quaternion.Identity;

    /// <summary>The normal of an active plane gravity presses the body onto (at most 60° from level), or zero.</summary>
    private Vector3 SupportNormal(ref DrivenState d, bool includeCollision)
    {
        float g = _gravity.Length();
        if (!(g > 0f))
        {
            return Vector3.Zero;
        }

        Vector3 down = _gravity / g;
        for (int k = 0; k < d.Planes.Count; k++)
        {
            if (Vector3.Dot(d.Planes[k].Normal, down) <= -0.5f)
            {
                return d.Planes[k].Normal;
            }
        }

        return includeCollision && Vector3.Dot(d.Collision.Plane.Normal, down) <= -0.5f ? d.Collision.Plane.Normal : Vector3.Zero;
    }

    /// <summary>
    /// Starts a collision of driven body <paramref name="i"/> (its drawn pose is at <paramref name="time"/>) from a reported
    /// or detected impact: the interpolation is computed once from the relative velocities, the drawn stretch and the
    /// body's extent, as for a body CartoonSim moves itself (paper §3.4).
    /// </summary>
    private void BeginDrivenCollision(StepLane lane, int i, double time, in HostReport impact)
    {
        ref DrivenState d = ref _driven[i];
        ref BodyState b = ref _body[i];
        Vector3 n = impact.Normal;
        var point = new Double3(impact.Point);
        Vector3 velocityIn = impact.VelocityIn;
        Vector3 velocityOut = float.IsNaN(impact.VelocityOut.X) ? HostVelocityOf(i) : impact.VelocityOut;
        float normalSpeed = Vector3.Dot(velocityIn, n);
        if (b.Mode == BodyMode.Rest)
        {
            lane.Push(new CartoonEvent(CartoonEventKind.WokeUp, Handle(i), impact.Collider, time, CenterOf(i).ToVector3(), Vector3.Zero, velocityIn.Length()));
        }

        float stretchIn = _stretch[i];
        Quaternion orientation = OrientationOf(i);
        float sign = _sign[i];
        if (_shape[i].Kind == Shapes.ShapeKind.Sphere && MathF.Abs(stretchIn - 1f) <= 1e-5f)
        {
            // An undeformed sphere looks the same in any frame: its axis goes onto the line it comes in along.
            Alignment.Align(ref orientation, ref sign, velocityIn);
            _sign[i] = sign;
        }

        bool toRest = velocityOut.Length() < DrivenRestSpeed;
        float floor = VisibleBounceSpeed(i);
        Vector3 timingIn = velocityIn.Length() >= floor ? velocityIn : (velocityIn.LengthSquared() > 1e-20f ? Vector3.Normalize(velocityIn) * floor : -n * floor);
        // As for bodies CartoonSim moves: each phase timed no slower than a just-visible bounce (a rest's stretch back by the squash).
        float timingOut = toRest ? 0f : MathF.Max(velocityOut.Length(), floor);
        CollisionInterpolation interpolation = CollisionInterpolation.Compute(
            timingIn, toRest ? Vector3.Zero : velocityOut, toRest ? 0f : velocityOut.Length(), timingOut, stretchIn, b.Extent, b.Style, toRest);

        Vector3 axisIn = Alignment.PrincipalAxis(orientation) * sign;
        Vector3 axisMid = Vector3.Dot(axisIn, n) <= 1e-3f ? -n : n;
        Vector3 axisOut = toRest || velocityOut.LengthSquared() < MinBounceSpeed * MinBounceSpeed ? axisMid : -Vector3.Normalize(velocityOut);
        Turn(axisIn, axisMid, n, out Vector3 squashAxis, out float squashAngle);
        Turn(axisMid, axisOut, n, out _, out float stretchAngle);

        // As for a body CartoonSim moves: a turn about the contact point never moves the centre faster than the body
        // moves, so the collision lasts at least that long (a rigid style has no squash phases to hide it in).
        Double3 center = CenterOf(i);
        Vector3 arm = (center - point).ToVector3();
        float turnAngle = MathF.Abs(squashAngle) + MathF.Abs(stretchAngle);
        float turnSpeed = MathF.Max(MathF.Max(velocityIn.Length(), velocityOut.Length()), floor);
        float turnTime = turnAngle > 0f ? arm.Length() * turnAngle / turnSpeed : 0f;
        float duration = MathF.Max(interpolation.TimeOut, turnTime);
        float turnMid = interpolation.TimeOut > 0f
            ? interpolation.TimeMid * (duration / interpolation.TimeOut)
            : (turnAngle > 0f ? duration * MathF.Abs(squashAngle) / turnAngle : 0f);
        if ((squashAngle != 0f && !(turnMid > 0f)) || (stretchAngle != 0f && !(turnMid < duration)))
        {
            turnMid = duration * MathF.Abs(squashAngle) / turnAngle;
        }

        Vector3 scaleIn = Stretch.Scale(stretchIn, _deformation);
        Vector3 localContact = Vector3.Transform(-arm, Quaternion.Conjugate(orientation)) / scaleIn;
        Quaternion shapeRotation = ShapeRotationOf(i, orientation);
        Affine map = DrivenMap(orientation, stretchIn, shapeRotation);
        float gapIn = Vector3.Dot(arm + ShapeSupport.SupportWorld(_shape[i], map, -n), n);
        d.Collision = new DrivenCollision
        {
            Interpolation = interpolation,
            StartTime = time,
            Duration = duration,
            TurnMid = turnMid,
            Plane = new ContactPlane { Point = point, Normal = n, Collider = impact.Collider },
            CenterIn = center,
            OrientationIn = orientation,
            StretchIn = stretchIn,
            SquashTurnAxis = squashAxis,
            SquashTurnAngle = squashAngle,
            AxisMid = axisMid,
            AxisOut = axisOut,
            LocalContact = localContact,
            GapIn = MathF.Max(0f, gapIn),
            ForwardSignIn = sign,
            ForwardSignOut = toRest ? sign : -sign,
            Straight = turnAngle == 0f,
        };

        // The core's collision component carries what GetSquashPhase and TryGetCollision read.
        _collision[i] = new CollisionState { Interpolation = interpolation, StartTime = time, Duration = duration, TurnMid = turnMid, Normal = n, Outcome = toRest ? CollisionOutcome.Rest : CollisionOutcome.TakeOff, GravityAtImpact = _gravity };
        b.Mode = BodyMode.Collision;
        lane.Push(new CartoonEvent(CartoonEventKind.Impact, Handle(i), impact.Collider, time, point.ToVector3(), n, -normalSpeed));
    }

    /// <summary>
    /// Finds the world's colliders near driven body <paramref name="i"/>'s host: each one whose gap from the host's rigid
    /// shape is within the drawn shape's extra reach adds its tangent plane at the closest point, and for a
    /// <see cref="ContactSource.Colliders"/> body one it touches while the host's velocity turned away from it is an impact.
    /// </summary>
    private void DetectDrivenColliders(StepLane lane, int i, ref DrivenState d, Vector3 from, double time)
    {
        ref readonly BodyState b = ref _body[i];
        Double3 hostCenter = HostOf(i);
        Vector3 hostVelocity = HostVelocityOf(i);
        float speed = hostVelocity.Length();
        float radius = b.BoundingRadius;
        float range = PlaneRange(i, speed);
        float lookAhead = MathF.Max(0.25f, 4f * speed * _stepDt);
        Quaternion rigid = d.FollowOrientation ? HostOrientationOf(i) : OrientationOf(i);
        var pose = new TrajectoryPose { Center = hostCenter, Local = Affine.FromRotationScale(rigid, Vector3.One, Vector3.Zero) };
        Vector3 host = hostCenter.ToVector3();
        float query = radius + range + lookAhead;
        int count = GatherCandidates(lane, new Aabb(host - new Vector3(query), host + new Vector3(query)));
        float clearance = lookAhead;
        bool near = false;
        float contactGap = DrivenContactDistance + speed * _stepDt;
        for (int k = 0; k < count; k++)
        {
            int c = lane.Candidates[k];
            if (!Touches(i, c))
            {
                continue;
            }

            ref readonly ColliderState collider = ref _colliders[c];
            if (collider.Kind == ColliderKind.HalfSpace)
            {
                float sphereGap = (float)Double3.Dot(hostCenter - collider.Position, collider.Normal) - radius;
                clearance = MathF.Min(clearance, sphereGap - range);
                if (sphereGap > range)
                {
                    continue;
                }
            }
            else
            {
                near = true; // a box or hull within the query box: search again next step
            }

            float gap = ColliderDistance(i, pose, c, time, out Double3 point, out Vector3 normal);
            if (gap > range || normal == Vector3.Zero)
            {
                continue;
            }

            ColliderId id = ColliderHandle(c);
            d.Planes.Add(new ContactPlane { Point = point, Normal = normal, Collider = id });
            if (d.Source != ContactSource.Colliders || gap > contactGap)
            {
                continue;
            }

            // An impact: the host touches the collider and its velocity turned away from it since the last step.
            Vector3 surface = ColliderPointVelocity(c, point, time);
            float approach = -Vector3.Dot(from - surface, normal);
            float turned = Vector3.Dot(hostVelocity - from, normal);
            if (approach >= MinImpactSpeed(normal, _stepDt) && turned > 0.3f * approach && (!d.HasPendingImpact || approach > d.PendingImpact.ApproachSpeed))
            {
                d.PendingImpact = new HostReport
                {
                    Body = Handle(i),
                    Kind = HostReportKind.Impact,
                    Point = point.ToVector3(),
                    Normal = normal,
                    VelocityIn = from - surface,
                    VelocityOut = hostVelocity - surface,
                    Collider = id,
                };
                d.HasPendingImpact = true;
            }
        }

        // Nothing within the look-ahead: the host may travel that far before a collider comes within reach.
        d.Clearance = near || d.Planes.Count > 0 ? 0f : MathF.Max(0f, clearance) + range;
        d.ClearFrom = hostCenter;
        d.ClearEpoch = _colliderEpoch;
    }

    /// <summary>How far (m) beyond the host's rigid shape a collider must be watched: the drawn shape's extra reach and the host's travel in a step.</summary>
    private float PlaneRange(int i, float speed)
    {
        ref readonly BodyState b = ref _body[i];
        return b.BoundingRadius * (b.MaxScale(_deformation) - 1f) + DrivenContactDistance + speed * _stepDt;
    }

    /// <summary>True unless the host is still inside the clearance the last collider search proved.</summary>
    private bool ColliderWithinReach(int i, ref DrivenState d)
    {
        if (d.Clearance <= 0f || d.ClearEpoch != _colliderEpoch || _kinematicMoving > 0)
        {
            return true;
        }

        float moved = (float)(HostOf(i) - d.ClearFrom).Length();
        return moved + PlaneRange(i, HostVelocityOf(i).Length()) >= d.Clearance;
    }
}
