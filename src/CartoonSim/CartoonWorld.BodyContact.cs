using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// Contact between two cartoon bodies: the pair as the time-of-impact search sees it (both bodies move, turn and
/// stretch, each with its own motion bound), and the response. The response works in the pair's centre-of-mass frame:
/// the normal parts of both velocities relative to the centre of mass are reversed and scaled by the pair's restitution
/// (the geometric mean of the two styles'), which conserves momentum; each body then squashes with the paper's phases
/// against the plane through the contact point that moves with the centre of mass.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>A body's motion over local time in whatever mode it is in, or held still (a body that waits or has stopped).</summary>
    private struct BodyPath : IBodyTrajectory
    {
        public BodyMode Mode;
        public bool Still;
        public FreeTrajectory Free;
        public CollisionTrajectory Collision;
        public RestTrajectory Rest;
        public SlideTrajectory Slide;
        public TrajectoryPose StillPose;
        public float StillReach;

        public readonly float Reach => Still ? StillReach : Mode switch
        {
            BodyMode.FreeSpace => Free.Reach,
            BodyMode.Collision => Collision.Reach,
            BodyMode.Rest => Rest.Reach,
            _ => Slide.Reach,
        };

        public readonly double JumpTime => Still ? double.PositiveInfinity : Mode switch
        {
            BodyMode.FreeSpace => Free.JumpTime,
            BodyMode.Slide => Slide.JumpTime,
            _ => double.PositiveInfinity,
        };

        public readonly void PoseAt(double tau, out TrajectoryPose pose)
        {
            if (Still)
            {
                pose = StillPose;
                return;
            }

            switch (Mode)
            {
                case BodyMode.FreeSpace:
                    Free.PoseAt(tau, out pose);
                    return;
                case BodyMode.Collision:
                    Collision.PoseAt(tau, out pose);
                    return;
                case BodyMode.Rest:
                    Rest.PoseAt(tau, out pose);
                    return;
                default:
                    Slide.PoseAt(tau, out pose);
                    return;
            }
        }

        public readonly Vector3 CenterVelocity(double tau) => Still ? Vector3.Zero : Mode switch
        {
            BodyMode.FreeSpace => Free.CenterVelocity(tau),
            BodyMode.Collision => Collision.CenterVelocity(tau),
            BodyMode.Rest => Rest.CenterVelocity(tau),
            _ => Slide.CenterVelocity(tau),
        };

        public readonly Vector3 CenterVelocity(double tau, in TrajectoryPose at, in TrajectoryPose after) => CenterVelocity(tau);

        public readonly Vector3 ShapeShiftVelocity(double tau, in TrajectoryPose at, in TrajectoryPose after) => Vector3.Zero;

        public readonly float MaxApproach(Vector3 n, double t0, double t1) => Still ? 0f : Mode switch
        {
            BodyMode.FreeSpace => Free.MaxApproach(n, t0, t1),
            BodyMode.Collision => Collision.MaxApproach(n, t0, t1),
            BodyMode.Rest => Rest.MaxApproach(n, t0, t1),
            _ => Slide.MaxApproach(n, t0, t1),
        };

        /// <summary>
        /// A bound on how far the body's lowest extent along unit <paramref name="n"/> can decrease between local times <paramref name="t0"/> and <paramref name="t1"/>:
        /// <see cref="MaxApproach"/>, or for a collision whose frame does not turn the tighter bound along the direction.
        /// </summary>
        public readonly float ApproachAlong(Vector3 n, double t0, double t1)
        {
            if (Still || Mode != BodyMode.Collision || !Collision.Directional)
            {
                return MaxApproach(n, t0, t1);
            }

            Collision.DirectionalMotion(t0, t1, out float shape, out float contact);
            return Collision.ApproachAlong(n, shape, contact, (float)(t1 - t0));
        }

        public readonly float MaxDisplacement(double t0, double t1) => Still ? 0f : Mode switch
        {
            BodyMode.FreeSpace => Free.MaxDisplacement(t0, t1),
            BodyMode.Collision => Collision.MaxDisplacement(t0, t1),
            BodyMode.Rest => Rest.MaxDisplacement(t0, t1),
            _ => Slide.MaxDisplacement(t0, t1),
        };
    }

    /// <summary>Body <paramref name="i"/>'s motion from world time <paramref name="time"/> (its state is there), or its pose held still.</summary>
    private BodyPath MakeBodyPath(int i, double time, bool still)
    {
        var path = new BodyPath { Mode = _body[i].Mode, Still = still };
        if (still)
        {
            path.StillPose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
            // A still body keeps the shape it has, which a running collision or relax may hold wider than its style (SetStyle).
            path.StillReach = _body[i].BoundingRadius * KeptMaxScale(i);
            return path;
        }

        switch (path.Mode)
        {
            case BodyMode.FreeSpace:
                path.Free = MakeFreeTrajectory(i, time);
                break;
            case BodyMode.Collision:
                path.Collision = MakeCollisionTrajectory(i, time);
                break;
            case BodyMode.Rest:
                path.Rest = new RestTrajectory { World = this, Body = i, Start = time, Reach = _body[i].BoundingRadius };
                break;
            default:
                path.Slide = new SlideTrajectory { World = this, Body = i, Start = time };
                path.Slide.Bind();
                break;
        }

        return path;
    }

    /// <summary>Two bodies as the time-of-impact search sees them: A is "the body", B "the surface"; the normal points from B toward A.</summary>
    private struct BodyPair : IToiPair
    {
        public CartoonWorld World;
        public BodyPath A;
        public BodyPath B;
        public int BodyA;
        public int BodyB;

        public readonly float Distance(double tau, out Double3 point, out Vector3 normal)
        {
            A.PoseAt(tau, out TrajectoryPose a);
            B.PoseAt(tau, out TrajectoryPose b);
            return World.BodyDistance(BodyA, a, BodyB, b, out point, out normal);
        }

        // B's highest extent along n rises by at most B's lowest extent along -n falls.
        public readonly float MaxApproach(Vector3 n, double t0, double t1) => A.MaxApproach(n, t0, t1) + B.MaxApproach(-n, t0, t1);

        public readonly double JumpTime => Math.Min(A.JumpTime, B.JumpTime);

        /// <summary>GJK's distance between two bodies has no round-off bound here: every probe is evaluated.</summary>
        public readonly float ProbeMargin => 0f;

        public readonly void Refine(double tau, ref Double3 point, ref Vector3 normal)
        {
        }

        public readonly float ApproachRate(Vector3 n, double tau)
        {
            const double H = 1e-4;
            A.PoseAt(tau, out TrajectoryPose a0);
            A.PoseAt(tau + H, out TrajectoryPose a1);
            B.PoseAt(tau, out TrajectoryPose b0);
            B.PoseAt(tau + H, out TrajectoryPose b1);
            ref readonly Shapes.ShapeDef sa = ref World._shape[BodyA];
            ref readonly Shapes.ShapeDef sb = ref World._shape[BodyB];
            // The centres' parts exactly; the shapes' parts (turn and stretch about the centre) by a difference.
            float rateA = Vector3.Dot(A.CenterVelocity(tau), n) + Vector3.Dot(ShapeSupport.SupportWorld(sa, a1.Local, -n) - ShapeSupport.SupportWorld(sa, a0.Local, -n), n) / (float)H;
            float rateB = Vector3.Dot(B.CenterVelocity(tau), n) + Vector3.Dot(ShapeSupport.SupportWorld(sb, b1.Local, n) - ShapeSupport.SupportWorld(sb, b0.Local, n), n) / (float)H;
            return rateA - rateB;
        }
    }

    /// <summary>
    /// Signed distance between body <paramref name="a"/> at <paramref name="pa"/> and body <paramref name="b"/> at
    /// <paramref name="pb"/> (GJK, relative to A's centre so far coordinates keep float precision; EPA when they overlap),
    /// with the closest point on B and the unit normal from B toward A.
    /// </summary>
    private float BodyDistance(int a, in TrajectoryPose pa, int b, in TrajectoryPose pb, out Double3 point, out Vector3 normal)
    {
        Affine local = pb.Local;
        local.T = (pb.Center - pa.Center).ToVector3();
        var shapeA = new MappedShape(_shape[a], pa.Local);
        var shapeB = new MappedShape(_shape[b], local);
        Simplex simplex = default;
        DistanceResult r = Gjk.Distance(shapeA, shapeB, ref simplex, Gjk.RelativeTolerance);
        float distance;
        Vector3 onB;
        if (!r.Overlap)
        {
            normal = r.Normal;
            onB = r.PointB;
            distance = r.Distance;
        }
        else
        {
            // The float polytope, as before the collider distance's moved to double (62_ELNsX_7z2): in double here too, the
            // 200-body crowd's chaotic motion went another way into an open dense-crowd defect, a box squashing against
            // another body moved 12 cm into it in the step it queued a wall (bodies 34 and 35 at step 78, 2.7 cm deep;
            // docs/reliability.md, "Open defects", dense crowds).
            PenetrationResult p = Epa.Penetration(shapeA, shapeB, simplex, exact: false);
            if (!float.IsFinite(p.Depth) || !float.IsFinite(p.Normal.X + p.Normal.Y + p.Normal.Z) || (_deformation == DeformationMode.Planar && MathF.Abs(p.Normal.Z) > 1e-3f))
            {
                p = _deformation == DeformationMode.Planar ? DirectionalPenetration.InPlane(shapeA, shapeB) : DirectionalPenetration.InSpace(shapeA, shapeB);
            }

            normal = p.Normal;
            onB = p.PointB;
            distance = -p.Depth;
        }

        if (_deformation == DeformationMode.Planar)
        {
            normal = InPlane(normal);
        }

        point = pa.Center + onB;
        return distance;
    }

    /// <summary>The restitution of a body–body contact: the geometric mean of the two styles' (symmetric, within both, 0 when either is 0).</summary>
    internal static float PairRestitution(float a, float b) => MathF.Sqrt(a * b);

    /// <summary>
    /// True while a pair needs no search: both squash against each other (on either side of the same plane), or one rests
    /// on the other and that one holds it. Once either leaves, the pair is searched again.
    /// </summary>
    private bool PairHeld(int a, int b)
    {
        BodyMode ma = _body[a].Mode;
        BodyMode mb = _body[b].Mode;
        if ((ma == BodyMode.Collision && HeldInPlace(b) && SquashesInFrameOf(a, b)) || (mb == BodyMode.Collision && HeldInPlace(a) && SquashesInFrameOf(b, a)))
        {
            // Squashing against the plane through the contact with a body that stays at rest (or slides on a body, the
            // plane carried by its slide): neither crosses it.
            return true;
        }

        if (ma == BodyMode.Collision && mb == BodyMode.Collision)
        {
            // Not while either has a queued contact: being pushed out of it can move it into the other.
            return CollidingWith(a, b) && CollidingWith(b, a) && _pending[a].Count == 0 && _pending[b].Count == 0;
        }

        // A body resting on the other while that one holds it moves with it: they cannot meet. A body sliding on the
        // other's body support keeps its lowest point on the plane through the contact, carried by that body; where it
        // leaves the body's surface its slide ends (PredictSlide), and the pair is searched again.
        return (ma == BodyMode.Rest && CollidingWith(a, b) && BodySupportHolds(_rest[a].Support)) ||
               (mb == BodyMode.Rest && CollidingWith(b, a) && BodySupportHolds(_rest[b].Support)) ||
               SlidesOnHoldingBody(a, b) || SlidesOnHoldingBody(b, a);
    }

    /// <summary>
    /// True when colliding body <paramref name="i"/> squashes against body <paramref name="j"/> in a frame that stays with
    /// <paramref name="j"/> while <paramref name="j"/> is held in place: <paramref name="j"/>'s own support frame, or a plane
    /// standing still. A plane moving with the centre of mass of a hit that <paramref name="j"/> has since left (freed by
    /// a third body, come to rest) goes on moving through it: a ball squashing down on another that then rested on the
    /// floor sank 3.7 cm into it within a step, the pair never searched (the 200-body crowd, bodies 7 and 26 at step 77).
    /// </summary>
    private bool SquashesInFrameOf(int i, int j)
    {
        if (!CollidingWith(i, j))
        {
            return false;
        }

        ref readonly Surface s = ref _collision[i].Surface;
        return s.Kind == SurfaceKind.Body || (s.Kind == SurfaceKind.Frame && s.FrameVelocity == Vector3.Zero && s.FrameAcceleration == Vector3.Zero);
    }

    /// <summary>True when body <paramref name="j"/> rests, or slides as a rigid body (<see cref="SlideHolds"/>): what squashes against it moves with it.</summary>
    private bool HeldInPlace(int j) => _body[j].Mode == BodyMode.Rest || (_body[j].Mode == BodyMode.Slide && SlideHolds(j));

    /// <summary>True when body <paramref name="i"/> slides on a body support of body <paramref name="j"/> that still holds it.</summary>
    private bool SlidesOnHoldingBody(int i, int j)
    {
        if (_body[i].Mode != BodyMode.Slide)
        {
            return false;
        }

        ref readonly Surface s = ref _slide[i].Support;
        return s.Kind == SurfaceKind.Body && s.Index == j && BodySupportHolds(s);
    }

    /// <summary>True when body <paramref name="i"/> is in a collision against body <paramref name="j"/> (they squash against each other).</summary>
    private bool CollidingWith(int i, int j)
    {
        ref readonly BodyState b = ref _body[i];
        if (b.Mode == BodyMode.Collision)
        {
            ref readonly Surface s = ref _collision[i].Surface;
            return s.IsBody && s.Index == j;
        }

        if (b.Mode == BodyMode.Rest)
        {
            ref readonly Surface s = ref _rest[i].Support;
            return s.IsBody && s.Index == j;
        }

        return false;
    }

    /// <summary>A surface frame through <paramref name="point"/> moving at <paramref name="velocity"/>, standing for body <paramref name="other"/>.</summary>
    private Surface BodySurface(int other, Double3 point, Vector3 velocity, double time)
    {
        Surface s = Surface.Moving(point, velocity, time);
        s.IsBody = true;
        s.Index = other;
        s.Generation = _bodySlots[other].Generation;
        // Where the other body's centre was: a resting body supported by it loses the support once it has moved.
        s.ColliderPosition = CenterOf(other);
        return s;
    }

    /// <summary>The other body of a contact on <paramref name="s"/> (the null handle for a collider or a plain frame).</summary>
    private BodyId OtherBodyOf(in Surface s) =>
        s.IsBody && s.Index >= 0 && s.Index < _bodyHighWater && _bodySlots[s.Index].Alive && _bodySlots[s.Index].Generation == s.Generation ? Handle(s.Index) : default;

    /// <summary>
    /// True while the body that <paramref name="support"/> stands for still holds a body resting on it: alive, and (a body
    /// support, which carries what rests on it) resting or squashing in place, or (a plain frame of a body that could not
    /// carry it) at rest where it was when the body came to rest on it.
    /// </summary>
    private bool BodySupportHolds(in Surface support)
    {
        int j = support.Index;
        if (!support.IsBody || !BodySupportAlive(support))
        {
            return false;
        }

        return support.Kind == SurfaceKind.Body ? CanSupport(j) : _body[j].Mode == BodyMode.Rest && CenterOf(j) == support.ColliderPosition;
    }

    /// <summary>
    /// Applies a closing contact between bodies <paramref name="a"/> and <paramref name="b"/> at <paramref name="time"/>
    /// (both states are there), at <paramref name="point"/> with unit <paramref name="n"/> from B toward A. Bodies that are
    /// both free to move exchange momentum in the centre-of-mass frame; a body already squashing against something queues
    /// the contact (paper §3.6) and the other bounces off it as off a surface moving with it; a body that lands slowly on a
    /// resting one settles on it.
    /// </summary>
    private void ApplyBodyImpact(StepLane lane, int a, int b, double time, Double3 point, Vector3 n)
    {
        if (_deformation == DeformationMode.Planar)
        {
            n = InPlane(n);
            n.Z = 0f;
            n = Vector3.Normalize(n);
            point = new Double3(point.X, point.Y, _cz[a]);
        }

        bool aBusy = _body[a].Mode == BodyMode.Collision;
        bool bBusy = _body[b].Mode == BodyMode.Collision;

        // A landing too slow for a visible bounce on a body that can hold it rests on it at once (no squash to play).
        if (TryLandOnBody(lane, a, b, time, point, n) || TryLandOnBody(lane, b, a, time, point, -n))
        {
            return;
        }

        // A hit that presses a resting body onto its support (a ball dropped on a stack) leaves it at rest: the support
        // takes the push and the arriving body bounces off it.
        if (TryBounceOffResting(lane, a, b, time, point, n) || TryBounceOffResting(lane, b, a, time, point, -n))
        {
            return;
        }

        // A slow landing on a resting body (gravity presses it on) settles: the resting body's support takes the push.
        if (!aBusy && SettlesOn(a, b, n))
        {
            LoosenForImpact(lane, a, time);
            BeginCollision(lane, a, time, point, n, BodySurface(b, point, Vector3.Zero, time), default);
            lane.Push(new CartoonEvent(CartoonEventKind.Impact, Handle(b), default, time, point.ToVector3(), -n, -Vector3.Dot(VelocityOf(a), n), Handle(a)));
            return;
        }

        if (!bBusy && SettlesOn(b, a, -n))
        {
            LoosenForImpact(lane, b, time);
            BeginCollision(lane, b, time, point, -n, BodySurface(a, point, Vector3.Zero, time), default);
            lane.Push(new CartoonEvent(CartoonEventKind.Impact, Handle(a), default, time, point.ToVector3(), n, Vector3.Dot(VelocityOf(b), n), Handle(b)));
            return;
        }

        // The velocities exchanged: a free body's, a colliding body's planned take-off velocity (its velocity state).
        float ma = _body[a].Mass;
        float mb = _body[b].Mass;
        Vector3 va = VelocityOf(a);
        Vector3 vb = VelocityOf(b);
        float closing = -Vector3.Dot(va - vb, n);
        if (!(closing > 0f))
        {
            // Touching by the shapes' motion only (a squash swelling into the other): nothing to exchange, and a resting
            // or sliding body stays as it is. Loosened first, a body sliding on the floor under one pressing on it at no
            // speed left its slide, met the floor at once, slid again and met the pair again, at one instant, until its
            // event budget ran out.
            if (aBusy)
            {
                QueueBodyContact(lane, a, b, time, point, n);
            }

            if (bBusy)
            {
                QueueBodyContact(lane, b, a, time, point, -n);
            }

            return;
        }

        // (Read before a resting or sliding body is loosened: its support held it.)
        bool airA = InTheAir(a);
        bool airB = InTheAir(b);
        if (!aBusy)
        {
            LoosenForImpact(lane, a, time);
        }

        if (!bBusy)
        {
            LoosenForImpact(lane, b, time);
        }

        // (Loosened, a body's velocity state is its free one: the same velocity, read again.)
        va = VelocityOf(a);
        vb = VelocityOf(b);
        closing = -Vector3.Dot(va - vb, n);

        // A body squashing against a wall that lies on the side it would be pushed to (a ball pressed into a wall, hit
        // from the wall's far side) cannot give way: the wall takes the push, and the other body bounces off it as off
        // that surface. Given the push, its take-off would point into the wall: it went on squashing into it and left
        // through it, or was re-hit at once. Not a support under it (see SquashesIntoWall).
        bool backedA = aBusy && SquashesIntoWall(a, time, n);
        bool backedB = bBusy && SquashesIntoWall(b, time, -n);
        Vector3 center;
        if (backedA == backedB)
        {
            float total = ma + mb;
            center = (ma / total) * va + (mb / total) * vb;
        }
        else
        {
            // The plane moves with the wall where the backed body touches it.
            int held = backedA ? a : b;
            center = SurfaceFrameAt(_collision[held].Surface, time).PointVelocity(Vector3.Zero);
        }

        if (backedA && backedB)
        {
            // Each pressed into a wall: neither gives way; each keeps the other queued.
            QueueBodyContact(lane, a, b, time, point, n);
            QueueBodyContact(lane, b, a, time, point, -n);
            return;
        }

        float e = PairRestitution(_body[a].Style.Restitution, _body[b].Style.Restitution);
        // In the centre-of-mass frame m_a r_a + m_b r_b = 0: reversing and scaling both normal parts by the same e keeps
        // it so. Against a backed body the frame is its wall's: the other bounces off it as off that wall (its approach
        // reversed and scaled), and the backed body's velocity does not change.
        Vector3 ra = va - center;
        Vector3 rb = vb - center;
        // Their plane falls with their centre of mass only where nothing holds the pair: neither is busy against a
        // collider, a still plane or a body under it, nor has one queued.
        bool falls = !backedA && !backedB && airA && airB;
        Vector3 raOut = backedA ? ra : Bounce(ra, n, e, backedB);
        Vector3 rbOut = backedB ? rb : Bounce(rb, -n, e, backedA);
        if (aBusy)
        {
            // Already squashing against something: it keeps its collision and leaves with the push added (none when backed).
            if (!backedA)
            {
                PushTakeOff(a, time, n, raOut - ra);
            }
        }
        else
        {
            BeginBodyCollision(lane, a, b, time, point, n, center, ra, raOut, closing, falls);
        }

        if (bBusy)
        {
            if (!backedB)
            {
                PushTakeOff(b, time, -n, rbOut - rb);
            }
        }
        else
        {
            BeginBodyCollision(lane, b, a, time, point, -n, center, rb, rbOut, closing, falls);
        }

        // A colliding body queues the other as a pending contact (so it is not queued twice, and the pair is searched
        // while it is), held where it was touched. It is no plane to be pushed out of (ResolvePendingContacts): the
        // other moves on its own, and the pair's time of impact keeps them apart.
        if (aBusy)
        {
            QueueBodyContact(lane, a, b, time, point, n);
        }

        if (bBusy)
        {
            QueueBodyContact(lane, b, a, time, point, -n);
        }
    }

    /// <summary>
    /// True when body <paramref name="i"/> is free, or squashes only against the moving plane of another body's contact
    /// with nothing queued: nothing holds it up, so a pair it is part of falls as its centre of mass does.
    /// </summary>
    private bool InTheAir(int i)
    {
        if (_body[i].Mode != BodyMode.Collision)
        {
            return _body[i].Mode == BodyMode.FreeSpace;
        }

        ref readonly Surface s = ref _collision[i].Surface;
        return s.Kind == SurfaceKind.Frame && s.IsBody && s.FrameVelocity != Vector3.Zero && _pending[i].Count == 0;
    }

    /// <summary>
    /// Velocity <paramref name="r"/> (in the contact's frame) after the impact along unit <paramref name="n"/> (toward the
    /// body): its normal part reversed and scaled by <paramref name="e"/>. Off a backed body (the frame is its wall's)
    /// only an approach is reversed: a body already leaving it (its planned take-off) keeps its velocity.
    /// </summary>
    private static Vector3 Bounce(Vector3 r, Vector3 n, float e, bool offBacked)
    {
        float rn = Vector3.Dot(r, n);
        return offBacked && !(rn < 0f) ? r : r - (1f + e) * rn * n;
    }

    /// <summary>
    /// True when colliding body <paramref name="i"/> squashes on a support (a collider whose normal holds it up against
    /// gravity, <see cref="HoldsUp"/>) in a collision that ends there (in rest or a slide), and the push of a body
    /// touching it along <paramref name="n"/> (from that body toward <paramref name="i"/>) would press it onto the
    /// support, within 45 degrees of the support's normal: made a take-off, it would leave into the support (relative to
    /// the support's motion, a settling collision plans no speed along the normal, and the push adds only speed into it).
    /// </summary>
    private bool PressedIntoSettlingSupport(int i, double time, Vector3 n)
    {
        ref readonly CollisionState c = ref _collision[i];
        if (_body[i].Mode != BodyMode.Collision || c.Outcome == CollisionOutcome.TakeOff || c.Surface.Kind != SurfaceKind.Collider || c.Surface.IsBody || !SurfaceAlive(c.Surface))
        {
            return false;
        }

        Vector3 normal = SurfaceFrameAt(c.Surface, time).Rotate(c.Normal);
        return HoldsUp(normal) && Vector3.Dot(n, normal) < -0.7071f;
    }

    /// <summary>
    /// Adds <paramref name="delta"/>, the push of a body touching it along <paramref name="n"/> (from that body toward
    /// <paramref name="i"/>), to colliding body <paramref name="i"/>'s take-off velocity (the running collision's outgoing
    /// velocity and the velocity state), and makes a settling collision a take-off. A settling squash the push presses
    /// onto its support (<see cref="PressedIntoSettlingSupport"/>) is not made a take-off: the support takes the push's
    /// part along its normal (as it does for a resting body hit from above), and only the part along it is added.
    /// </summary>
    private void PushTakeOff(int i, double time, Vector3 n, Vector3 delta)
    {
        ref CollisionState c = ref _collision[i];
        SurfaceFrame frame = SurfaceFrameAt(c.Surface, time);
        if (PressedIntoSettlingSupport(i, time, n))
        {
            // Made a take-off into the support, a sphere squashing on a moving platform under a box landing on it hit
            // the platform again at once, slid, was freed by the box and pushed again, at one instant. The support
            // takes the push's part along its normal; the part along it moves the squash on (its slide takes it).
            Vector3 normal = frame.Rotate(c.Normal);
            delta -= Vector3.Dot(delta, normal) * normal;
            c.Interpolation = c.Interpolation with { VelocityOut = c.Interpolation.VelocityOut + frame.Unrotate(delta) };
            SetVelocityState(i, VelocityOf(i) + delta);
            return;
        }

        c.Interpolation = c.Interpolation with { VelocityOut = c.Interpolation.VelocityOut + frame.Unrotate(delta) };
        if (c.Outcome != CollisionOutcome.TakeOff)
        {
            // Pushed while settling: it leaves instead, with what it was given.
            c.Outcome = CollisionOutcome.TakeOff;
        }

        c.PlannedRise = float.PositiveInfinity;
        SetVelocityState(i, VelocityOf(i) + delta);
    }

    /// <summary>True when body <paramref name="i"/> lands on resting body <paramref name="j"/> too slowly to bounce visibly (normal <paramref name="n"/> from j to i).</summary>
    private bool SettlesOn(int i, int j, Vector3 n)
    {
        if (_body[j].Mode != BodyMode.Rest || _body[i].Mode == BodyMode.Rest)
        {
            return false;
        }

        float gn = Vector3.Dot(_gravity, n);
        if (!(gn < 0f))
        {
            return false;
        }

        ref readonly CartoonStyle style = ref _body[i].Style;
        float vn = -Vector3.Dot(VelocityOf(i), n);
        float e = PairRestitution(style.Restitution, _body[j].Style.Restitution);
        float outNormal = e * vn;
        return style.NeverRest ? outNormal < MinBounceSpeed : vn < style.RestSpeed || outNormal * outNormal < -2f * gn * VisibleBounceHeight(i);
    }

    /// <summary>A resting body is woken and a sliding one leaves its surface, so that an impact can move it (its state is at <paramref name="time"/>).</summary>
    private void LoosenForImpact(StepLane lane, int i, double time)
    {
        switch (_body[i].Mode)
        {
            case BodyMode.Rest:
                WakeFromRest(lane, i, time, default);
                break;
            case BodyMode.Slide:
                EndSlideToFree(lane, i, time);
                break;
        }
    }

    /// <summary>
    /// Builds body <paramref name="i"/>'s collision against a body surface (the plane moving with a pair, or a body
    /// support) and puts it in collision mode; the caller sets its planned take-off velocity.
    /// </summary>
    private void BuildBodyCollision(int i, double time, Double3 point, Vector3 n, Surface surface, in SurfaceFrame frame, Vector3 relative, Vector3 relativeOut)
    {
        BuildCollision(i, time, point, n, surface, frame, relative, CollisionOutcome.TakeOff, relativeOut);
        // The impulse conserves momentum: no height correction may change the take-off speed.
        _collision[i].PlannedRise = float.PositiveInfinity;
        ref BodyState b = ref _body[i];
        b.Mode = BodyMode.Collision;
        b.Flags &= ~(BodyFlags.HoldAxis | BodyFlags.HeldOffBody);
        ReleaseStretch(i);
        _lift[i].Active = false;
        _relax[i].Active = false;
        _clearUntil[i] = double.NegativeInfinity;
    }

    /// <summary>
    /// Starts body <paramref name="i"/>'s collision against body <paramref name="other"/>: the plane through the contact
    /// point moving with the pair's centre of mass. The impact event's speed is the pair's closing speed along the normal.
    /// </summary>
    private void BeginBodyCollision(StepLane lane, int i, int other, double time, Double3 point, Vector3 n, Vector3 centerVelocity, Vector3 relative, Vector3 relativeOut, float closing, bool falls)
    {
        Surface surface = BodySurface(other, point, centerVelocity, time);
        SurfaceFrame frame = SurfaceFrameAt(surface, time);
        BuildBodyCollision(i, time, point, n, surface, frame, relative, relativeOut);
        if (falls)
        {
            // The pair's centre of mass falls under gravity while the two squash (their push on each other cannot change
            // its motion): held at its impact velocity with gravity off, as against a collider, two bodies meeting in
            // the air hovered through squashes of up to 0.6 s while the body under them moved away (model.md,
            // "Decision (the plane of a pair falls)").
            _collision[i].Surface.FrameAcceleration = _gravity;
            _collision[i].Surface.FrameFallTime = _collision[i].Duration;
        }

        SetVelocityState(i, relativeOut + centerVelocity);
        lane.Push(new CartoonEvent(CartoonEventKind.Impact, Handle(i), default, time, point.ToVector3(), n, closing, Handle(other)));
    }

    /// <summary>
    /// Colliding body <paramref name="i"/> queues body <paramref name="other"/> as a pending contact (paper §3.6): the plane
    /// through the contact point, held where it was touched. It never moves with the other body: the other's velocity
    /// when queued is soon stale (it bounces on), a plane moving with it would push the colliding body along at that
    /// speed for the rest of its collision (far beyond the collision's motion bound, so through other bodies), and the
    /// pair's own search keeps the two apart while they stay in contact.
    /// </summary>
    private void QueueBodyContact(StepLane lane, int i, int other, double time, Double3 point, Vector3 n)
    {
        if (_pending[i].ContainsBody(other))
        {
            return;
        }

        var contact = new PendingContact { Surface = BodySurface(other, point, Vector3.Zero, time), Normal = n, Collider = default };
        if (TryQueue(i, contact))
        {
            lane.Push(new CartoonEvent(CartoonEventKind.ContactQueued, Handle(i), default, time, point.ToVector3(), n, 0f, Handle(other)));
        }
    }

    /// <summary>Signed distance (m) between bodies <paramref name="a"/> and <paramref name="b"/> as they are now (tests).</summary>
    internal float SignedDistance(BodyId a, BodyId b)
    {
        int i = Resolve(a, nameof(a));
        int j = Resolve(b, nameof(b));
        var pa = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        var pb = new TrajectoryPose { Center = CenterOf(j), Local = LocalPoseOf(j) };
        return BodyDistance(i, pa, j, pb, out _, out _);
    }
}
