using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// Rest (paper §3.5): a body at rest is held still and undeformed in the frame of the surface that supports it, so a
/// moving support carries it. It wakes when its support is removed or drops away faster than gravity would follow,
/// when a moving kinematic collider reaches it (or a moving support carries it into a collider), or when the game pushes it.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Puts body <paramref name="i"/> (its pose is at <paramref name="time"/>) to rest on <paramref name="support"/>, normal <paramref name="normal"/> in the support's frame at its reference time.</summary>
    private void EnterRest(StepLane lane, int i, double time, Surface support, Vector3 normal, ColliderId collider)
    {
        ref BodyState b = ref _body[i];
        AsBodySupport(i, time, ref support, ref normal);
        _stretch[i] = 1f;
        SeatOnCollider(i, time, support);
        SurfaceFrame frame = SurfaceFrameAt(support, time);
        Vector3 offset = (CenterOf(i) - frame.Origin).ToVector3();
        _rest[i] = new RestState
        {
            Support = support,
            Normal = normal,
            CenterOffset = frame.Unrotate(offset),
            Orientation = frame.Unrotated ? OrientationOf(i) : Quaternion.Normalize(Quaternion.Conjugate(frame.Rotation) * OrientationOf(i)),
            Collider = collider,
        };
        b.Mode = BodyMode.Rest;
        b.Flags &= ~(BodyFlags.HoldAxis | BodyFlags.HeldOffBody);
        ReleaseStretch(i);
        _pending[i].Clear();
        _lift[i].Active = false;
        _relax[i].Active = false;
        _clearUntil[i] = double.NegativeInfinity;
        Vector3 carried = frame.PointVelocity(offset);
        SetVelocityState(i, carried);
        StartSegment(i, time);
        lane.Push(new CartoonEvent(CartoonEventKind.CameToRest, Handle(i), collider, time, CenterOf(i).ToVector3(), frame.Rotate(normal), 0f));
    }

    /// <summary>
    /// Body <paramref name="i"/>, entering rest at <paramref name="time"/> on a collider <paramref name="support"/> with its
    /// rest pose (undeformed) inside it by more than the search's slack, is set on it (the middle of the contact skin)
    /// along the collider's separating normal. A rest holds its pose for good: a body freed mid-squash under a stack
    /// grows back about its centre, not lifted (the stacking rules own a push onto a support), and the floor contact
    /// that follows closes at no speed, so its rest started, and stayed, 5-10 mm in the floor (stack seed 0000c3-Xy072).
    /// </summary>
    private void SeatOnCollider(int i, double time, in Surface support)
    {
        if (support.Kind != SurfaceKind.Collider || support.IsBody || !SurfaceAlive(support))
        {
            return;
        }

        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        float d = ColliderDistance(i, pose, support.Index, time, out _, out Vector3 normal);
        if (d < -TimeOfImpact.Slack && normal.LengthSquared() > 0.5f)
        {
            SetCenter(i, CenterOf(i) - (d - 0.5f * ContactTolerance) * Vector3.Normalize(normal));
        }
    }

    /// <summary>Sets resting body <paramref name="i"/>'s pose to where its support carries it at <paramref name="time"/>.</summary>
    private void AdvanceRest(int i, double time)
    {
        ref readonly RestState r = ref _rest[i];
        if (!SurfaceAlive(r.Support) || (r.Support.Kind == SurfaceKind.Body && !CanSupport(r.Support.Index)))
        {
            // (A body support that stopped holding it was carried up to that instant: it is about to fall from there.)
            return;
        }

        if (IsStaticColliderSurface(r.Support))
        {
            // A static collider's frame is fixed at its anchor (SurfaceFrameAt): the test below holds without building it.
            return;
        }

        SurfaceFrame frame = SurfaceFrameAt(r.Support, time);
        if (frame.Unrotated && frame.Velocity == Vector3.Zero && frame.AngularVelocity == Vector3.Zero && frame.Origin == r.Support.Anchor)
        {
            return;
        }

        Vector3 offset = frame.Rotate(r.CenterOffset);
        SetCenter(i, frame.Origin + offset);
        SetOrientation(i, frame.Unrotated ? r.Orientation : Quaternion.Normalize(frame.Rotation * r.Orientation));
        SetVelocityState(i, frame.PointVelocity(offset));
    }

    /// <summary>
    /// True when <see cref="SurfaceFrameAt"/> gives surface <paramref name="s"/> the fixed, unrotated frame at its anchor
    /// at any time: a collider that is not kinematic.
    /// </summary>
    private bool IsStaticColliderSurface(in Surface s) => s.Kind == SurfaceKind.Collider && !_colliders[s.Index].IsKinematic;

    /// <summary>
    /// Predicts resting body <paramref name="i"/>'s next event in [t, end]: its support is gone, or drops away faster
    /// than gravity would let the body follow, or a moving kinematic collider (other than the support) reaches it, or a
    /// moving kinematic support carries it into any other collider.
    /// </summary>
    private void PredictRest(StepLane lane, int i, double t, double end, out BodyEvent e)
    {
        e = default;
        e.Collider = -1;
        e.Time = end;
        ref readonly RestState r = ref _rest[i];
        if (!SurfaceAlive(r.Support) || (r.Support.IsBody && !BodySupportHolds(r.Support)))
        {
            // (A body resting on another body falls once that one is gone, wakes or is moved.)
            e.Kind = BodyEventKind.SupportLost;
            e.Time = t;
            return;
        }

        {
            // Gravity (which the game may change between steps, also while the body was still in the collision that
            // ends in this rest) must still press the body onto its support and friction hold it on the slope, and a
            // kinematic support must not brake (or drop) along its normal harder than gravity pulls the body after it.
            // (A static collider's frame is fixed and unrotated: the normal as it was, without building the frame.)
            Vector3 n = IsStaticColliderSurface(r.Support) ? r.Normal : SurfaceFrameAt(r.Support, t).Rotate(r.Normal);
            // (The settling rule's own test, FrictionHolds, with a little slack: a rest it allows is never let go at once.)
            bool holds = GravityHoldsRest(n, _body[i].Style.Friction, out float press);
            if (!holds && press > 0f && !SteeperThanLevel(n) && !OnFace(r.Support, n, t))
            {
                // An edge or a vertex within 45 degrees of level holds the body whatever its friction, as the settling rule
                // has it (there is no plane to slide along). Let go, the body met it again at zero speed and settled at the
                // same instant, over and over: a cylinder resting on a hull's apex when gravity turned 23 degrees off its
                // normal, friction 0.31, lagged for ever (soak world 9c2bc8dE2nI1).
                holds = true;
            }

            if (!holds && press > 0f && HeldInCrease(lane, i, n, t))
            {
                // A rest its support alone cannot hold is kept where a second collider it touches makes a crease with it
                // that does (the crease rule rests it so). Let go, a box resting on a steep slope against a wall slid into
                // the wall at once and rested again at the same instant, over and over (soak world 6yt_ffk8BTz2). Only
                // while gravity still presses the body onto its support: one the partner alone holds (gravity turned
                // along the floor of a floor-wall corner) is let go and settles on the partner, which is its support now
                // (soak world 2cbKykzc2nF1 rested on the floor with gravity along it). And only while the support carries
                // a share of the weight in the crease, not the partner all of it: a hull face's normal is level only to
                // float precision, so with gravity turned along it the press was round-off (6e-8 of the weight, soak
                // world bRNzUP7v84I1 rested on a hull's top for ever), and on a floor tilted toward the wall it is real
                // but the wall, now level, takes up all of it.
                holds = true;
            }

            bool leaves = false;
            if (r.Support.Kind == SurfaceKind.Collider && !r.Support.IsBody && _colliders[r.Support.Index].IsKinematic)
            {
                ref readonly ColliderState support = ref _colliders[r.Support.Index];
                float braking = Vector3.Dot(support.LinearVelocity - support.PreviousLinearVelocity, n);
                leaves = braking < -MathF.Max(press, 0f) * _stepDt - 1e-6f;
            }

            if (!holds || leaves)
            {
                e.Kind = BodyEventKind.SupportLost;
                e.Time = t;
                return;
            }
        }

        // A body resting on a moving body is carried into still colliders too: a box resting on a box that slid at
        // 0.66 m/s was carried 6.2 cm into the wall with nothing searching (the 200-body crowd, body 183 at step 113).
        bool onMovingBody = r.Support.Kind == SurfaceKind.Body && SurfaceSpeedBound(r.Support, _body[i].BoundingRadius) > 0f;
        if (_kinematicMoving == 0 && !onMovingBody)
        {
            return;
        }

        var still = new RestTrajectory { World = this, Body = i, Start = t, Reach = _body[i].BoundingRadius };
        double horizon = end - t;
        float bound = SurfaceSpeedBound(r.Support, _body[i].BoundingRadius) * (float)horizon;
        Double3 center = CenterOf(i);
        Vector3 p = center.ToVector3();
        float reach = _body[i].BoundingRadius + bound + 4f * ContactTolerance + BoundsSlack(p);
        int candidates = GatherCandidates(lane, new Aabb(p - new Vector3(reach), p + new Vector3(reach)));
        int supportCollider = r.Support.Kind == SurfaceKind.Collider && !r.Support.IsBody ? r.Support.Index : -1;
        // A moving kinematic support carries the body into still colliders as well: a cylinder resting on a box turning
        // at 2.5 rad/s was swung into the hull beside it, 1.8 cm deep before anything noticed (soak world dsnJFf95DT22).
        bool carried = (supportCollider >= 0 && _colliders[supportCollider].IsMoving) || onMovingBody;
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (c == supportCollider || !(carried || _colliders[c].IsMoving) || !Touches(i, c))
            {
                continue;
            }

            if (OutOfReach(c, center, _body[i].BoundingRadius, bound + ColliderTravelBound(c, (float)horizon) + 2f * ContactTolerance))
            {
                continue;
            }

            // The resting body against a moving collider: the collider's travel is inside its proxy and the advancement.
            var pair = new ColliderPair<RestTrajectory> { World = this, Trajectory = still, Body = i, Collider = c, Start = t };
            TimeOfImpact.Search(ref pair, horizon, out ToiResult result);
            if (result.Outcome != ToiOutcome.Separated && (t + result.Time < e.Time || e.Kind == BodyEventKind.None))
            {
                horizon = result.Time;
                e.Kind = result.Outcome == ToiOutcome.Hit ? BodyEventKind.Impact : BodyEventKind.Stall;
                e.Time = t + result.Time;
                e.Point = result.Point;
                e.Normal = result.Normal;
                e.Collider = c;
            }
        }
    }

    /// <summary>Wakes resting body <paramref name="i"/> into free flight at <paramref name="time"/> with the velocity it was carried at.</summary>
    private void WakeFromRest(StepLane lane, int i, double time, ColliderId cause)
    {
        ref BodyState b = ref _body[i];
        Vector3 velocity = Vector3.Zero;
        if (SurfaceAlive(_rest[i].Support) && _rest[i].Support.Kind == SurfaceKind.Body)
        {
            // Carried by a body: it leaves with the velocity it was last carried at.
            velocity = VelocityOf(i);
        }
        else if (SurfaceAlive(_rest[i].Support) && _rest[i].Support.Kind == SurfaceKind.Collider)
        {
            // A support that drops away leaves the body with the velocity it had before.
            ref readonly ColliderState support = ref _colliders[_rest[i].Support.Index];
            velocity = support.PreviousLinearVelocity;
        }
        else if (_rest[i].Support.Kind == SurfaceKind.Collider)
        {
            // A removed support (model.md, "Decision (removed collider)"): the body falls with the velocity it was last
            // carried at (none on a static collider), as a slide on it does. Dropped from still, a ball carried sideways at
            // 1 m/s stopped dead when its platform was removed, and fell straight down.
            velocity = VelocityOf(i);
        }

        b.Mode = BodyMode.FreeSpace;
        SetVelocityState(i, velocity);
        _stretch[i] = Stretch.FreeSpace(velocity.Length(), b.Style);
        AlignForStart(lane, i, time);
        b.Flags |= BodyFlags.Depenetrate;
        RebaseFree(i, time);
        lane.Push(new CartoonEvent(CartoonEventKind.WokeUp, Handle(i), cause, time, CenterOf(i).ToVector3(), Vector3.Zero, velocity.Length()));
    }

    /// <summary>A resting body's pose over local time: held in its support's frame.</summary>
    private struct RestTrajectory : IBodyTrajectory
    {
        public CartoonWorld World;
        public int Body;
        public double Start;
        public float Reach { get; set; }

        public readonly double JumpTime => double.PositiveInfinity;

        public readonly void PoseAt(double tau, out TrajectoryPose pose)
        {
            ref readonly RestState r = ref World._rest[Body];
            SurfaceFrame frame = World.SurfaceFrameAt(r.Support, Start + tau);
            Quaternion q = frame.Unrotated ? r.Orientation : Quaternion.Normalize(frame.Rotation * r.Orientation);
            pose.Center = frame.Origin + frame.Rotate(r.CenterOffset);
            pose.Local = Affine.FromRotationScale(q, Stretch.Scale(1f, World._deformation), Vector3.Zero);
        }

        public readonly Vector3 CenterVelocity(double tau)
        {
            ref readonly RestState r = ref World._rest[Body];
            SurfaceFrame frame = World.SurfaceFrameAt(r.Support, Start + tau);
            return frame.PointVelocity(frame.Rotate(r.CenterOffset));
        }

        public readonly Vector3 CenterVelocity(double tau, in TrajectoryPose at, in TrajectoryPose after) => CenterVelocity(tau);

        public readonly Vector3 ShapeShiftVelocity(double tau, in TrajectoryPose at, in TrajectoryPose after) => Vector3.Zero;

        public readonly float MaxApproach(Vector3 n, double t0, double t1) => MaxDisplacement(t0, t1);

        public readonly float MaxDisplacement(double t0, double t1)
        {
            ref readonly RestState r = ref World._rest[Body];
            return r.Support.Kind == SurfaceKind.Body
                ? World.BodySupportDisplacement(r.Support, r.CenterOffset.Length() + Reach, Start + t0, Start + t1)
                : World.SurfaceSpeedBound(r.Support, r.CenterOffset.Length() + Reach) * (float)(t1 - t0) * 1.0001f + 1e-7f;
        }
    }
}
