using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

public sealed partial class CartoonWorld
{
    /// <summary>Normal approach speed (m/s) under which any impact brings a body to rest, whatever its style (no endless micro-bounces).</summary>
    private const float MinBounceSpeed = 1e-3f;

    /// <summary>
    /// The one place where an impact found by detection enters the collision mode (paper §3.4): computes the
    /// interpolation once and records the pose it starts from.
    /// </summary>
    private void BeginCollision(StepLane lane, int i, in Impact impact)
    {
        ref MotionState m = ref _motion[i];
        ref DeformationState d = ref _deform[i];
        ref readonly CartoonStyle style = ref _style[i];
        Vector3 n = impact.Normal;
        Vector3 contactPoint = impact.Point;
        if (_deformation == DeformationMode.Planar)
        {
            // A 2D world stays exactly in its plane: GJK's normals carry float noise out of it.
            n = InPlane(n);
            contactPoint.Z = m.Center.Z;
        }

        Vector3 relative = m.Velocity - impact.ColliderVelocity;
        float normalSpeed = Vector3.Dot(relative, n);
        // Rest (§3.5): a slow approach, or a contact made while the centre moves away (the shape turned or stretched
        // into the surface), which the paper stabilises by rotating back rather than flipping over.
        // A bounce that would leave with (almost) no normal speed (r = 0) cannot take off either: it rests too.
        bool toRest = -normalSpeed < MathF.Max(style.RestSpeed, MinBounceSpeed) || style.Restitution * -normalSpeed < MinBounceSpeed;
        CollisionInterpolation interpolation = CollisionInterpolation.Compute(relative, n, d.Stretch, _shape[i].Extent, style, toRest);
        var impactEvent = new CartoonEvent(CartoonEventKind.Impact, Handle(i), ColliderHandle(impact.Collider), impact.Time, contactPoint, n, -normalSpeed);
        if (!toRest && ImpactResponse is { } response)
        {
            Vector3 standard = interpolation.VelocityOut + impact.ColliderVelocity;
            Vector3 requested = standard;
            try
            {
                response.OnImpact(this, impactEvent, ref requested);
            }
            catch (Exception e) when (lane.ResponseFailure is null)
            {
                // The step must finish consistently: keep the default bounce and rethrow once the step is complete.
                lane.ResponseFailure = e;
                requested = standard;
            }

            Vector3 requestedRelative = requested - impact.ColliderVelocity;
            if (requested != standard && float.IsFinite(requested.X) && float.IsFinite(requested.Y) && float.IsFinite(requested.Z) &&
                Vector3.Dot(requestedRelative, n) > MinBounceSpeed && (_deformation != DeformationMode.Planar || requested.Z == 0f))
            {
                interpolation = CollisionInterpolation.ComputeWithVelocityOut(relative, requestedRelative, d.Stretch, _shape[i].Extent, style, toRest: false);
            }
        }

        Vector3 axisIn = Vector3.Transform(Vector3.UnitX, d.Orientation) * d.ForwardSign;
        // The axis passes through the normal line at maximum squash (on the side the body comes from), then turns
        // onto -v_out: the forward sign switches at impact, so a vertical bounce does not turn at all.
        Vector3 axisMid = Vector3.Dot(axisIn, n) <= 0f ? -n : n;
        Vector3 axisOut = toRest || interpolation.VelocityOut.LengthSquared() < MinBounceSpeed * MinBounceSpeed ? axisMid : -Vector3.Normalize(interpolation.VelocityOut);
        Turn(axisIn, axisMid, n, out Vector3 squashAxis, out float squashAngle);
        Turn(axisMid, axisOut, n, out Vector3 stretchAxis, out float stretchAngle);

        // The touching point in the body's undeformed local frame, held on the contact point for the whole collision.
        Affine impactPose = Affine.FromRotationScale(d.Orientation, Stretch.Scale(d.Stretch, _deformation), m.Center);
        Vector3 localContact = impactPose.InverseTransform(contactPoint);

        ref CollisionState c = ref _collision[i];
        c = new CollisionState
        {
            Interpolation = interpolation,
            StartTime = impact.Time,
            Point = contactPoint,
            Normal = n,
            CenterAtImpact = m.Center,
            OrientationAtImpact = d.Orientation,
            SquashTurnAxis = squashAxis,
            SquashTurnAngle = squashAngle,
            StretchTurnAxis = stretchAxis,
            StretchTurnAngle = stretchAngle,
            LocalContact = localContact,
            ForwardSignOut = toRest ? d.ForwardSign : -d.ForwardSign,
            Collider = ColliderHandle(impact.Collider),
            ColliderVelocity = impact.ColliderVelocity,
            MaxSquashReported = false,
        };
        // The analytic bound first; it is tightened by sampling only if some other collider comes within its reach.
        c.PointSpeed = CollisionPointSpeed(c, _shape[i].BoundingRadius);
        _mode[i] = BodyMode.Collision;
        lane.Push(impactEvent);
    }

    /// <summary>
    /// An upper bound on the speed of any point of a colliding body: the turn rate times the largest distance from
    /// the pivot, plus the fastest stretch change times the bounding radius, plus the carrying collider's speed;
    /// doubled to cover the stick and push corrections that follow them.
    /// </summary>
    private static float CollisionPointSpeed(in CollisionState c, float boundingRadius)
    {
        ref readonly CollisionInterpolation k = ref c.Interpolation;
        float maxScale = MathF.Max(MathF.Max(k.StretchIn, k.StretchOut), 1f / MathF.Sqrt(MathF.Max(k.StretchMid, 1e-3f)));
        float reach = (c.CenterAtImpact - c.Point).Length() + boundingRadius * maxScale;
        float turnRate = MathF.Max(
            k.TimeMid > 0f ? MathF.Abs(c.SquashTurnAngle) / k.TimeMid : 0f,
            k.TimeOut > k.TimeMid ? MathF.Abs(c.StretchTurnAngle) / (k.TimeOut - k.TimeMid) : 0f);
        float stretchRate = MathF.Max((k.StretchIn - k.StretchMid) * k.OmegaIn, MathF.Abs(k.StretchOut - k.StretchMid) * k.OmegaOut);
        return 2f * (turnRate * reach + stretchRate * boundingRadius * maxScale) + c.ColliderVelocity.Length() + 1e-3f;
    }

    /// <summary>
    /// A tight estimate of the fastest point speed of the running collision, from the poses it will actually take:
    /// the analytic bound counts rotation about the contact point that the stick and push corrections then cancel, so
    /// it is several times too large. Measured on 16 intervals with a 1.5x margin, never above the analytic bound;
    /// advancement steps also keep a 2 mm slack, so the estimate does not have to be exact.
    /// </summary>
    private float SampledPointSpeed(int i, float analyticBound)
    {
        const int Samples = 16;
        float duration = _collision[i].Interpolation.TimeOut;
        if (!(duration > 0f))
        {
            return analyticBound;
        }

        double start = _collision[i].StartTime;
        float radius = _shape[i].BoundingRadius;
        CollisionPose(i, start, out Affine previous, out Quaternion previousQ, out float previousS);
        float fastest = 0f;
        for (int k = 1; k <= Samples; k++)
        {
            float dt = duration / Samples;
            CollisionPose(i, start + k * dt, out Affine pose, out Quaternion q, out float s);
            float turn = 2f * MathF.Acos(MathF.Min(1f, MathF.Abs(Quaternion.Dot(q, previousQ))));
            float scale = MathF.Max(MathF.Max(s, previousS), 1f / MathF.Sqrt(MathF.Min(s, previousS)));
            float travel = (pose.T - previous.T).Length() + radius * (scale * turn + MathF.Abs(s - previousS));
            fastest = MathF.Max(fastest, travel / dt);
            previous = pose;
            previousQ = q;
            previousS = s;
        }

        return MathF.Min(analyticBound, 1.5f * fastest + _collision[i].ColliderVelocity.Length() + 1e-3f);
    }

    /// <summary>A unit normal projected into the XY plane of a planar world (kept as is if it has no in-plane part).</summary>
    private static Vector3 InPlane(Vector3 normal)
    {
        var flat = new Vector3(normal.X, normal.Y, 0f);
        float length = flat.Length();
        return length > 1e-6f ? flat / length : normal;
    }

    /// <summary>The minimal turn taking unit <paramref name="from"/> onto unit <paramref name="to"/> (about Z in a planar world).</summary>
    private void Turn(Vector3 from, Vector3 to, Vector3 normal, out Vector3 axis, out float angle)
    {
        Vector3 cross = Vector3.Cross(from, to);
        float sin = cross.Length();
        float cos = Vector3.Dot(from, to);
        if (sin > 1e-6f)
        {
            axis = cross / sin;
            angle = MathF.Atan2(sin, cos);
        }
        else if (cos > 0f)
        {
            axis = Vector3.UnitZ;
            angle = 0f;
        }
        else
        {
            // Exactly reversed: turn about the axis perpendicular to both the axis and the normal.
            Vector3 perp = Vector3.Cross(from, normal);
            axis = perp.LengthSquared() > 1e-12f ? Vector3.Normalize(perp) : Vector3.Normalize(Vector3.Cross(from, MathF.Abs(from.X) < 0.9f ? Vector3.UnitX : Vector3.UnitY));
            angle = MathF.PI;
        }

        if (_deformation == DeformationMode.Planar)
        {
            // In the XY plane every turn is about Z; keep it exactly so (the area stays in the plane).
            angle *= axis.Z >= 0f ? 1f : -1f;
            axis = Vector3.UnitZ;
        }
    }

    /// <summary>
    /// Sets the pose of colliding body <paramref name="i"/> at world time <paramref name="time"/> (DESIGN.md §1b):
    /// rotate the impact pose about the contact point, deform about the centre, push along the normal until the body
    /// just touches the contact plane, then push tangentially out of any pending surface.
    /// </summary>
    private void EvaluateCollision(StepLane lane, int i, double time)
    {
        ref CollisionState c = ref _collision[i];
        float tau = (float)(time - c.StartTime);
        if (!c.MaxSquashReported && tau >= c.Interpolation.TimeMid)
        {
            c.MaxSquashReported = true;
            lane.Push(new CartoonEvent(CartoonEventKind.MaxSquash, Handle(i), c.Collider, c.StartTime + c.Interpolation.TimeMid, c.Point, c.Normal, 0f));
        }

        CollisionPose(i, time, out Affine pose, out Quaternion q, out float s);
        ResolvePendingContacts(i, ref pose);
        _motion[i].Center = pose.T;
        ref DeformationState d = ref _deform[i];
        d.Orientation = q;
        d.Stretch = s;
    }

    /// <summary>The collision-mode pose at <paramref name="time"/>, before pending contacts push it.</summary>
    private void CollisionPose(int i, double time, out Affine pose, out Quaternion q, out float s)
    {
        ref readonly CollisionState c = ref _collision[i];
        float tau = (float)(time - c.StartTime);
        ref readonly CollisionInterpolation interp = ref c.Interpolation;
        s = interp.StretchAt(tau);
        interp.TurnFractions(tau, out float squashTurn, out float stretchTurn);
        Quaternion turn = Quaternion.Identity;
        if (c.SquashTurnAngle != 0f)
        {
            turn = Quaternion.CreateFromAxisAngle(c.SquashTurnAxis, c.SquashTurnAngle * squashTurn);
        }

        if (c.StretchTurnAngle != 0f && stretchTurn > 0f)
        {
            turn = Quaternion.CreateFromAxisAngle(c.StretchTurnAxis, c.StretchTurnAngle * stretchTurn) * turn;
        }

        q = Quaternion.Normalize(turn * c.OrientationAtImpact);
        Vector3 carried = c.ColliderVelocity * MathF.Min(MathF.Max(tau, 0f), interp.TimeOut);
        Vector3 contact = c.Point + carried;
        // Rotate the impact pose about the contact point, then deform about the centre.
        Vector3 center = contact + Vector3.Transform(c.CenterAtImpact - c.Point, turn);
        pose = Affine.FromRotationScale(q, Stretch.Scale(s, _deformation), center);

        // Stick: the touching material point keeps its place along the surface (no sliding), and the body moves
        // along n until its deepest point lies on the contact plane (touching, not penetrating).
        Vector3 n = c.Normal;
        Vector3 slide = contact - pose.Transform(c.LocalContact);
        center += slide - Vector3.Dot(slide, n) * n;
        pose.T = center;
        Vector3 deepest = ShapeSupport.SupportWorld(_shape[i].Shape, pose, -n);
        pose.T = center - Vector3.Dot(deepest - contact, n) * n;
        if (_deformation == DeformationMode.Planar)
        {
            pose.T.Z = c.CenterAtImpact.Z;
        }
    }

    /// <summary>Ends the running collision at <paramref name="time"/>: rest, take-off, or the next pending contact.</summary>
    private void EndCollision(StepLane lane, int i, double time)
    {
        ref CollisionState c = ref _collision[i];
        ref MotionState m = ref _motion[i];
        ref DeformationState d = ref _deform[i];
        d.ForwardSign = c.ForwardSignOut;
        if (c.Interpolation.ToRest)
        {
            _mode[i] = BodyMode.Rest;
            m.Velocity = Vector3.Zero;
            m.Origin = m.Center;
            m.OriginVelocity = Vector3.Zero;
            m.OriginTime = time;
            _pending[i].Clear();
            lane.Push(new CartoonEvent(CartoonEventKind.CameToRest, Handle(i), c.Collider, time, m.Center, c.Normal, 0f));
            return;
        }

        Vector3 velocity = c.Interpolation.VelocityOut + c.ColliderVelocity;
        _mode[i] = BodyMode.FreeSpace;
        m.Velocity = velocity;
        m.Origin = m.Center;
        m.OriginVelocity = velocity;
        m.OriginTime = time;
        lane.Push(new CartoonEvent(CartoonEventKind.TakeOff, Handle(i), c.Collider, time, m.Center, c.Normal, velocity.Length()));

        // Pending contacts take over in order if the body still touches and approaches them (§3.6).
        while (_pending[i].Count > 0)
        {
            PendingContact next = _pending[i].RemoveFirst();
            if (!IsValid(next.Collider))
            {
                continue;
            }

            int ci = next.Collider.Index;
            Vector3 colliderVelocity = _colliders[ci].Velocity;
            if (Vector3.Dot(velocity - colliderVelocity, next.Normal) >= 0f)
            {
                continue;
            }

            Affine pose = Affine.FromRotationScale(d.Orientation, Stretch.Scale(d.Stretch, _deformation), m.Center);
            Vector3 deepest = ShapeSupport.SupportWorld(_shape[i].Shape, pose, -next.Normal);
            float gap = Vector3.Dot(deepest - next.Point, next.Normal);
            if (gap > PendingTouchDistance)
            {
                continue;
            }

            BeginCollision(lane, i, new Impact
            {
                Time = time,
                Point = deepest - gap * next.Normal,
                Normal = next.Normal,
                Collider = ci,
                ColliderVelocity = colliderVelocity,
            });
            return;
        }
    }

    /// <summary>A pending surface within this distance (m) when the primary collision ends still counts as touching.</summary>
    private const float PendingTouchDistance = 1e-3f;

    /// <summary>
    /// During a collision, from <paramref name="from"/> to <paramref name="to"/>: finds the surfaces other than the
    /// primary that the body touches, by conservative advancement along the collision's own motion (so a thin wall
    /// cannot be swept through between frames), and queues them as pending contacts (§3.6).
    /// </summary>
    private void DetectPendingContacts(StepLane lane, int i, double from, double to)
    {
        ref CollisionState c = ref _collision[i];
        float horizon = (float)(to - from);
        if (!(horizon > 0f))
        {
            return;
        }

        var trajectory = new CollisionTrajectory { World = this, Body = i, Start = from, PointSpeed = c.PointSpeed };
        // The body's current state is its collision pose at `from` (set by the impact or the last evaluation).
        Affine pose = Affine.FromRotationScale(_deform[i].Orientation, Stretch.Scale(_deform[i].Stretch, _deformation), _motion[i].Center);
        Aabb bounds = Aabb.OfMapped(_shape[i].Shape, pose).Expand(c.PointSpeed * horizon + 4f * ContactTolerance);
        int candidates = GatherCandidates(lane, bounds);
        ref readonly CollisionInterpolation interp = ref c.Interpolation;
        float radius = _shape[i].BoundingRadius * MathF.Max(MathF.Max(interp.StretchIn, interp.StretchOut), 1f / MathF.Sqrt(MathF.Max(interp.StretchMid, 1e-3f)));
        for (int j = 0; j < candidates; j++)
        {
            int k = lane.Candidates[j];
            ColliderId id = ColliderHandle(k);
            if (id == c.Collider || _pending[i].Contains(id))
            {
                continue;
            }

            float colliderTravel = (_colliders[k].Velocity.Length() * horizon) + (2f * ContactTolerance);
            if (OutOfReach(k, pose.T, radius, (c.PointSpeed * horizon) + colliderTravel))
            {
                continue;
            }

            if (!c.PointSpeedMeasured)
            {
                c.PointSpeedMeasured = true;
                c.PointSpeed = SampledPointSpeed(i, c.PointSpeed);
                trajectory.PointSpeed = c.PointSpeed;
                if (OutOfReach(k, pose.T, radius, (c.PointSpeed * horizon) + colliderTravel))
                {
                    continue;
                }
            }

            if (Advance(i, k, in trajectory, from, horizon, out float toi, out Vector3 point, out Vector3 normal, out _) &&
                _pending[i].TryAdd(new PendingContact { Collider = id, Point = point, Normal = normal }))
            {
                lane.Push(new CartoonEvent(CartoonEventKind.ContactQueued, Handle(i), id, from + toi, point, normal, 0f));
            }
        }
    }

    /// <summary>The collision-mode pose at <paramref name="time"/> with pending surfaces pushed out (what other colliders see).</summary>
    internal void ColliderFacingPose(int i, double time, out Affine pose)
    {
        CollisionPose(i, time, out pose, out _, out _);
        ResolvePendingContacts(i, ref pose);
    }

    /// <summary>Pushes the body out of each pending surface it penetrates, tangentially to the primary surface.</summary>
    private void ResolvePendingContacts(int i, ref Affine pose)
    {
        ref readonly CollisionState c = ref _collision[i];
        ref readonly PendingContacts pending = ref _pending[i];
        for (int k = 0; k < pending.Count; k++)
        {
            PendingContact p = pending[k];
            Vector3 deepest = ShapeSupport.SupportWorld(_shape[i].Shape, pose, -p.Normal);
            float penetration = -Vector3.Dot(deepest - p.Point, p.Normal);
            if (penetration <= 0f)
            {
                continue;
            }

            Vector3 tangent = p.Normal - Vector3.Dot(p.Normal, c.Normal) * c.Normal;
            float length = tangent.Length();
            if (length < 1e-4f)
            {
                // The pending surface is parallel to the primary one: only the normal push can separate them.
                pose.T += penetration * p.Normal;
                continue;
            }

            tangent /= length;
            // Moving along the tangent by x closes the gap by x (tangent . n2) = x * length.
            pose.T += tangent * (penetration / length);
        }
    }

    /// <summary>
    /// Holds a resting body still. It wakes when its support is removed (and falls), or when a moving kinematic
    /// collider reaches it during the step (and is hit, with the collider's velocity).
    /// </summary>
    private void UpdateRest(StepLane lane, int i, double t, double end)
    {
        ColliderId support = _collision[i].Collider;
        if (!support.IsNull && !IsValid(support))
        {
            WakeFromRest(lane, i, t, support);
            return;
        }

        if (_kinematicMoving == 0)
        {
            return;
        }

        ref DeformationState d = ref _deform[i];
        var still = new FreeTrajectory
        {
            Center = _motion[i].Center,
            Orientation = d.Orientation,
            ForwardSign = d.ForwardSign,
            MaxStretch = 1f,
            BoundingRadius = _shape[i].BoundingRadius,
            Deformation = _deformation,
        };
        float horizon = (float)(end - t);
        Affine pose = Affine.FromRotationScale(d.Orientation, Stretch.Scale(d.Stretch, _deformation), _motion[i].Center);
        int candidates = GatherCandidates(lane, Aabb.OfMapped(_shape[i].Shape, pose).Expand(4f * ContactTolerance));
        Impact first = default;
        bool found = false;
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (!_colliders[c].IsKinematic || _colliders[c].Velocity == Vector3.Zero)
            {
                continue;
            }

            // Still body against a moving collider: the collider's travel is inside its proxy and the advancement.
            if (Advance(i, c, in still, t, horizon, out float toi, out Vector3 point, out Vector3 normal, out float gap) && (!found || t + toi < first.Time))
            {
                found = true;
                first = new Impact { Time = t + toi, Point = point, Normal = normal, Collider = c, ColliderVelocity = _colliders[c].Velocity };
            }
        }

        if (found)
        {
            WakeFromRest(lane, i, first.Time, ColliderHandle(first.Collider));
            BeginCollision(lane, i, first);
        }
    }

    private void WakeFromRest(StepLane lane, int i, double t, ColliderId cause)
    {
        _mode[i] = BodyMode.FreeSpace;
        ref MotionState m = ref _motion[i];
        m.Origin = m.Center;
        m.OriginVelocity = Vector3.Zero;
        m.Velocity = Vector3.Zero;
        m.OriginTime = t;
        lane.Push(new CartoonEvent(CartoonEventKind.WokeUp, Handle(i), cause, t, m.Center, Vector3.Zero, 0f));
    }

    /// <summary>World position of the body's material point that touched at the start of its running collision (tests).</summary>
    internal Vector3 ContactMaterialPoint(BodyId body)
    {
        int i = Resolve(body, nameof(body));
        BodyPose pose = GetPose(body);
        return Affine.FromRotationScale(pose.Orientation, pose.Scale, pose.Center).Transform(_collision[i].LocalContact);
    }

    /// <summary>Puts a body that produced too many impacts in one step to rest where it is.</summary>
    private void ForceRest(StepLane lane, int i, double t)
    {
        _mode[i] = BodyMode.Rest;
        ref MotionState m = ref _motion[i];
        m.Velocity = Vector3.Zero;
        m.Origin = m.Center;
        m.OriginVelocity = Vector3.Zero;
        m.OriginTime = t;
        lane.Push(new CartoonEvent(CartoonEventKind.CameToRest, Handle(i), default, t, m.Center, Vector3.Zero, 0f));
    }
}
