using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using CartoonSim.Collision;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// Collision detection against colliders: the broadphase over static and kinematic colliders, the narrow phase
/// (analytic for half-spaces, GJK and EPA for boxes and hulls, evaluated relative to the body's centre so far coordinates
/// keep float precision), and the body-collider pair the time-of-impact search steps.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// A body and a surface closer than this (m) are in contact. Time of impact stops inside this skin, so contact is
    /// made without penetration; the stated tolerance of an impact is this distance (1e-5 m).
    /// </summary>
    internal const float ContactTolerance = TimeOfImpact.Tolerance;

    private double _stepStart;
    private DynamicTree _tree = new(margin: 0.05f, capacity: 64);
    private int[] _halfSpaces = new int[8];
    private int _halfSpaceCount;

    /// <summary>A body-collider pair as the time-of-impact search sees it.</summary>
    private struct ColliderPair<T> : IToiPair
        where T : struct, IBodyTrajectory
    {
        public CartoonWorld World;
        public T Trajectory;
        public int Body;
        public int Collider;

        /// <summary>World time at local time 0.</summary>
        public double Start;

        /// <summary>Round-off bound of <see cref="Distance"/> over the search (m), 0 when there is none (see <see cref="IToiPair.ProbeMargin"/>).</summary>
        public float ProbeMargin;

        readonly float IToiPair.ProbeMargin => ProbeMargin;

        // The last pose the pair computed and its local time (none until one is posed: a new pair keeps none). The search
        // asks whether the pair closes at the instant it has just measured, and that rate is a difference of the poses
        // there and 1e-4 s on (the collision pose's centre velocity differences the same two again), and asks again from
        // 1e-4 s on when the first rate is nil: a pose is a pure function of the time, so each is posed once, not up to
        // five times.
        private TrajectoryPose _pose;
        private double _poseTime;
        private bool _posed;

        /// <summary>The pose at <paramref name="tau"/>, from the one kept when it is that instant's; kept.</summary>
        private void Pose(double tau, out TrajectoryPose pose)
        {
            if (_posed && tau == _poseTime)
            {
                pose = _pose;
                return;
            }

            Trajectory.PoseAt(tau, out pose);
            _pose = pose;
            _poseTime = tau;
            _posed = true;
        }

        public float Distance(double tau, out Double3 point, out Vector3 normal)
        {
            Pose(tau, out TrajectoryPose pose);
            return World.ColliderDistance(Body, pose, Collider, Start + tau, out point, out normal);
        }

        public readonly float MaxApproach(Vector3 n, double t0, double t1) =>
            Trajectory.MaxApproach(n, t0, t1) + World.ColliderAdvance(Collider, n, (float)(t1 - t0));

        public readonly double JumpTime => Trajectory.JumpTime;

        public void Refine(double tau, ref Double3 point, ref Vector3 normal)
        {
            if (!World.RefinesContactNormal(Collider, normal))
            {
                return;
            }

            Pose(tau, out TrajectoryPose pose);
            World.RefineContactNormal(Body, pose, Collider, Start + tau, ref normal);
        }

        public float ApproachRate(Vector3 n, double tau)
        {
            const double H = CollisionTrajectory.VelocityStep;
            Pose(tau, out TrajectoryPose a);
            Trajectory.PoseAt(tau + H, out TrajectoryPose b);
            _pose = b;
            _poseTime = tau + H;
            _posed = true;
            // The centre's part exactly; the shape's part (turn and stretch about the centre) by a difference.
            ref readonly Shapes.ShapeDef shape = ref World._shape[Body];
            float shapeRate = Vector3.Dot(ShapeSupport.SupportWorld(shape, b.Local, -n) - ShapeSupport.SupportWorld(shape, a.Local, -n), n) / (float)H;
            float pathRate = Vector3.Dot(Trajectory.CenterVelocity(tau, a, b), n);
            float bodyRate = pathRate + shapeRate;
            float colliderRate = World.ColliderNormalSpeed(Collider, n, a.Center, Start + tau);
            float rate = bodyRate - colliderRate;
            if (pathRate - colliderRate > 0f)
            {
                // Where the path leaves the surface, the shape's change decides, and whole: with the centre's move with
                // the shape (a slide's centre rises as its stretch eases, its lowest point kept on the support). Without
                // it, a stretched cylinder leaving a hull's foot at 1.53 m/s read its trailing corner, which stays on the
                // floor, as sinking at the rate its centre rose: closing on the slope, it rested at once at 60 Hz, and
                // slid 0.127 m on at 30 Hz (steady soak world dI4Cljw7NBH2). (Where the path closes on it the body is
                // pressed into that surface, and a shape opening first only meets it again a moment later, faster: a
                // ball sliding into the second face of a V, narrowing as it speeds up, so bounced between the two for
                // good, SlideStartCreaseTests; a contact there, it settles.)
                rate += Vector3.Dot(Trajectory.ShapeShiftVelocity(tau, a, b), n);
            }

            return rate;
        }
    }

    /// <summary>
    /// Signed distance from body <paramref name="i"/> at <paramref name="pose"/> to collider <paramref name="c"/> as it is at
    /// world time <paramref name="time"/>, with the point on the collider and the unit normal toward the body.
    /// </summary>
    private float ColliderDistance(int i, in TrajectoryPose pose, int c, double time, out Double3 point, out Vector3 normal) =>
        ColliderDistance(i, pose, c, time, Gjk.RelativeTolerance, out point, out normal);

    /// <summary>As above, with the GJK stopping tolerance given (a tiny one for a contact normal accurate to round-off).</summary>
    /// <remarks>
    /// A half-space's distance is one support query and a dot product: inline, where every time-of-impact distance to a
    /// wall or floor asks for it; a box's or a hull's is GJK's (<see cref="SolidDistance"/>).
    /// </remarks>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private float ColliderDistance(int i, in TrajectoryPose pose, int c, double time, float tolerance, out Double3 point, out Vector3 normal)
    {
        ref readonly ColliderState collider = ref _colliders[c];
        if (collider.Kind != ColliderKind.HalfSpace)
        {
            return SolidDistance(i, pose, c, time, tolerance, out point, out normal);
        }

        ColliderPoseAt(c, time, out Double3 position, out _);
        Vector3 relative = (position - pose.Center).ToVector3();
        normal = collider.Normal;
        Vector3 deepest = ShapeSupport.SupportPatchWorld(_shape[i], pose.Local, -normal);
        float d = Vector3.Dot(deepest - relative, normal);
        point = pose.Center + (deepest - d * normal);
        return d;
    }

    /// <summary><see cref="ColliderDistance(int, in TrajectoryPose, int, double, float, out Double3, out Vector3)"/> for a collider that is not a half-space (a box or a hull): GJK, and EPA where they overlap.</summary>
    private float SolidDistance(int i, in TrajectoryPose pose, int c, double time, float tolerance, out Double3 point, out Vector3 normal)
    {
        ColliderPoseAt(c, time, out Double3 position, out Quaternion orientation);
        Vector3 relative = (position - pose.Center).ToVector3();
        var body = new MappedShape(_shape[i], pose.Local);
        var solid = new MappedShape(_colliderShape[c], Affine.FromRotationScale(orientation, Vector3.One, relative));
        Simplex simplex = default;
        DistanceResult r = Gjk.Distance(body, solid, ref simplex, tolerance);
        float distance;
        Vector3 onCollider;
        if (!r.Overlap)
        {
            normal = r.Normal;
            onCollider = r.PointB;
            distance = r.Distance;
            if (!SnapToFace(i, pose.Local, c, orientation, relative, ref normal, ref onCollider, ref distance))
            {
                SnapToBodyFace(i, pose.Local, c, orientation, relative, ref normal, ref distance);
            }
        }
        else
        {
            // Overlapping (a recovery case: the game placed the body inside, or round-off): the separating direction and
            // depth come from the expanding polytope.
            PenetrationResult p = Epa.Penetration(body, solid, simplex);
            if (!float.IsFinite(p.Depth) || !float.IsFinite(p.Normal.X + p.Normal.Y + p.Normal.Z))
            {
                p = _deformation == DeformationMode.Planar ? DirectionalPenetration.InPlane(body, solid) : DirectionalPenetration.InSpace(body, solid);
            }
            else if (_deformation == DeformationMode.Planar && MathF.Abs(p.Normal.Z) > 1e-3f)
            {
                // The shortest way out points off the plane, where the body may not go: the shortest push within it.
                p = DirectionalPenetration.InPlane(body, solid);
            }

            normal = p.Normal;
            onCollider = p.PointB;
            distance = -p.Depth;
        }

        if (_deformation == DeformationMode.Planar)
        {
            normal = InPlane(normal);
        }

        point = pose.Center + onCollider;
        return distance;
    }

    /// <summary>
    /// The round-off of <see cref="ColliderDistance(int, in TrajectoryPose, int, double, out Double3, out Vector3)"/>
    /// against collider <paramref name="c"/> for a body within <paramref name="span"/> of <paramref name="center"/> over a
    /// search (its reach plus how far it moves), or 0 when it is not bounded here: only a static half-space's distance is
    /// a closed form (a float dot product of the centre's offset, rounded to 6e-8 of its coordinates, with a support
    /// point rounded to about 1e-7 of the reach: a micron at metre scales). The margin is a hundred times that, and a
    /// tenth of a millimetre more.
    /// </summary>
    private float ProbeMargin(int c, Double3 center, float span)
    {
        ref readonly ColliderState collider = ref _colliders[c];
        if (collider.Kind != ColliderKind.HalfSpace || collider.IsMoving)
        {
            return 0f;
        }

        Vector3 offset = (center - collider.Position).ToVector3();
        float scale = MathF.Abs(offset.X) + MathF.Abs(offset.Y) + MathF.Abs(offset.Z) + 2f * span;
        float margin = 1e-4f + 1e-6f * scale;
        return float.IsFinite(margin) ? margin : 0f;
    }

    /// <summary>Whether <see cref="RefineContactNormal"/> changes a contact with collider <paramref name="c"/> along <paramref name="normal"/>: a half-space's normal is exact.</summary>
    private bool RefinesContactNormal(int c, Vector3 normal) => _colliders[c].Kind != ColliderKind.HalfSpace && normal != Vector3.Zero;

    /// <summary>
    /// Sharpens the normal of a near contact with a box or hull. At a gap of microns GJK's direction carries the round-off
    /// of the support points divided by the gap (a milliradian), which would send the bounce a little differently on every
    /// run; moving the body apart along the normal leaves the closest points and their normal unchanged for convex sets, so
    /// the normal measured a centimetre apart is the same one, to round-off divided by a centimetre.
    /// </summary>
    private void RefineContactNormal(int i, in TrajectoryPose pose, int c, double time, ref Vector3 normal)
    {
        if (!RefinesContactNormal(c, normal))
        {
            return;
        }

        const float Apart = 1e-2f;
        // GJK's everyday stop leaves the normal off by up to 1.4 mrad (see Gjk): a contact normal is searched to round-off.
        const float PreciseTolerance = 1e-12f;
        Double3 onCollider = default;
        for (int pass = 0; pass < 2; pass++)
        {
            TrajectoryPose moved = pose;
            moved.Center = pose.Center + Apart * normal;
            float d = ColliderDistance(i, moved, c, time, PreciseTolerance, out onCollider, out Vector3 refined);
            if (!(d > 0.5f * Apart) || Vector3.Dot(refined, normal) < 0.99f)
            {
                // Something else came within reach (or the contact is not a single feature pair): keep the first normal.
                return;
            }

            normal = refined;
        }

        // Against a collider's vertex a round body's normal stays off by GJK's stop even so (0.1-0.8 mrad): its peak.
        TurnOntoSeparationPeak(i, pose, c, time, onCollider, ref normal);
    }

    /// <summary>
    /// Flat faces give their exact normal: when the closest point of a box or hull lies on one face and GJK's normal is
    /// that face's to within float noise, the face normal replaces it (noise would otherwise accumulate into drift along
    /// the face, bounce after bounce), and the distance is measured along it. True when it snapped.
    /// </summary>
    private bool SnapToFace(int i, in Affine bodyLocal, int c, Quaternion orientation, Vector3 colliderCenter, ref Vector3 normal, ref Vector3 onCollider, ref float distance)
    {
        ref readonly Shapes.ShapeDef shape = ref _colliderShape[c];
        Quaternion inverse = Quaternion.Conjugate(orientation);
        Vector3 q = Vector3.Transform(onCollider - colliderCenter, inverse);
        Vector3 nLocal = Vector3.Transform(normal, inverse);
        Vector3 face;
        float offset;
        if (shape.Kind == Shapes.ShapeKind.Box)
        {
            Vector3 h = shape.HalfExtents;
            float eps = 1e-5f * MathF.Max(h.X, MathF.Max(h.Y, h.Z)) + 1e-6f;
            int onFaces = 0;
            face = default;
            offset = 0f;
            for (int axis = 0; axis < 3; axis++)
            {
                if (MathF.Abs(q[axis]) >= h[axis] - eps)
                {
                    onFaces++;
                    Vector3 e = Vector3.Zero;
                    e[axis] = q[axis] >= 0f ? 1f : -1f;
                    face = e;
                    offset = h[axis];
                }
            }

            if (onFaces != 1)
            {
                return false;
            }
        }
        else if (shape.Hull is { } hull)
        {
            ReadOnlySpan<Plane> planes = hull.FacePlanes;
            int best = hull.NearestFace(nLocal, 0.9999f);
            if (best < 0)
            {
                return false;
            }

            face = planes[best].Normal;
            offset = -planes[best].D;
            if (MathF.Abs(Vector3.Dot(face, q) - offset) > 1e-5f * hull.BoundingRadius + 1e-6f)
            {
                return false;
            }
        }
        else
        {
            return false;
        }

        if (Vector3.Dot(face, nLocal) < 0.9999f)
        {
            return false;
        }

        Vector3 faceNormal = Vector3.Transform(face, orientation);
        Vector3 facePoint = colliderCenter + Vector3.Transform(face * offset, orientation);
        Vector3 deepest = ShapeSupport.SupportPatchWorld(_shape[i], bodyLocal, -faceNormal);
        float d = Vector3.Dot(deepest - facePoint, faceNormal);
        // The separation along any direction is at most the distance, and along the closest face's normal it is the
        // distance (GJK's brackets it from above to its tolerance). Clearly less, the closest point lies on the face's
        // plane but off the face: on an edge to a face within 0.8° of it (a thin double pyramid's side in a planar world,
        // two faces tilted 0.57° out of the plane), where the body's extent along the tilt read as a penetration (a rod
        // 3e-5 m clear of such an edge was measured 2.7e-4 m inside, soak 6wqJFTfa2u51). GJK's own result stands there.
        float slack = 1e-4f * distance + 1e-6f * (_colliders[c].BoundingRadius + _body[i].BoundingRadius * MathF.Max(1f, _body[i].Style.MaxStretch));
        if (d < distance - slack)
        {
            return false;
        }

        normal = faceNormal;
        distance = d;
        onCollider = deepest - d * faceNormal;
        return true;
    }

    /// <summary>An upper bound on how far collider <paramref name="c"/>'s points advance along <paramref name="n"/> in <paramref name="dt"/> seconds.</summary>
    private float ColliderAdvance(int c, Vector3 n, float dt)
    {
        ref readonly ColliderState k = ref _colliders[c];
        if (!k.IsMoving)
        {
            return 0f;
        }

        return (MathF.Max(0f, Vector3.Dot(k.LinearVelocity, n)) + k.AngularVelocity.Length() * k.BoundingRadius) * dt * 1.0001f;
    }

    /// <summary>Speed along <paramref name="n"/> of collider <paramref name="c"/>'s material point nearest <paramref name="at"/> at world <paramref name="time"/>.</summary>
    private float ColliderNormalSpeed(int c, Vector3 n, Double3 at, double time)
    {
        ref readonly ColliderState k = ref _colliders[c];
        if (!k.IsMoving)
        {
            return 0f;
        }

        Vector3 v = k.LinearVelocity;
        if (k.AngularVelocity != Vector3.Zero)
        {
            ColliderPoseAt(c, time, out Double3 position, out _);
            v += Vector3.Cross(k.AngularVelocity, (at - position).ToVector3());
        }

        return Vector3.Dot(v, n);
    }

    /// <summary>Velocity of collider <paramref name="c"/>'s material point at <paramref name="at"/>, world time <paramref name="time"/>.</summary>
    private Vector3 ColliderPointVelocity(int c, Double3 at, double time)
    {
        ref readonly ColliderState k = ref _colliders[c];
        if (!k.IsMoving)
        {
            return Vector3.Zero;
        }

        Vector3 v = k.LinearVelocity;
        if (k.AngularVelocity != Vector3.Zero)
        {
            ColliderPoseAt(c, time, out Double3 position, out _);
            v += Vector3.Cross(k.AngularVelocity, (at - position).ToVector3());
        }

        return v;
    }

    /// <summary>
    /// True when collider <paramref name="c"/> is certainly further than <paramref name="reach"/> from a body bounded by
    /// a sphere of <paramref name="radius"/> about <paramref name="center"/>: the cheap cull before any support query.
    /// </summary>
    private bool OutOfReach(int c, Double3 center, float radius, float reach)
    {
        ref readonly ColliderState collider = ref _colliders[c];
        float gap;
        if (collider.Kind == ColliderKind.HalfSpace)
        {
            gap = (float)Double3.Dot(center - collider.Position, collider.Normal) - radius;
        }
        else
        {
            // Distance from the centre to the collider's bounds (which cover its travel over the step).
            Vector3 p = center.ToVector3();
            Vector3 outside = Vector3.Max(Vector3.Max(collider.Bounds.Min - p, p - collider.Bounds.Max), Vector3.Zero);
            gap = outside.Length() - radius - BoundsSlack(p);
        }

        return gap > reach;
    }

    /// <summary>Float bounds are off by at most an ulp of their coordinates: this covers it (m).</summary>
    private static float BoundsSlack(Vector3 p) => 2.5e-7f * MathF.Max(MathF.Abs(p.X), MathF.Max(MathF.Abs(p.Y), MathF.Abs(p.Z))) + 1e-6f;

    /// <summary>True when body <paramref name="i"/> and collider <paramref name="c"/> may touch (their filters).</summary>
    private bool Touches(int i, int c) => CollisionFilter.ShouldCollide(_body[i].Filter, _colliders[c].Filter);

    /// <summary>
    /// Pushes a body that the game created, moved, re-velocitied or re-styled (its stretch and alignment change at once)
    /// out of any collider it overlaps, along the separating normal, before it is stepped: bodies never start a step
    /// inside. In a planar world the push stays in the plane. Collider <paramref name="side"/> (the one a body
    /// re-velocitied out of a contact was on, -1 for none), where a box or hull, is left along
    /// <paramref name="sideNormal"/>, that contact's normal (<see cref="ContactCollider"/>).
    /// </summary>
    private void Depenetrate(StepLane lane, int i, int side = -1, Vector3 sideNormal = default)
    {
        // Each pass pushes out of every overlapped collider along its separating normal. A body wedged into a corner is
        // pushed back and forth between two colliders, and out along what their pushes do not cancel: that takes passes.
        // At the body's own clock: its state is there. Rebased at the world time, a lagging body's free flight ran from
        // that origin as if it had got there already: a ball freed by a pair contact 11.8 ms behind the world, flying at
        // 1.13 m/s, was evaluated 1.3 cm back along its path at its next event, 4.4 mm into the floor (the 200-body
        // crowd, body 108 at step 108).
        double clock = ClockOf(i);
        Double3 placed = CenterOf(i);
        bool settled = false;
        for (int pass = 0; pass < MaxDepenetrationPasses; pass++)
        {
            var pose = new TrajectoryPose { Center = CenterOf(i), Local = FreeStartLocal(i) };
            int candidates = GatherCandidates(lane, LocalBounds(i, pose).Expand(ContactTolerance));
            bool moved = false;
            for (int k = 0; k < candidates; k++)
            {
                int c = lane.Candidates[k];
                if (!Touches(i, c))
                {
                    continue;
                }

                float d = ColliderDistance(i, pose, c, clock, out _, out Vector3 normal);
                if (d < 0f && c == side && _colliders[c].Kind != ColliderKind.HalfSpace)
                {
                    // Back to the side of the surface it was on, not out through the collider's side (ReleaseSide.cs).
                    pose.Center = pose.Center + ReleaseSidePush(i, pose, c, clock, sideNormal) * sideNormal;
                    moved = true;
                }
                else if (d < 0f)
                {
                    if (_deformation == DeformationMode.Planar)
                    {
                        normal = InPlane(normal);
                        normal.Z = 0f;
                        if (normal == Vector3.Zero)
                        {
                            continue;
                        }
                    }

                    pose.Center = pose.Center - (d - 0.5f * ContactTolerance) * normal;
                    moved = true;
                }
            }

            SetCenter(i, pose.Center);
            if (!moved)
            {
                settled = true;
                break;
            }
        }

        // Each pass's push is the shortest way out of one collider, which can carry the centre through another: a small
        // body stretched at once along a wall it stands against, in the corner where the wall's box overlaps the floor's,
        // leaves the wall downward and then the floor through its underside, out of the room (soak 0_sFDrWNM-k2). A centre
        // that was outside every collider is kept so: such a push is taken back and the body placed as below.
        if (settled && CenterOf(i) != placed && CentrePathMeetsCollider(lane, i, placed, CenterOf(i)) && !CentrePathMeetsCollider(lane, i, placed, placed))
        {
            Double3 passes = CenterOf(i);
            SetCenter(i, placed);
            if (!PushClear(lane, i, placed))
            {
                SetCenter(i, passes);
            }
        }
        else if (!settled && OverlapsCollider(lane, i, new TrajectoryPose { Center = CenterOf(i), Local = FreeStartLocal(i) }))
        {
            // The pushes cancel (out of one collider into another and back): the shortest push along one direction that
            // clears them all, from where the game put the body. Where none exists it stays as the passes left it.
            PushClear(lane, i, placed);
        }

        RebaseFree(i, clock);
    }

    /// <summary>
    /// Body <paramref name="i"/>'s pose about its centre as its free flight starts: the stored pose with the path rule
    /// applied at local time 0 (<see cref="FreeTrajectory.PoseAt"/>). They differ on a steep path started within a
    /// quarter of its window of the apex, where the axis snaps onto the full window's lean at once (65° for a body thrown
    /// at 0.39 m/s across and 0.14 m/s up): the push out of colliders must clear the pose the body flies in, not the
    /// one it was aligned in (soak duugWRrmy3D1: cleared in the one, it flew 3.7 cm inside a hull in the other).
    /// </summary>
    private Affine FreeStartLocal(int i)
    {
        if (_body[i].Mode != BodyMode.FreeSpace || (_body[i].Flags & BodyFlags.HoldAxis) != 0)
        {
            return LocalPoseOf(i);
        }

        Quaternion stored = OrientationOf(i);
        Quaternion q = stored;
        float sign = _sign[i];
        Vector3 v = VelocityOf(i);
        Alignment.AlignAlongPath(ref q, ref sign, v, v, _gravity);
        // Elsewhere the rule re-aligns an aligned axis to within round-off: the stored pose, bit for bit.
        if (!(Vector3.Dot(Alignment.PrincipalAxis(q), Alignment.PrincipalAxis(stored)) < StartSnapCosine))
        {
            return LocalPoseOf(i);
        }

        return Affine.FromRotationScale(q, Stretch.Scale(_stretch[i], _deformation), Vector3.Zero);
    }

    /// <summary>Below this cosine between the axes (0.1°) the free start pose is a snap of the axis, not round-off.</summary>
    private const float StartSnapCosine = 0.9999985f;

    /// <summary>World bounds of body <paramref name="i"/> at <paramref name="pose"/> (rounded outward).</summary>
    private Aabb LocalBounds(int i, in TrajectoryPose pose)
    {
        Aabb local = Aabb.OfMapped(_shape[i], pose.Local);
        Vector3 c = pose.Center.ToVector3();
        float slack = BoundsSlack(c);
        return new Aabb(local.Min + c - new Vector3(slack), local.Max + c + new Vector3(slack));
    }

    /// <summary>Most push-out passes of <see cref="Depenetrate"/> (each costs one distance query per overlapping collider).</summary>
    private const int MaxDepenetrationPasses = 64;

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

        c.Bounds = ColliderSweptBounds(index);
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
            c.Bounds = ColliderSweptBounds(index);
            _tree.MoveProxy(c.Proxy, c.Bounds, c.LinearVelocity * _stepDt);
        }
    }

    /// <summary>The collider's bounds over the current step: exact at both ends while it only translates, a swept sphere while it turns.</summary>
    private Aabb ColliderSweptBounds(int index)
    {
        ref readonly ColliderState c = ref _colliders[index];
        Vector3 start = c.Position.ToVector3();
        Vector3 travel = c.LinearVelocity * _stepDt;
        Aabb box;
        if (c.AngularVelocity != Vector3.Zero)
        {
            box = new Aabb(start - new Vector3(c.BoundingRadius), start + new Vector3(c.BoundingRadius));
        }
        else
        {
            box = Aabb.OfMapped(_colliderShape[index], Affine.FromRotationScale(c.Orientation, Vector3.One, start));
        }

        box.Min += Vector3.Min(travel, Vector3.Zero);
        box.Max += Vector3.Max(travel, Vector3.Zero);
        float slack = BoundsSlack(start);
        return box.Expand(slack);
    }

    /// <summary>
    /// Fills the lane's candidate buffer with the colliders that may touch a body: every half-space, plus the tree's
    /// colliders whose bounds overlap <paramref name="bounds"/>, sorted by slot so that results never depend on the
    /// tree's shape (which a restored world rebuilds differently). O(log M + k), not O(M).
    /// </summary>
    private int GatherCandidates(StepLane lane, in Aabb bounds)
    {
        int count = 0;
        if (_tree.ProxyCount > 0)
        {
            var gather = new CandidateGather { Lane = lane };
            _tree.Query(bounds, ref gather);
            count = gather.Count;
        }

        for (int k = 0; k < _halfSpaceCount; k++)
        {
            lane.AddCandidate(ref count, _halfSpaces[k]);
        }

        lane.SortCandidates(count);
        return count;
    }

    /// <summary>Bounds of everything a free-flying body can cover from local time 0 to <paramref name="horizon"/>.</summary>
    private static Aabb SweptBounds(in FreeTrajectory trajectory, float horizon)
    {
        Vector3 c1 = trajectory.OffsetAt(horizon).ToVector3();
        Vector3 min = Vector3.Min(Vector3.Zero, c1);
        Vector3 max = Vector3.Max(Vector3.Zero, c1);
        // Per axis the path is a parabola: its extreme lies at the vertex when that falls inside the interval.
        for (int axis = 0; axis < 3; axis++)
        {
            float g = trajectory.Gravity[axis];
            if (g != 0f)
            {
                float tv = -trajectory.Velocity[axis] / g;
                if (tv > 0f && tv < horizon)
                {
                    float x = trajectory.Velocity[axis] * tv + 0.5f * g * tv * tv;
                    min[axis] = MathF.Min(min[axis], x);
                    max[axis] = MathF.Max(max[axis], x);
                }
            }
        }

        // In free space the stretch never exceeds s_max and the lateral scale never exceeds 1 (a lift adds up to twice as
        // much again: LiftReachFactor).
        float reach = trajectory.Reach * trajectory.LiftReachFactor + 4f * ContactTolerance;
        Vector3 origin = trajectory.Origin.ToVector3();
        float slack = BoundsSlack(origin) + BoundsSlack(max - min);
        return new Aabb(origin + min - new Vector3(reach + slack), origin + max + new Vector3(reach + slack));
    }

    /// <summary>A unit normal projected into the XY plane of a planar world (kept as is if it has no in-plane part).</summary>
    private static Vector3 InPlane(Vector3 normal)
    {
        var flat = new Vector3(normal.X, normal.Y, 0f);
        float length = flat.Length();
        return length > 1e-6f ? flat / length : normal;
    }

    /// <summary>Marks every clearance void (a collider was added); optionally asks every free body to be pushed out first.</summary>
    private void InvalidateClearances(bool depenetrate)
    {
        _colliderEpoch++;
        Array.Fill(_clearUntil, double.NegativeInfinity, 0, _bodyHighWater);
        if (depenetrate)
        {
            for (int i = 0; i < _bodyHighWater; i++)
            {
                if (_bodySlots[i].Alive && _body[i].Mode == BodyMode.FreeSpace)
                {
                    _body[i].Flags |= BodyFlags.Depenetrate;
                }
            }
        }
    }

    /// <summary>Collects tree hits into the lane's candidate buffer without allocating.</summary>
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

    /// <summary>Signed distance (m) from body <paramref name="body"/>'s current pose to collider <paramref name="collider"/> as it is now (tests).</summary>
    internal float SignedDistance(BodyId body, ColliderId collider, out Vector3 normal)
    {
        int i = Resolve(body, nameof(body));
        int c = ResolveCollider(collider, nameof(collider));
        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        return ColliderDistance(i, pose, c, _time, out _, out normal);
    }

    /// <summary>Body <paramref name="body"/>'s centre in double (tests).</summary>
    internal Double3 ExactCenter(BodyId body) => CenterOf(Resolve(body, nameof(body)));

    /// <summary>The collider a resting or sliding body is supported by (null when none, or a body) (tests).</summary>
    internal ColliderId SupportOf(BodyId body)
    {
        int i = Resolve(body, nameof(body));
        return _body[i].Mode switch
        {
            BodyMode.Rest => _rest[i].Collider,
            BodyMode.Slide => _slide[i].Collider,
            _ => default,
        };
    }

    /// <summary>True when body <paramref name="body"/> lags behind world time (tests).</summary>
    internal bool IsLagging(BodyId body) => (_body[Resolve(body, nameof(body))].Flags & BodyFlags.Lagging) != 0;

    /// <summary>True while body <paramref name="body"/>'s take-off lift holds it off the plane it left (tests).</summary>
    internal bool IsLifted(BodyId body) => _lift[Resolve(body, nameof(body))].Active;

    /// <summary>True while body <paramref name="body"/> relaxes from a squash a pair contact cut short (tests).</summary>
    internal bool IsRelaxing(BodyId body) => _relax[Resolve(body, nameof(body))].Active;

    /// <summary>The time body <paramref name="body"/>'s state is at (the world time unless it lags) (tests).</summary>
    internal double BodyClock(BodyId body) => ClockOf(Resolve(body, nameof(body)));
}
