using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The collision-mode pose (paper §3.4): rotate the impact pose about the contact point, deform about the centre, keep
/// the touching material point on the contact point (stick), push along the normal until the body just touches the
/// contact plane, all in the frame of the surface touched; then push tangentially out of any pending surface (§3.6).
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Sets colliding body <paramref name="i"/>'s pose to its collision pose at world time <paramref name="time"/>.</summary>
    private void EvaluateCollision(int i, double time)
    {
        CollisionPose(i, time, out TrajectoryPose pose, out Quaternion q, out float s);
        SetCenter(i, pose.Center);
        SetOrientation(i, q);
        _stretch[i] = s;
    }

    /// <summary>The collision-mode pose of body <paramref name="i"/> at <paramref name="time"/>, pending surfaces pushed out (unless <paramref name="pushOut"/> is false).</summary>
    private void CollisionPose(int i, double time, out TrajectoryPose pose, out Quaternion q, out float s, bool pushOut = true)
    {
        ref readonly CollisionState c = ref _collision[i];
        float tau = Math.Clamp((float)(time - c.StartTime), 0f, c.Duration);
        ref readonly CollisionInterpolation interp = ref c.Interpolation;
        s = interp.StretchAt(tau);
        Quaternion turn = Quaternion.Identity;
        if (!c.Straight)
        {
            // (A straight collision has both angles 0: no turn fractions to divide out.)
            float squashTurn = c.TurnMid > 0f ? MathF.Min(tau / c.TurnMid, 1f) : 1f;
            float stretchTurn = c.Duration > c.TurnMid ? Math.Clamp((tau - c.TurnMid) / (c.Duration - c.TurnMid), 0f, 1f) : 1f;
            if (c.SquashTurnAngle != 0f)
            {
                turn = Quaternion.CreateFromAxisAngle(c.SquashTurnAxis, c.SquashTurnAngle * squashTurn);
            }

            if (c.StretchTurnAngle != 0f && stretchTurn > 0f)
            {
                turn = Quaternion.CreateFromAxisAngle(c.StretchTurnAxis, c.StretchTurnAngle * stretchTurn) * turn;
            }
        }

        // Everything relative to the contact point, in the surface's frame as it was at impact.
        Quaternion local = c.Straight ? c.OrientationAtImpact : Quaternion.Normalize(turn * c.OrientationAtImpact);
        Vector3 center = c.Straight ? c.CenterOffset : Vector3.Transform(c.CenterOffset, turn);
        Vector3 scale = Stretch.Scale(s, _deformation);
        var affine = Affine.FromRotationScale(local, scale, center);
        Vector3 n = c.Normal;
        if (!c.Straight)
        {
            // Stick: the touching material point keeps its place along the surface (no sliding). A straight bounce
            // needs none, and skipping it keeps float noise from walking the body along the surface.
            Vector3 slide = -affine.Transform(c.LocalContact);
            center += slide - Vector3.Dot(slide, n) * n;
            affine.T = center;
        }

        // Push along n until the deepest point lies on the contact plane (through the origin here): touching, not penetrating.
        Vector3 deepest = ShapeSupport.SupportWorld(_shape[i], affine, -n);
        center -= Vector3.Dot(deepest, n) * n;
        SurfaceFrame frame = SurfaceFrameAt(c.Surface, time);
        if (!c.Straight)
        {
            Vector3 down = LevelDirection(c, frame, time);
            if (down != Vector3.Zero)
            {
                // Level: against a wall the turn about the contact point carries the centre up or down the wall (by up to
                // its distance from the contact point, half a metre for a 0.5 m ball), with gravity off; the energy
                // correction then paid a climb out of the take-off speed, leaving the bounce floor's 1 mm/s. Along the
                // wall the centre keeps its height at impact instead (still touching the plane: the shift lies in it); so
                // it does on a slope it settles on. (A projection: it only removes part of the centre's motion.)
                center -= Vector3.Dot(center - c.CenterOffset, down) * down;
            }
        }

        if (!c.Straight && SphereCarriedByItsSurface(i, c))
        {
            // A sphere's turn shows only in its stretch: on a moving collider its axis comes in on the line it flew
            // along in the world, not the one it moves along relative to the collider, and the turn about the contact
            // point carried its centre along the surface whichever way that line leaned, ahead of the body (a ball
            // landing on a platform at 1.43 m/s, itself at 0.39 m/s, moved at 2.6 m/s in its collision; in a carried
            // stack, 6.5 cm ahead into a box above it). Settling there, the surface carries it: along the surface the
            // centre keeps its place. (A bounce keeps the paper's swing: a ball off a paddle.)
            Vector3 shift = center - c.CenterOffset;
            center -= shift - Vector3.Dot(shift, n) * n;
        }

        if (c.HoldsUnderReach)
        {
            // Under a ceiling the un-stretching about the contact point would lift the centre above what the impact
            // speed reaches (CartoonWorld.OverheadRise.cs): it drops along gravity, off the contact plane, instead.
            center = HeldUnderReach(c, center);
        }

        if (_deformation == DeformationMode.Planar)
        {
            center.Z = c.CenterOffset.Z;
        }

        pose.Center = frame.Origin + frame.Rotate(center);
        if (frame.Unrotated)
        {
            // The same rotation and scale as the affine above (only its translation differs): no second matrix.
            q = local;
            pose.Local = affine;
            pose.Local.T = Vector3.Zero;
        }
        else
        {
            q = Quaternion.Normalize(frame.Rotation * local);
            pose.Local = Affine.FromRotationScale(q, scale, Vector3.Zero);
        }

        if (pushOut && _pending[i].Count > 0)
        {
            ResolvePendingContacts(i, time, frame.Rotate(n), ref pose);
        }
    }

    /// <summary>True when body <paramref name="i"/> is a sphere settling on a kinematic collider (a collision ending in a slide or a rest there).</summary>
    private bool SphereCarriedByItsSurface(int i, in CollisionState c) =>
        c.Outcome != CollisionOutcome.TakeOff && _shape[i].Kind == Shapes.ShapeKind.Sphere && c.Surface.Kind == SurfaceKind.Collider && SurfaceIsKinematic(c.Surface);

    /// <summary>
    /// The downhill direction in the plane of a collision's surface (in the surface's frame), along which the collision
    /// pose keeps the centre at its impact height; zero where it does not: a surface gravity presses the body onto beyond
    /// round-off (a floor or a slope: the turn carries the centre along it, as the paper's), a level floor or ceiling (no direction in
    /// its plane changes the height), a turning surface (its frame turns gravity during the collision), a body, and an
    /// edge or a corner of a box or hull (its contact plane is no face: a shift along it runs into the faces beside it).
    /// A contact that settles on a slope keeps its height too where its turn would lift the centre above what its impact
    /// speed reaches (<see cref="CollisionState.LevelOnSlope"/>): it has no take-off speed for the energy rule to pay that
    /// climb from.
    /// </summary>
    private Vector3 LevelDirection(in CollisionState c, in SurfaceFrame frame, double time)
    {
        // Whether the surface turns, as at impact: read from its angular velocity now, a kinematic wall set turning
        // mid-collision (SetKinematicVelocity, however slowly) let go of the held height and the centre dropped to its
        // unheld place in one step (7.6 cm for a cylinder against a wall).
        if (c.Surface.IsBody || c.TurningAtImpact)
        {
            return Vector3.Zero;
        }

        // Gravity as it was at impact, in the surface's frame then: turned mid-collision (SetGravity), the held direction
        // would change with it and the centre jump to its unheld place in one step (a cylinder against a wall with gravity
        // turned sideways dropped 7.4 cm along the wall, 3.3 cm into the floor below: soak world bXbizlqvBFf1). A surface
        // turning since carries the held direction with it: the pose in its frame is the one it would have had unturned.
        Vector3 g = c.GravityAtImpact;
        float gn = Vector3.Dot(g, c.Normal);
        // A wall tilted under its normal's round-off is a wall: its sign would pick the rule (CartoonWorld.Collision.cs).
        if (PressesBeyondRoundOff(g, c.Normal) && !c.LevelOnSlope)
        {
            return Vector3.Zero;
        }

        Vector3 along = g - gn * c.Normal;
        // Under a thousandth of gravity along the plane (a level ceiling up to float noise), the height is the normal's.
        return along.LengthSquared() > 1e-6f * g.LengthSquared() && OnFace(c.Surface, frame.Rotate(c.Normal), time) ? Vector3.Normalize(along) : Vector3.Zero;
    }

    /// <summary>
    /// Pushes the body out of the pending surfaces it penetrates, by the shortest translation that leaves it in no pending
    /// plane: along the primary surface (normal <paramref name="primary"/>) when that can serve them all, else off it
    /// (never into a static primary). A body wedged between a wall and a slope is thus lifted out of the wedge rather
    /// than pushed from one into the other. The push is found in phases, each re-measuring the colliders where the one
    /// before leaves the body and correcting the planes it serves: the planes measured at the unpushed pose
    /// (<see cref="MeasurePendingPlanes"/>), the planes left out marked (<see cref="MarkLeftOutPlanes"/>), the push
    /// bounded by those left-out colliders it enters (<see cref="PushJoiningLeftOut"/>), penetrated planes measured again
    /// where a long push leaves the body (<see cref="RepushWherePushed"/>), squeezed planes clear of their
    /// colliders replaced (<see cref="RepushClearSqueezed"/>), the push kept on the primary's corner or edge
    /// (<see cref="KeepPushOnFeature"/>), and a head-on plane's way out tried (<see cref="HeadOnWayOut"/>).
    /// </summary>
    private void ResolvePendingContacts(int i, double time, Vector3 primary, ref TrajectoryPose pose)
    {
        var all = new PendingPlanes
        {
            Normals = stackalloc Vector3[PendingContacts.Capacity],
            Depths = stackalloc float[PendingContacts.Capacity],
            Origins = stackalloc Double3[PendingContacts.Capacity],
            LeftOut = stackalloc bool[PendingContacts.Capacity],
            Entry = stackalloc int[PendingContacts.Capacity],
            WayOutNormals = stackalloc Vector3[PendingContacts.Capacity],
            WayOutDepths = stackalloc float[PendingContacts.Capacity],
            WayOutOrigins = stackalloc Double3[PendingContacts.Capacity],
        };
        int count = MeasurePendingPlanes(i, time, primary, pose, all, out bool any, out bool anyWayOut);
        if (!any)
        {
            return;
        }

        PendingPlanes planes = all.Slice(count);
        bool anyLeftOut = MarkLeftOutPlanes(i, time, pose, planes);
        Vector3 push = PushJoiningLeftOut(i, time, primary, pose, planes, anyLeftOut);
        push = RepushWherePushed(i, time, primary, pose, planes, push);
        push = RepushClearSqueezed(i, time, primary, pose, planes, push);
        push = KeepPushOnFeature(i, time, primary, pose, planes, push);
        if (anyWayOut)
        {
            push = HeadOnWayOut(i, time, primary, pose, planes, push);
        }

        pose.Center = pose.Center + push;
    }

    /// <summary>
    /// The pending planes one collision pose is pushed out of, packed (a queued body has none), as
    /// <see cref="ResolvePendingContacts"/>'s phases correct them: each plane's world normal, the body's depth in it at
    /// the unpushed pose (m; negative when clear) and a point on it; whether it is left out of the pushes (a corner's,
    /// an edge's or a past-the-face plane the body is clear of, until the collider itself is found entered); its pending
    /// contact's index in the queue; and the way out of the collider of a plane facing the primary head-on that stood
    /// (<see cref="RemeasurePendingContact"/>; depth 0 where there is none). Spans over the resolving call's stack.
    /// </summary>
    private ref struct PendingPlanes
    {
        public Span<Vector3> Normals;
        public Span<float> Depths;
        public Span<Double3> Origins;
        public Span<bool> LeftOut;
        public Span<int> Entry;
        public Span<Vector3> WayOutNormals;
        public Span<float> WayOutDepths;
        public Span<Double3> WayOutOrigins;

        /// <summary>The first <paramref name="count"/> planes.</summary>
        public readonly PendingPlanes Slice(int count) => new()
        {
            Normals = Normals[..count],
            Depths = Depths[..count],
            Origins = Origins[..count],
            LeftOut = LeftOut[..count],
            Entry = Entry[..count],
            WayOutNormals = WayOutNormals[..count],
            WayOutDepths = WayOutDepths[..count],
            WayOutOrigins = WayOutOrigins[..count],
        };
    }

    /// <summary>
    /// Phase 1: writes into <paramref name="planes"/> the plane of each of colliding body <paramref name="i"/>'s pending
    /// contacts that is no body, packed, with the body's depth in it at <paramref name="pose"/>; a plane the body
    /// penetrates is re-measured against its collider (<see cref="RemeasurePendingContact"/>), so that it stands for the
    /// collider only where the collider is: invariant restored, no penetrated plane pushes the body out of a place its
    /// collider is not. Returns the number of planes; <paramref name="any"/> whether the body penetrates any,
    /// <paramref name="anyWayOut"/> whether any plane facing the primary head-on has a way out kept beside it.
    /// </summary>
    private int MeasurePendingPlanes(int i, double time, Vector3 primary, in TrajectoryPose pose, in PendingPlanes planes, out bool any, out bool anyWayOut)
    {
        ref readonly PendingContacts pending = ref _pending[i];
        int count = 0;
        any = false;
        anyWayOut = false;
        for (int q = 0; q < pending.Count; q++)
        {
            PendingContact p = pending[q];
            if (p.Surface.IsBody)
            {
                // A queued body is no plane to be pushed out of: it moves on its own (its velocity state is its planned
                // take-off while it squashes), so a plane moving with it swept through this body and pushed it along its
                // surface at many times that speed (60 m/s up a wall). The pair's time of impact keeps the two apart.
                continue;
            }

            SurfaceFrame f = SurfaceFrameAt(p.Surface, time);
            Vector3 n2 = f.Rotate(p.Normal);
            Vector3 support = ShapeSupport.SupportWorld(_shape[i], pose.Local, -n2);
            float penetration = -((float)Double3.Dot(pose.Center - f.Origin, n2) + Vector3.Dot(support, n2));
            planes.Origins[count] = f.Origin;
            planes.WayOutDepths[count] = 0f;
            float facing = Vector3.Dot(n2, primary);
            if (penetration > 0f)
            {
                bool headOn = facing < 0f && 1f - facing * facing < 0.01f;
                bool slot = facing < SlotFacing;
                bool stale = !headOn && !OnFace(p.Surface, n2, time);
                // A plane facing the primary (a slot) is served along the primary by a push of its depth over the sine
                // between them, and it stands for its collider only about the feature it was queued on: a face's plane
                // reaches past the face's end. Such a plane is measured against the collider itself
                // (RemeasurePendingContact). A hull body squashing on a box's corner grew five times as tall up through
                // the end of the box above, whose bottom face was queued: the push out of that face's plane ran 1.9 m
                // along the primary, where 0.19 m sideways cleared the box, and carried it 0.21 m into the floor (soak
                // world 8rSkpuhGvHB2). (Taking the collider's way out for every penetrated plane let a ball in a thin-walled
                // box, through a wall near its edge, out through that wall's end: ClosedBox_KeepsBodyInside.)
                // Nor does a plane that is none of the collider's faces stand for it once the body has left it: queued
                // from inside a ramp's thin tip (the way out straight down, through the floor), it held a body that had
                // moved off the ramp 2.7 cm into the floor, sharing the overlap with the floor's plane it faced
                // (6YyS-mmpRkG2); nor while the body is only a little way in: a corner's plane read 0.567 m deep where a
                // ball squashing past the corner was 2.4 cm into the collider, and the squeezed push out of it and the
                // floor's plane left the ball 0.25 m in the floor (6tGnv_bFba92). Any other penetrated plane stands while
                // the body is in its collider, but not once the body is clear of it: a body squashing on the floor rose
                // over the top of a low wedge's face, 1.0 cm clear of the wedge, still 7.7 cm inside the face's plane,
                // and that plane, facing the wall's, held it 8 cm in the wall (9lCcwkoz3Qx1, 70 km out).
                RemeasurePendingContact(i, p.Surface, time, pose, primary, slot, stale, headOn || stale, ref n2, ref penetration, ref planes.Origins[count], out planes.WayOutNormals[count], out planes.WayOutDepths[count], out planes.WayOutOrigins[count]);
                anyWayOut |= planes.WayOutDepths[count] > 0f;
            }

            any |= penetration > 0f;
            planes.Normals[count] = n2;
            planes.Depths[count] = penetration;
            planes.Entry[count++] = q;
        }

        return count;
    }

    /// <summary>
    /// Phase 2: marks the planes left out of the first push: those colliding body <paramref name="i"/> is clear of at
    /// <paramref name="pose"/> that stand for their collider only about a feature (a corner's, an edge's or a
    /// knife-edge tip's plane, or a face's plane the body meets its collider past the end of). Invariant restored: no
    /// plane bounds a push where its collider is not. True when any plane is left out.
    /// </summary>
    private bool MarkLeftOutPlanes(int i, double time, in TrajectoryPose pose, in PendingPlanes planes)
    {
        // A plane the body is clear of still bounds the push out of the others. The plane of a corner, an edge or a
        // knife-edge tip stands for its collider only about that feature: a push along it can carry the body over the face
        // beside it (a low ramp's tip read as a wall across the floor, and a body squashing between it and a wall was
        // pushed 0.5 m into the wall). Such a plane does not bound the first push (PushJoiningLeftOut measures the
        // collider itself where the push leaves the body), nor does a face's plane the body meets its collider past the
        // end of: a body squashed flat between a wall and a low wedge's upright face rose over the wedge's top, clear of it,
        // and that face's plane, facing the wall's, held it midway between the two, 0.54 m into the wall (soak world
        // 6YhO9_4uihQ1). Beside the face the plane still bounds the push (bounding none pushed a cylinder squashed at the
        // floor beside a wedge 0.20 m into it: 4imIa5FCwLw1).
        ref readonly PendingContacts pending = ref _pending[i];
        bool anyLeftOut = false;
        for (int k = 0; k < planes.Normals.Length; k++)
        {
            Surface surface = pending[planes.Entry[k]].Surface;
            planes.LeftOut[k] = planes.Depths[k] <= 0f && (!OnFace(surface, planes.Normals[k], time) || PastFace(i, surface, time, pose, planes.Normals[k]));
            anyLeftOut |= planes.LeftOut[k];
        }

        return anyLeftOut;
    }

    /// <summary>
    /// Phase 3: the push out of the planes that stand, each left-out collider it carries colliding body
    /// <paramref name="i"/> into then joining the planes that bound it (its own plane there), and the push found again,
    /// until one leaves the body in none of the left-out colliders. Invariant restored: the push leads into no collider
    /// whose plane was left out. Each plane joins once, so at most one push more than there are left-out planes.
    /// </summary>
    private Vector3 PushJoiningLeftOut(int i, double time, Vector3 primary, in TrajectoryPose pose, in PendingPlanes planes, bool anyLeftOut)
    {
        // Measured after the first push alone, a squashed cylinder's second push (straight up out of the floor, bounded
        // by a wedge's corner the first had run it into) carried its upper end 4.3 cm into a diamond whose vertex plane
        // was queued and which the first push had left it clear of (soak world eIUv3ztaITu2;
        // Reliability/FullPendingQueueTests): each push is measured against all the colliders still left out.
        Vector3 push = PendingPush(i, time, primary, pose, planes);
        while (anyLeftOut && JoinEnteredLeftOut(i, time, pose, push, planes))
        {
            push = PendingPush(i, time, primary, pose, planes);
            anyLeftOut = planes.LeftOut.Contains(true);
        }

        return push;
    }

    /// <summary>
    /// Measures each left-out plane's box or hull where push <paramref name="push"/> leaves colliding body
    /// <paramref name="i"/>; one the body is in joins the planes that bound the push, as the collider's plane through its
    /// closest point (or, where that plane would squeeze the body against a facing plane, the collider's separating plane
    /// at the unpushed pose; or the plane it was queued with, where the collider's way out leads back across it). True
    /// when any plane joined.
    /// </summary>
    private bool JoinEnteredLeftOut(int i, double time, in TrajectoryPose pose, Vector3 push, in PendingPlanes planes)
    {
        ref readonly PendingContacts pending = ref _pending[i];
        TrajectoryPose pushed = Moved(pose, push);
        bool joined = false;
        for (int k = 0; k < planes.Normals.Length; k++)
        {
            PendingContact p = pending[planes.Entry[k]];
            Surface surface = p.Surface;
            if (!planes.LeftOut[k] || !IsLiveCollider(surface))
            {
                continue;
            }

            float d = ColliderPlane(i, pushed, surface.Index, time, out Double3 point, out Vector3 n, out float length);
            if (!(d < 0f) || !(length > 0.5f))
            {
                continue;
            }

            planes.LeftOut[k] = false;
            joined = true;
            // The collider's plane through its closest point where the push leaves the body, as the unpushed pose meets
            // it: the collider lies wholly behind it, so a push within it stays clear, and it is the collider where the
            // push goes (the first push measured it there).
            Vector3 wayOut = n / length;
            float wayOutDepth = -d + Vector3.Dot(wayOut, push);
            bool squeezes = SqueezedAgainstStanding(k, wayOut, wayOutDepth, planes);
            Vector3 queued = SurfaceFrameAt(surface, time).Rotate(p.Normal);
            if (!(Vector3.Dot(n, planes.Normals[k]) > 0f))
            {
                // The way out of it leads back across the plane. Deep in a thin wall (its far side), the plane it was
                // queued with bounds the push, as it would have. But the plane may be the collider's separating plane at
                // the unpushed pose, measured in its place (MeasurePendingPlanes: the body was in the queued plane there
                // but clear of the collider), which reaches past the collider's extent: where the way out does
                // not lead back across the queued plane either and squeezes the body against no facing plane, it bounds
                // the push instead. A cylinder squashed to a 2.3 m plank on a floor hull's slope, pushed 1.6 m up the
                // slope out of the floor, ran its upper face 1.5 cm under a hanging diamond's bottom vertex, whose plane
                // had been read at the unpushed pose as the diamond's separating plane there (normal (1, 0.016), 0.53 m
                // clear); that plane, facing the right wall, squeezed the plank against the wall, and the overlap the two
                // shared left it 6.75 cm in the wall, 0.21 m clear of the diamond (soak world 26mddCaF6Pc2;
                // Reliability/SqueezedSeparatingPlaneTests). The way out, down the plank's axis, let it on up the slope.
                if (!(Vector3.Dot(planes.Normals[k], queued) < 0.9999f) || !(Vector3.Dot(wayOut, queued) > 0f) || squeezes)
                {
                    continue;
                }
            }
            else if (wayOutDepth > 0f && squeezes)
            {
                // That plane reads the unpushed pose as inside, so it is a face's plane reaching past the face's end
                // when the unpushed pose is clear of the collider: the first push slid the body under the face (along
                // the primary), not the body's own place. Where it squeezes the body against a facing plane, the
                // collider's separating plane at the unpushed pose bounds the push instead (the collider lies wholly
                // behind it too). A cylinder squashing on a floor hull's slope, the floor queued, was slid 0.43 m up
                // the slope under a box's bottom face (the box's corner queued, 7 cm clear of the body straight up);
                // that face's plane read the unpushed body 9 cm inside, facing the floor's: squeezed, it was pushed
                // 16 cm down the slope, 8 cm into the floor (soak world dufThpxAlrW2; Reliability/PendingUnderFaceTests).
                float d0 = ColliderPlane(i, pose, surface.Index, time, out Double3 point0, out Vector3 n0, out float length0);
                if (d0 > 0f && length0 > 0.5f)
                {
                    planes.Normals[k] = n0 / length0;
                    planes.Depths[k] = -d0;
                    planes.Origins[k] = point0;
                    continue;
                }
            }

            planes.Normals[k] = wayOut;
            planes.Depths[k] = wayOutDepth;
            planes.Origins[k] = point;
        }

        return joined;
    }

    /// <summary>Rounds of <see cref="RepushWherePushed"/>: each measures the penetrated colliders where the push before leaves the body.</summary>
    private const int PushedRemeasures = 4;

    /// <summary>
    /// A push at least this many times as long as a penetrated plane's depth carries the body far from where the plane was
    /// measured (<see cref="ReplacePushedPenetrated"/>).
    /// </summary>
    private const float FarPush = 2f;

    /// <summary>
    /// Phase 3b: where push <paramref name="push"/>, long compared with the depth of a penetrated box's or hull's plane
    /// that stands, leaves colliding body <paramref name="i"/> inside that collider against another of its features, the
    /// collider's plane there takes the plane's place (<see cref="ReplacePushedPenetrated"/>) and the push is found again,
    /// left-out colliders it enters joining as before, for at most <see cref="PushedRemeasures"/> rounds. Invariant
    /// restored: a penetrated collider bounds the push by its feature where the push leaves the body.
    /// </summary>
    private Vector3 RepushWherePushed(int i, double time, Vector3 primary, in TrajectoryPose pose, in PendingPlanes planes, Vector3 push)
    {
        // A penetrated collider is measured at the unpushed pose, and its feature there stands for it wherever the push
        // goes; a push long beside its depth leaves the body far from that place, where another feature of the collider
        // may be the one it meets. A 0.51 x 0.08 m plank standing on a box floor against a box's side face (the primary),
        // the collision pose 0.2155 m in the floor, had a diamond overhead measured at the unpushed pose, 0.2 m below
        // where the push out of the floor leaves it: there its closest feature flipped with the turn between its lower
        // right face (the push, 0.09 m right and 0.215 m up, clears all) and its bottom vertex, whose plane faced the
        // floor's; the push served the floor alone, straight up 9.6 cm into the diamond's lower right face (soak world
        // 42TFCrakHf41; Reliability/PushedPenetratedPlaneTests). Measured again there, the face bounds the push. (Only a
        // collider the push leaves the body in: one it leaves the body clear of bounds the push as measured.)
        for (int round = 0; round < PushedRemeasures && ReplacePushedPenetrated(i, time, pose, push, planes); round++)
        {
            push = PendingPush(i, time, primary, pose, planes);
            while (planes.LeftOut.Contains(true) && JoinEnteredLeftOut(i, time, pose, push, planes))
            {
                push = PendingPush(i, time, primary, pose, planes);
            }
        }

        return push;
    }

    /// <summary>
    /// Replaces each box's or hull's plane that stands, penetrated at the unpushed pose, where push
    /// <paramref name="push"/> is at least <see cref="FarPush"/> times its depth and leaves colliding body
    /// <paramref name="i"/> inside the collider against another feature (its normal there off the plane's, but not back
    /// across it, and squeezing the body against no facing plane), by the collider's plane through its closest point
    /// there (the body's depth in it read at the unpushed pose). True when any plane was replaced.
    /// </summary>
    private bool ReplacePushedPenetrated(int i, double time, in TrajectoryPose pose, Vector3 push, in PendingPlanes planes)
    {
        ref readonly PendingContacts pending = ref _pending[i];
        TrajectoryPose pushed = Moved(pose, push);
        float far = push.Length();
        bool replaced = false;
        for (int k = 0; k < planes.Normals.Length; k++)
        {
            Surface surface = pending[planes.Entry[k]].Surface;
            if (planes.LeftOut[k] || !(planes.Depths[k] > 0f) || !(far >= FarPush * planes.Depths[k]) || !IsLiveSolid(surface))
            {
                continue;
            }

            float d = ColliderPlane(i, pushed, surface.Index, time, out Double3 point, out Vector3 n, out float length);
            if (!(d < -SupportReach) || !(length > 0.5f))
            {
                continue;
            }

            // The same feature (the plane exact there): the push is squeezed, not misled. The way out back across the
            // plane leads through a thin wall's far side, where the plane it was measured with is the way back.
            Vector3 unit = n / length;
            float cos = Vector3.Dot(unit, planes.Normals[k]);
            float depth = -d + Vector3.Dot(unit, push);
            if (!(cos < 0.9999f) || !(cos > 0f) || SqueezedAgainstStanding(k, unit, depth, planes))
            {
                continue;
            }

            planes.Normals[k] = unit;
            planes.Depths[k] = depth;
            planes.Origins[k] = point;
            replaced = true;
        }

        return replaced;
    }

    /// <summary>
    /// True when a plane (unit <paramref name="normal"/>, the body's depth <paramref name="depth"/> in it at the unpushed
    /// pose) in place of plane <paramref name="k"/> faces another plane that stands (not left out) and the body does not
    /// fit between the two (its depths add up to more than 0): a pair the shortest pending push serves as squeezed, the
    /// two sharing the overlap.
    /// </summary>
    private static bool SqueezedAgainstStanding(int k, Vector3 normal, float depth, in PendingPlanes planes)
    {
        for (int m = 0; m < planes.Normals.Length; m++)
        {
            if (m != k && !planes.LeftOut[m] && Vector3.Dot(normal, planes.Normals[m]) < FacingPlanes && depth + planes.Depths[m] > 0f)
            {
                return true;
            }
        }

        return false;
    }

    /// <summary>
    /// Phase 4: where push <paramref name="push"/> leaves colliding body <paramref name="i"/> squeezed in a face's plane
    /// but clear of its collider (<see cref="SeparateClearSqueezedPlanes"/>), the push found again with that collider's
    /// separating plane in the plane's place. Invariant restored: a squeezed push shares no overlap with a plane where
    /// its collider is not.
    /// </summary>
    private Vector3 RepushClearSqueezed(int i, double time, Vector3 primary, in TrajectoryPose pose, in PendingPlanes planes, Vector3 push)
    {
        // A face's plane stands for its collider only on the face: where the push leaves the body in that plane, squeezed
        // against a facing one, but clear of the collider (its widest point past the face's end), sharing the overlap
        // held it in the other where no collider is. A cylinder squashing on the floor in a 1 m slot between the left
        // wall and a hull's upright face, turned to 1.00027 m wide, was set 0.136 mm into the wall while 2.1 mm clear of
        // the hull (soak world 0h7ebbV591A1; Reliability/SharedSqueezePastFaceTests).
        return SeparateClearSqueezedPlanes(i, time, pose, push, planes) ? PendingPush(i, time, primary, pose, planes) : push;
    }

    /// <summary>
    /// Phase 5: push <paramref name="push"/> kept on the primary's corner or edge (<see cref="KeepOnFeature"/>), unless
    /// that carries colliding body <paramref name="i"/> deeper into a left-out collider (<see cref="IntoLeftOut"/>); where
    /// the kept push leaves the body squeezed in a plane clear of its collider, that plane is replaced and the push found
    /// and kept again, standing where it leaves the body no deeper in any pending collider. Invariant restored: the body
    /// stays on its primary's feature without being turned into another collider.
    /// </summary>
    private Vector3 KeepPushOnFeature(int i, double time, Vector3 primary, in TrajectoryPose pose, in PendingPlanes planes, Vector3 push)
    {
        // The push kept on the primary's corner or vertex is not measured against the colliders of the planes left out of
        // the pushes (above): where it carries the body deeper into one than the push it turned, that push stands. A
        // sphere squashed to a 3 m plank turning about a diamond's vertex, the floor queued and a turned diamond's plane
        // left out (5.9 cm clear of it after the push out of the floor), was turned about the vertex 0.19 m into that
        // diamond, 0.30 m the frame after (soak world aDVulqt4Htd2; Reliability/KeptOnFeaturePushTests).
        Vector3 kept = KeepOnFeature(i, time, primary, pose, push, planes);
        if (kept != push && IntoLeftOut(i, time, pose, push, kept, planes))
        {
            return push;
        }

        if (kept == push || !SeparateClearSqueezedPlanes(i, time, pose, kept, planes))
        {
            return kept;
        }

        // Turned about the corner, the body may lie in a plane that stood, squeezed against a facing one, but clear of
        // that plane's collider (its corner's plane, or a face's past the face's end): the overlap shared with that
        // plane, where no collider is, then holds the body in the facing collider. A sphere squashed to a plank
        // hanging from a diamond's vertex, between a slope's face and a turned diamond's vertex plane 174 degrees
        // apart, was turned 0.13 m clear of the turned diamond and left 0.13 m in the slope (soak world aDVulqt4Htd2
        // at the origin; Reliability/KeptOnFeaturePushTests). With the collider's separating plane in that plane's
        // place (as for the push above), the pushes are found and kept on the corner again; they stand where they
        // leave the body no deeper in any pending collider than the push they replace (else that one stands).
        Vector3 again = PendingPush(i, time, primary, pose, planes);
        Vector3 turned = KeepOnFeature(i, time, primary, pose, again, planes);
        if (turned != again && IntoLeftOut(i, time, pose, again, turned, planes))
        {
            turned = again;
        }

        return DeepestInPending(i, time, pose, turned, planes.Entry) > MathF.Max(DeepestInPending(i, time, pose, kept, planes.Entry), SupportReach) ? kept : turned;
    }

    /// <summary>
    /// Where push <paramref name="push"/> leaves colliding body <paramref name="i"/> inside a box's or hull's pending plane
    /// that stood (not left out), whether the unpushed pose was in it or the push carried the body into it, squeezed
    /// against a facing plane it is also in, but clear of that plane's collider: that collider's separating plane through
    /// its closest point at the pushed pose takes the plane's place (its depth read at the unpushed pose). True when any
    /// plane was replaced.
    /// </summary>
    private bool SeparateClearSqueezedPlanes(int i, double time, in TrajectoryPose pose, Vector3 push, in PendingPlanes planes)
    {
        ref readonly PendingContacts pending = ref _pending[i];
        Span<Vector3> normals = planes.Normals;
        Span<float> depths = planes.Depths;
        Span<Double3> origins = planes.Origins;
        TrajectoryPose shared = Moved(pose, push);
        bool replaced = false;
        for (int k = 0; k < normals.Length; k++)
        {
            Surface surface = pending[planes.Entry[k]].Surface;
            // A plane the unpushed pose is clear of counts too: the push may carry the body into it far from its collider.
            // A box turning on a slope, pushed up over a box's queued corner, ran into the plane of a diamond's bottom
            // vertex hanging above the slope (the box's top face through it, 179 degrees off the corner's plane); 0.77 m
            // right of the vertex and more than 5 cm clear of the diamond, the two planes shared the overlap and held the
            // box 17.5 mm in the corner's box (soak world ecHcL43v4pJ1; Reliability/SqueezedIntoClearPlaneTests).
            if (planes.LeftOut[k] || !IsLiveSolid(surface) || !(SqueezedDepth(i, shared, normals[k], origins[k], Vector3.Zero) > 0f))
            {
                continue;
            }

            bool facing = false;
            for (int m = 0; m < normals.Length && !facing; m++)
            {
                facing = m != k && Vector3.Dot(normals[k], normals[m]) < FacingPlanes && SqueezedDepth(i, shared, normals[m], origins[m], Vector3.Zero) > 0f;
            }

            if (!facing)
            {
                continue;
            }

            float d = ColliderPlane(i, shared, surface.Index, time, out Double3 point, out Vector3 n, out float length);
            if (!(d > 0f) || !(length > 0.5f))
            {
                continue;
            }

            normals[k] = n / length;
            depths[k] = -d + Vector3.Dot(normals[k], push);
            origins[k] = point;
            replaced = true;
        }

        return replaced;
    }

    /// <summary>
    /// The deepest colliding body <paramref name="i"/>, pushed by <paramref name="push"/>, lies in the collider of any of
    /// its pending contacts (m; negative when clear of all, by the least clearance).
    /// </summary>
    private float DeepestInPending(int i, double time, in TrajectoryPose pose, Vector3 push, ReadOnlySpan<int> entry)
    {
        ref readonly PendingContacts pending = ref _pending[i];
        TrajectoryPose pushed = Moved(pose, push);
        float deepest = float.NegativeInfinity;
        for (int k = 0; k < entry.Length; k++)
        {
            Surface surface = pending[entry[k]].Surface;
            if (!IsLiveCollider(surface))
            {
                continue;
            }

            float d = ColliderDistance(i, pushed, surface.Index, time, out _, out _);
            if (float.IsFinite(d))
            {
                deepest = MathF.Max(deepest, -d);
            }
        }

        return deepest;
    }

    /// <summary>
    /// True when push <paramref name="kept"/> (the push kept on the primary's feature) leaves colliding body
    /// <paramref name="i"/> deeper inside the collider of a plane left out of the pushes (a corner's, an edge's or a
    /// past-the-face plane the body is clear of) than push <paramref name="unkept"/> does.
    /// </summary>
    private bool IntoLeftOut(int i, double time, in TrajectoryPose pose, Vector3 unkept, Vector3 kept, in PendingPlanes planes)
    {
        ref readonly PendingContacts pending = ref _pending[i];
        TrajectoryPose before = Moved(pose, unkept);
        TrajectoryPose after = Moved(pose, kept);
        for (int k = 0; k < planes.LeftOut.Length; k++)
        {
            Surface surface = pending[planes.Entry[k]].Surface;
            if (!planes.LeftOut[k] || !IsLiveCollider(surface))
            {
                continue;
            }

            float d = ColliderDistance(i, after, surface.Index, time, out _, out _);
            if (d < -SupportReach && d < ColliderDistance(i, before, surface.Index, time, out _, out _))
            {
                return true;
            }
        }

        return false;
    }

    /// <summary>
    /// Phase 6: push <paramref name="push"/> of colliding body <paramref name="i"/> out of its pending planes, or, where it
    /// leaves the body inside the collider of a plane facing the primary head-on that stood against a way out of about its
    /// depth (a way-out depth above 0, the way out served along the primary), the push with that way out in the plane's
    /// place when it leaves the body shallower in that collider and no deeper in the other planes. Invariant restored: a
    /// head-on plane whose push is nil does not hold the body in its collider. The push out of a plane facing a static
    /// primary head-on is nil (it is served along neither), so such a plane kept the body in its collider wherever the
    /// body had gone in elsewhere than through the face: a cylinder squashing in the slot between a hull's face and a
    /// turned box's face (cosine -0.9993), stretching back out over the box's upper end, took the box's corner in its flat
    /// end; the way out along its axis was 96.7 % of the face plane's depth, so the plane stood, and left it 1.49 cm in the
    /// box, where the step before the way out (under 90 %) had been served (soak world 4CqrmP8ugI31;
    /// Reliability/HeadOnSlotWayOutTests). Both pushes are measured and the shallower kept, rather than the cut-off
    /// dropped: a way out about as long as the plane's, a little off its normal, is the plane's own
    /// (RemeasurePendingContact).
    /// </summary>
    private Vector3 HeadOnWayOut(int i, double time, Vector3 primary, in TrajectoryPose pose, in PendingPlanes planes, Vector3 push)
    {
        ref readonly PendingContacts pending = ref _pending[i];
        Span<Vector3> normals = planes.Normals;
        Span<float> depths = planes.Depths;
        Span<Double3> origins = planes.Origins;
        Span<bool> others = stackalloc bool[PendingContacts.Capacity];
        for (int k = 0; k < normals.Length; k++)
        {
            if (!(planes.WayOutDepths[k] > 0f))
            {
                continue;
            }

            int c = pending[planes.Entry[k]].Surface.Index;
            float d = ColliderDistance(i, Moved(pose, push), c, time, out _, out _);
            if (!(d < -SupportReach))
            {
                continue;
            }

            Vector3 keptNormal = normals[k];
            float keptDepth = depths[k];
            Double3 keptOrigin = origins[k];
            normals[k] = planes.WayOutNormals[k];
            depths[k] = planes.WayOutDepths[k];
            origins[k] = planes.WayOutOrigins[k];
            Vector3 tried = PendingPush(i, time, primary, pose, planes);
            tried = KeepOnFeature(i, time, primary, pose, tried, planes);
            float dTried = ColliderDistance(i, Moved(pose, tried), c, time, out _, out _);
            planes.LeftOut.CopyTo(others);
            others[k] = true;
            Span<bool> skip = others[..normals.Length];
            if (float.IsFinite(dTried) && dTried > d
                && PendingDepth(tried, normals, depths, skip) <= MathF.Max(0f, PendingDepth(push, normals, depths, skip)) + ContactTolerance)
            {
                push = tried;
                continue;
            }

            normals[k] = keptNormal;
            depths[k] = keptDepth;
            origins[k] = keptOrigin;
        }

        return push;
    }

    /// <summary>Pose <paramref name="pose"/> translated by <paramref name="push"/>.</summary>
    private static TrajectoryPose Moved(in TrajectoryPose pose, Vector3 push) => new() { Center = pose.Center + push, Local = pose.Local };

    /// <summary>True when <paramref name="surface"/> is a collider (not a body) that still exists: one a pose can be measured against.</summary>
    private bool IsLiveCollider(in Surface surface) => surface.Kind == SurfaceKind.Collider && !surface.IsBody && SurfaceAlive(surface);

    /// <summary>True when <paramref name="surface"/> is a live box or hull (<see cref="IsLiveCollider"/>, no half-space): its plane can differ from the collider.</summary>
    private bool IsLiveSolid(in Surface surface) => IsLiveCollider(surface) && _colliders[surface.Index].Kind != ColliderKind.HalfSpace;

    /// <summary>
    /// Re-measures collider <paramref name="c"/> against colliding body <paramref name="i"/> at <paramref name="pose"/>:
    /// the signed distance (m), the collider's closest point, and its normal toward the body (its z dropped in a planar
    /// world, so not unit: <paramref name="length"/> is its length, above 0.5 where it is usable).
    /// </summary>
    private float ColliderPlane(int i, in TrajectoryPose pose, int c, double time, out Double3 point, out Vector3 n, out float length)
    {
        float d = ColliderDistance(i, pose, c, time, out point, out n);
        if (_deformation == DeformationMode.Planar)
        {
            n.Z = 0f;
        }

        length = n.Length();
        return d;
    }

    /// <summary>The shortest push of colliding body <paramref name="i"/> out of <paramref name="planes"/> (as below), those left out skipped.</summary>
    private Vector3 PendingPush(int i, double time, Vector3 primary, in TrajectoryPose pose, in PendingPlanes planes) =>
        PendingPush(i, time, primary, pose, planes.Normals, planes.Depths, planes.Origins, planes.LeftOut);

    /// <summary>Rounds of <see cref="KeepOnFeature"/>: each turns the push about the primary's corner or edge once more.</summary>
    private const int FeatureTurns = 4;

    /// <summary>
    /// Push <paramref name="push"/> out of colliding body <paramref name="i"/>'s pending planes, kept on the corner or edge
    /// of a static box or hull it squashes on: the push runs along the primary's contact plane, and that plane is no face
    /// (it reaches past the feature it was built at), so a push along it slides the contact point off the corner, where no
    /// collider holds the body. Where it has, the body is put back onto the feature (along the collider's own way out
    /// where the push left it) and pushed out of the pending planes again along the feature's plane there, a few rounds:
    /// the push turns about the corner, so the body stays touching it (model.md, "Decision (a push keeps the body on its
    /// corner)"). A planar ball squashing on a box's corner (n = (-0.986, 0.165)) over a gap narrower than itself, the
    /// other box's corner plane queued, was slid 0.13 m up that plane off the corner as it widened into the queued plane
    /// (soak world 5hIHB8PEAQh1; Reliability/GapLiftTests). The planes are those the last push was found for (those left
    /// out skipped).
    /// </summary>
    private Vector3 KeepOnFeature(int i, double time, Vector3 primary, in TrajectoryPose pose, Vector3 push, in PendingPlanes pendingPlanes)
    {
        ReadOnlySpan<Vector3> planes = pendingPlanes.Normals;
        ReadOnlySpan<float> planeDepths = pendingPlanes.Depths;
        ReadOnlySpan<Double3> origins = pendingPlanes.Origins;
        ReadOnlySpan<bool> skip = pendingPlanes.LeftOut;
        ref readonly Surface surface = ref _collision[i].Surface;
        if (push == Vector3.Zero || !IsLiveCollider(surface) || SurfaceIsKinematic(surface) || OnFace(surface, primary, time))
        {
            return push;
        }

        Span<float> shifted = stackalloc float[PendingContacts.Capacity];
        for (int round = 0; round < FeatureTurns; round++)
        {
            float d = ColliderPlane(i, Moved(pose, push), surface.Index, time, out _, out Vector3 n, out float length);
            if (!(d > SupportReach) || !(length > 0.5f))
            {
                // Still on the feature (or in it: the collision's own push along its normal holds it there). Put back
                // onto it, the body may have turned about it past where it clears the pending planes (the first push ran
                // along the feature's plane, the way back along the collider's own way out): the least part of the turn
                // that clears them is found instead. A cylinder turning about a diamond's vertex, pushed down its plane out
                // of a box's corner 3.4 cm deep, was put back onto the vertex 8.1 mm clear of the box (SlotCornerPlaneTests).
                return round > 0 && PendingDepth(push, planes, planeDepths, skip) < -ContactTolerance
                    ? LeastTurnOnFeature(i, time, pose, push, planes, planeDepths, skip)
                    : push;
            }

            // Back onto the feature, then out of the pending planes along its plane where the body meets it now.
            n /= length;
            push -= d * n;
            for (int k = 0; k < planes.Length; k++)
            {
                shifted[k] = planeDepths[k] - Vector3.Dot(push, planes[k]);
            }

            push += PendingPush(i, time, n, Moved(pose, push), planes, shifted[..planes.Length], origins, skip);
        }

        return push;
    }

    /// <summary>Halvings of the turn <see cref="LeastTurnOnFeature"/> searches (2^-16 of it).</summary>
    private const int FeatureTurnHalvings = 16;

    /// <summary>
    /// The least part of push <paramref name="push"/> (which keeps colliding body <paramref name="i"/> on its primary's
    /// feature and clear of its pending planes), each part put back onto the feature along the collider's way out there,
    /// that leaves the body in none of the planes: bisected (the unpushed pose is in them).
    /// </summary>
    private Vector3 LeastTurnOnFeature(int i, double time, in TrajectoryPose pose, Vector3 push, ReadOnlySpan<Vector3> planes, ReadOnlySpan<float> planeDepths, ReadOnlySpan<bool> skip)
    {
        int primary = _collision[i].Surface.Index;
        float lo = 0f, hi = 1f;
        Vector3 best = push;
        for (int h = 0; h < FeatureTurnHalvings; h++)
        {
            float mid = 0.5f * (lo + hi);
            Vector3 part = mid * push;
            float d = ColliderPlane(i, Moved(pose, part), primary, time, out _, out Vector3 n, out float length);
            if (length > 0.5f)
            {
                part -= d / length * n;
            }

            if (PendingDepth(part, planes, planeDepths, skip) > 0f)
            {
                lo = mid;
            }
            else
            {
                hi = mid;
                best = part;
            }
        }

        return best;
    }

    /// <summary>The deepest a body pushed by <paramref name="push"/> lies in the pending planes not marked <paramref name="skip"/> (m; negative when clear of all).</summary>
    private static float PendingDepth(Vector3 push, ReadOnlySpan<Vector3> planes, ReadOnlySpan<float> planeDepths, ReadOnlySpan<bool> skip)
    {
        float deepest = float.NegativeInfinity;
        for (int k = 0; k < planes.Length; k++)
        {
            if (!skip[k])
            {
                deepest = MathF.Max(deepest, planeDepths[k] - Vector3.Dot(push, planes[k]));
            }
        }

        return deepest;
    }

    /// <summary>
    /// The shortest translation of colliding body <paramref name="i"/> (at <paramref name="pose"/>) out of the pending
    /// planes it penetrates, into none it clears (those marked <paramref name="skip"/> left out): along the primary
    /// surface (normal <paramref name="primary"/>) when that can serve them all, else off it (never into a static primary
    /// it still touches); squeezed, what the static surfaces allow.
    /// </summary>
    private Vector3 PendingPush(int i, double time, Vector3 primary, in TrajectoryPose pose, ReadOnlySpan<Vector3> planes, ReadOnlySpan<float> planeDepths, ReadOnlySpan<Double3> origins, ReadOnlySpan<bool> skip)
    {
        Span<Vector3> normals = stackalloc Vector3[PendingContacts.Capacity + 1];
        Span<float> depths = stackalloc float[PendingContacts.Capacity + 1];
        Span<int> source = stackalloc int[PendingContacts.Capacity];
        Span<Vector3> tangential = stackalloc Vector3[PendingContacts.Capacity];
        Span<float> tangentialDepths = stackalloc float[PendingContacts.Capacity];
        int count = 0, tangentialCount = 0;
        float deepest = 0f;
        for (int k = 0; k < planes.Length; k++)
        {
            if (skip[k])
            {
                continue;
            }

            Vector3 n2 = planes[k];
            normals[count] = n2;
            depths[count] = planeDepths[k];
            source[count] = k;
            count++;
            deepest = MathF.Max(deepest, planeDepths[k]);
            Vector3 tangent = n2 - Vector3.Dot(n2, primary) * primary;
            // Nearly parallel planes are not served along the primary: a tangential push of penetration / |tangent| would
            // be huge (and faster than the collision's point-speed bound allows for).
            if (tangent.LengthSquared() >= 0.01f)
            {
                tangential[tangentialCount] = n2;
                tangentialDepths[tangentialCount] = planeDepths[k];
                tangentialCount++;
            }
        }

        Vector3 planeLock = _deformation == DeformationMode.Planar ? Vector3.UnitZ : Vector3.Zero;
        // No push may run more than ten times the deepest depth for each plane it serves (the primary one more where it
        // holds the body): a longer one is the way out of planes that nearly face each other or the primary, along the
        // thin wedge between them. A body squeezed between a box's face and a hull's side 0.04 degrees off facing it,
        // held by the box as its primary, was pushed 7 m down that wedge in one frame, through the floor (soak world
        // 6jUo9saI5PQ2); such planes are served as squeezed (below). A ball between two boxes' corner planes 5.6 degrees
        // off facing is lifted out along theirs, 10.4 times its depth (PendingHandOffTests). A cylinder 3.2 cm into the
        // plane of a hull's face that faced the hull face it collided with 0.11 degrees off head-on was pushed 16.8 m along
        // the slot, out of the room, for a frame (soak world donTPhQ5JoF1, 58 km out).
        float longest = 10f * count * deepest;
        // Nor may a push run farther than the body is wide along it where two planes nearly face each other and the body
        // does not fit between them here (its depths in the two add up to more than 0): the way out runs along the thin
        // wedge between them, wholly off the place the planes were measured at, where they no longer stand for their
        // colliders. A box squashed 3 m tall against a box's face, under a thin diamond overhanging that face, was pushed
        // out of the floor's plane and the diamond's underside (5.4 degrees off facing) 13.5 m along their wedge, 8.9 times
        // its depth, out of the 3.2 m room (soak world 1giud_WUa_z2); it is squeezed.
        bool squeezedPair = false;
        for (int a = 0; a < count && !squeezedPair; a++)
        {
            for (int b = a + 1; b < count; b++)
            {
                if (Vector3.Dot(normals[a], normals[b]) < FacingPlanes && depths[a] + depths[b] > 0f)
                {
                    squeezedPair = true;
                    break;
                }
            }
        }

        // Along a static primary, a push longer than the body's width there carries the body wholly off its contact point:
        // a box squashing on a turned box's corner was pushed out of a pending plane 6.1 degrees off the corner's plane by
        // 0.294 m / sin 6.1 degrees, 2.76 m along it (9.4 times the depth), off the box and into the floor (soak world
        // 8hwDUjwmF9B1); it is lifted off the primary instead. (Bounding a push along a kinematic primary so put a cylinder
        // riding a turning box 2.2 cm into that box at 0.87 s, dsnJFf95DT22: not traced; it keeps the ratio bound alone.)
        bool alongHolds = !squeezedPair && SurfaceIsKinematic(_collision[i].Surface);
        Vector3 push;
        if (tangentialCount == count
            && MinimalPush.Solve(tangential[..tangentialCount], tangentialDepths[..tangentialCount], primary, planeLock, out push)
            && push.Length() <= longest && (alongHolds || WithinWidth(i, pose, push)))
        {
            return push;
        }

        // Off the primary: a static primary is never pushed into (a kinematic one closing on the body penetrates it
        // instead), while a body carried by a kinematic primary into a wall is held by the wall. Nor does the plane of a
        // corner or an edge hold a body carried off it (along that plane, out of another pending surface): no collider is
        // there to hold it.
        bool primaryHolds = !SurfaceIsKinematic(_collision[i].Surface) && PrimaryUnder(i, time, pose);
        if (!primaryHolds && !SurfaceIsKinematic(_collision[i].Surface)
            && MinimalPush.Solve(normals[..count], depths[..count], planeLock, Vector3.Zero, out push)
            && push.Length() <= longest && (!squeezedPair || WithinWidth(i, pose, push)))
        {
            // Clear of its primary box or hull (beyond the support reach) the body is not held by the primary's plane, but
            // a push out of the pending planes that carries it back into that collider is: the collider is there (a ball
            // 1.5 mm off a box's corner, pushed out of the corner plane of the box facing it, went 23 mm into the box it
            // squashes against). Held, it is lifted out of the wedge between the two, as a body touching its primary is.
            if (!PrimaryUnder(i, time, Moved(pose, push)))
            {
                return push;
            }

            primaryHolds = true;
        }

        // A primary that holds the body is one of the planes served: the way out of it and a pending plane the body is in
        // that nearly faces it runs along the thin wedge between the two. Farther than the body's width along it plus the largest
        // queued collider's diameter, that push carries the body wholly past each of those colliders (a shorter one along
        // it would clear them), where the plane no longer stands for its collider. A cylinder squashing on a hull's
        // face, 0.34 m in the plane of a 0.2 m box's edge 7.5 degrees off facing that face, was pushed 2.6 m up that
        // wedge for two frames, to and fro. (A box under a long diamond's tip 12.5 degrees off facing its primary is
        // pushed 3.5 times its width along it, and clear: 1YYFb8hT2FS2.)
        bool squeezedOnPrimary = false;
        if (primaryHolds)
        {
            for (int k = 0; k < count && !squeezedOnPrimary; k++)
            {
                squeezedOnPrimary = Vector3.Dot(normals[k], primary) < FacingPlanes && depths[k] > 0f;
            }

            normals[count] = primary;
            depths[count] = 0f;
        }

        if (MinimalPush.Solve(normals[..(count + (primaryHolds ? 1 : 0))], depths[..(count + (primaryHolds ? 1 : 0))], planeLock, Vector3.Zero, out push)
            && push.Length() <= (primaryHolds ? longest + 10f * deepest : longest) && (!squeezedPair || WithinWidth(i, pose, push))
            && (!squeezedOnPrimary || WithinQueuedReach(i, pose, push)))
        {
            return push;
        }

        // Squeezed between facing surfaces (the body does not fit): the static ones hold, pending surfaces first in queue
        // order, and what cannot be served is left penetrating.
        push = Vector3.Zero;
        for (int j = 0; j < count; j++)
        {
            Vector3 n2 = normals[j];
            Vector3 support = ShapeSupport.SupportWorld(_shape[i], pose.Local, -n2);
            // Served one after the other, each takes back at most the overlap the pose itself has with it: a push out of
            // one may carry the body into another (a plane it was clear of, or deeper into one), and chasing that overlap
            // undid the earlier pushes, the last one served winning. A planar sphere squashed 10 m wide on a hull's face in
            // a 6 m room, in the left wall and the floor, was pushed up out of the floor into a second hull's plane it had
            // been clear of, and back out of that down past the wall: its centre 2.7 m outside the room (soak world
            // 2_w47PcjFP61).
            float penetration = MathF.Min(
                -((float)Double3.Dot(pose.Center - origins[source[j]], n2) + Vector3.Dot(push, n2) + Vector3.Dot(support, n2)),
                depths[j]);
            if (penetration <= 0f || (primaryHolds && Vector3.Dot(n2, primary) < -0.99f))
            {
                continue;
            }

            Vector3 step = penetration * (n2 - MathF.Min(0f, Vector3.Dot(n2, primary)) * primary);
            // Nor does a step carry the body back into a plane served before it, past the overlap it has with that plane
            // now: a body squeezed between the left wall (its primary) and a floor wedge's upright face, the wedge queued
            // as the plane of its way out through its bottom corner (n = (-0.29, -0.96), 0.25 m deep), was pushed 0.23 m
            // down out of it, through the floor's plane served just before: its centre left the room (soak world
            // 0d8Y9rJAXNo1, 8 km down; Reliability/SqueezedServeTests). Only earlier planes bound a step: bounded by a
            // later one too, a box squashed wider than its 3.8 m room was carried 2 m into the right wall (2oj7jDO2dx-1).
            for (int m = 0; m < j; m++)
            {
                float before = MathF.Max(0f, SqueezedDepth(i, pose, normals[m], origins[source[m]], push));
                float excess = SqueezedDepth(i, pose, normals[m], origins[source[m]], push + step) - before;
                if (excess > 0f)
                {
                    step += excess * normals[m];
                }
            }

            if (_deformation == DeformationMode.Planar)
            {
                step.Z = 0f;
            }

            push += step;
        }

        // Two facing pending planes the body cannot fit between (its depths in the two add up to more than 0: it is wider
        // than the room between them) share the overlap equally, so the centre lies midway between them, inside the room.
        // Served one after the other, the last one won: a box squashed to 7.8 m wide in a 3.8 m room was pushed wholly out
        // of the far wall and its centre carried 4 mm past the near wall's plane (and, squashed against a wall, 7 cm past
        // the ceiling's): out of the room.
        for (int a = 0; a < count; a++)
        {
            for (int b = a + 1; b < count; b++)
            {
                Vector3 na = normals[a];
                Vector3 nb = normals[b];
                if (!(Vector3.Dot(na, nb) < FacingPlanes))
                {
                    continue;
                }

                float pa = SqueezedDepth(i, pose, na, origins[source[a]], push);
                float pb = SqueezedDepth(i, pose, nb, origins[source[b]], push);
                if (!(pa + pb > 0f))
                {
                    // It fits between them (the one served last is touched, not entered).
                    continue;
                }

                // Along the pair's mean normal (na and -nb): a shift by d changes the two depths by -d and +d.
                Vector3 axis = Vector3.Normalize(na - nb);
                Vector3 step = 0.5f * (pa - pb) * axis;
                if (primaryHolds)
                {
                    // Never into a primary that holds the body (as the pushes above).
                    step -= MathF.Min(0f, Vector3.Dot(step, primary)) * primary;
                }

                if (_deformation == DeformationMode.Planar)
                {
                    step.Z = 0f;
                }

                push += step;
            }
        }

        return push;
    }

    /// <summary>
    /// True when <paramref name="push"/> is no longer than colliding body <paramref name="i"/>'s own width along it (at
    /// <paramref name="pose"/>): a longer one carries the body wholly off the place its pending planes were measured at,
    /// where they no longer stand for their colliders.
    /// </summary>
    private bool WithinWidth(int i, in TrajectoryPose pose, Vector3 push)
    {
        float length = push.Length();
        if (!(length > 0f))
        {
            return true;
        }

        Vector3 u = push / length;
        float width = Vector3.Dot(ShapeSupport.SupportWorld(_shape[i], pose.Local, u) - ShapeSupport.SupportWorld(_shape[i], pose.Local, -u), u);
        return length <= width;
    }

    /// <summary>
    /// True when <paramref name="push"/> is no longer than colliding body <paramref name="i"/>'s width along it (at
    /// <paramref name="pose"/>) plus the diameter of the largest collider it has queued: a longer one carries it wholly
    /// past every queued collider.
    /// </summary>
    private bool WithinQueuedReach(int i, in TrajectoryPose pose, Vector3 push)
    {
        float length = push.Length();
        if (!(length > 0f))
        {
            return true;
        }

        ref readonly PendingContacts pending = ref _pending[i];
        float reach = 0f;
        for (int q = 0; q < pending.Count; q++)
        {
            Surface surface = pending[q].Surface;
            if (surface.Kind != SurfaceKind.Collider || surface.IsBody)
            {
                continue;
            }

            ref readonly ColliderState collider = ref _colliders[surface.Index];
            if (collider.Kind == ColliderKind.HalfSpace)
            {
                // A half-space reaches everywhere along its plane.
                return true;
            }

            reach = MathF.Max(reach, 2f * collider.BoundingRadius);
        }

        Vector3 u = push / length;
        float width = Vector3.Dot(ShapeSupport.SupportWorld(_shape[i], pose.Local, u) - ShapeSupport.SupportWorld(_shape[i], pose.Local, -u), u);
        return length <= width + reach;
    }

    /// <summary>How far colliding body <paramref name="i"/> at <paramref name="pose"/>, moved by <paramref name="push"/>, lies inside the plane through <paramref name="origin"/> with normal <paramref name="n"/> (m; negative when clear).</summary>
    private float SqueezedDepth(int i, in TrajectoryPose pose, Vector3 n, Double3 origin, Vector3 push)
    {
        Vector3 support = ShapeSupport.SupportWorld(_shape[i], pose.Local, -n);
        return -((float)Double3.Dot(pose.Center - origin, n) + Vector3.Dot(push, n) + Vector3.Dot(support, n));
    }

    /// <summary>
    /// True when colliding body <paramref name="i"/> at <paramref name="pose"/> still touches its primary collider (within
    /// the support reach); always for a half-space, a body or a frame, which are their own planes.
    /// </summary>
    private bool PrimaryUnder(int i, double time, in TrajectoryPose pose)
    {
        ref readonly Surface surface = ref _collision[i].Surface;
        if (!IsLiveSolid(surface))
        {
            return true;
        }

        float d = ColliderDistance(i, pose, surface.Index, time, out _, out _);
        return !(d > SupportReach);
    }

    /// <summary>
    /// A pending contact is kept as the plane its box or hull presented when it was queued, and the plane stands for the
    /// collider only about the feature it was queued on. Measured here for every pending plane the body penetrates: where
    /// the body is clear of the collider (the squash has carried it past a face's end, or off a corner), the collider
    /// itself replaces the plane: its own normal and depth, through its closest point. Inside the collider the plane
    /// stands, except where it faces the primary (<paramref name="slot"/>: the push out of it, along the primary, runs
    /// metres) or is none of the collider's faces (<paramref name="stale"/>: a corner's, an edge's, or the way out of a tip
    /// the body was queued inside): there a clearly shorter way out of the collider that does not lead back through its
    /// far side replaces it; with <paramref name="faceWayOut"/> (facing the primary head-on, or a plane that is no face),
    /// so does any way out through one of its faces on the plane's side. A face the body still meets keeps its exact plane.
    /// A slot plane the push along the primary (normal <paramref name="primary"/>) serves keeps standing unless the way out
    /// is served along the primary by a shorter push, the same way for a face's plane, either way for one that is none of its faces.
    /// A plane facing the primary head-on that stands inside the collider gives the collider's way out as
    /// <paramref name="wayOutNormal"/>, <paramref name="wayOutDepth"/> (0 where there is none) and
    /// <paramref name="wayOutOrigin"/> where the push along the primary serves it (<see cref="HeadOnWayOut"/>).
    /// </summary>
    private void RemeasurePendingContact(int i, in Surface surface, double time, in TrajectoryPose pose, Vector3 primary, bool slot, bool stale, bool faceWayOut, ref Vector3 normal, ref float penetration, ref Double3 origin, out Vector3 wayOutNormal, out float wayOutDepth, out Double3 wayOutOrigin)
    {
        wayOutNormal = Vector3.Zero;
        wayOutDepth = 0f;
        wayOutOrigin = default;
        if (!IsLiveSolid(surface))
        {
            return;
        }

        float d = ColliderPlane(i, pose, surface.Index, time, out Double3 point, out Vector3 n, out float length);
        if (!float.IsFinite(d) || !(length > 0.5f))
        {
            return;
        }

        Vector3 unit = n / length;
        float cos = Vector3.Dot(unit, normal);
        // The same face (kept exact): the plane stands. Inside the collider, a way out under 90 % of the plane's depth and
        // not back through the far side replaces it (more than 120 degrees from the plane's normal for a slot, more than 90
        // for a plane that is no face, whose normal may lie anywhere between the faces it stands for: deep in a thin wall the
        // shortest way out may lead through the far side, where the plane it was queued with is the way back). A way out
        // about as long as the plane's, along a normal a little off it, is the plane's own: taken, it carried a cylinder
        // squashing on a hull, with a box added onto it queued head-on, 1.06 m through the floor (soak world 4Fcc85smWAK1).
        if (cos >= 0.9999f)
        {
            return;
        }

        // Nor does a way out facing the primary head-on replace a plane that is none of the collider's faces and stands
        // square to the primary: no push serves it (the primary holds the body), where the push along the primary serves
        // the plane. A cylinder squashing on a hull's vertex grew into the narrowing slot between that hull and a second
        // one whose vertex was queued: the second hull's top face replaced the vertex's plane, facing the first hull, and
        // the pushes left it 0.24 m in a box beyond (soak world 0H_rSvHXwx_2).
        if (stale && d < 0f && Vector3.Dot(unit, primary) < FacingPlanes && MathF.Abs(Vector3.Dot(normal, primary)) < UprightOnPrimary)
        {
            return;
        }

        if (d < 0f && !(slot && cos > -0.5f && -d < 0.9f * penetration) && !(stale && cos > 0f && -d < 0.9f * penetration) && !(faceWayOut && cos > 0f && IsFaceNormal(surface.Index, unit, time)))
        {
            // A plane facing the primary head-on (faceWayOut, not stale) stands, but the push out of it is nil where the
            // primary is static: the way out, where the push along the primary serves it (at least 30 degrees off the
            // primary's normal: no more than twice its depth along the primary), is kept beside it, and the push it
            // gives is measured against the plane's (HeadOnWayOut).
            float alongOut = (unit - Vector3.Dot(unit, primary) * primary).Length();
            if (faceWayOut && !stale && cos > -0.5f && alongOut >= 0.5f)
            {
                wayOutNormal = unit;
                wayOutDepth = -d;
                wayOutOrigin = point;
            }

            return;
        }

        if (slot && d < 0f)
        {
            // A plane facing the primary that the push along the primary serves (a wedge between two colliders the body is
            // lifted out of) is replaced by the collider's way out only where that push is the same way and shorter. The way
            // out of the collider is measured on the pose before the pushes, which the turn about the contact point swings
            // down into the gap between the two; served along the primary, that way out ran the other way, down through a
            // gap narrower than the body (0.95 m in a frame), or nearly head-on into the primary, 2.9 m up through the
            // ceiling (soak world 5hIHB8PEAQh1). A plane that is none of the collider's faces (stale: a corner's or an
            // edge's) is replaced by a shorter way out whichever way that is pushed: it leans toward one of the faces it
            // joins, and a body carried past the corner leaves through another, the other way along the primary. A cylinder turning upright on a
            // hull's vertex, a box's bottom corner queued (plane (-0.993, 0.116)), was carried down past that corner 3.4 cm
            // into the box: its way out, (-0.40, -0.92), is 3.7 cm down along the primary, and the corner's plane, read
            // 0.19 m deep, stood and pushed it 1.6 m up, or, that push refused, left it in the box (soak world 5K1s54jUPod1).
            Vector3 along = normal - Vector3.Dot(normal, primary) * primary;
            Vector3 alongOut = unit - Vector3.Dot(unit, primary) * primary;
            float sine = along.Length(), sineOut = alongOut.Length();
            if (sine >= 0.1f && !(sineOut >= 0.1f && (stale || Vector3.Dot(along, alongOut) > 0f) && -d * sine < penetration * sineOut))
            {
                return;
            }
        }

        normal = unit;
        penetration = -d;
        origin = point;
    }

    /// <summary>
    /// True when colliding body <paramref name="i"/> at <paramref name="pose"/> meets box or hull
    /// <paramref name="surface"/>, whose face's plane (unit <paramref name="normal"/>) was queued, elsewhere than on that
    /// face: its closest point is past the face's end (over a low wedge's top, beside its upright face).
    /// </summary>
    private bool PastFace(int i, in Surface surface, double time, in TrajectoryPose pose, Vector3 normal)
    {
        if (!IsLiveSolid(surface))
        {
            return false;
        }

        float d = ColliderPlane(i, pose, surface.Index, time, out _, out Vector3 n, out float length);
        return float.IsFinite(d) && length > 0.5f && Vector3.Dot(n, normal) < 0.9999f * length;
    }

    /// <summary>True when unit <paramref name="normal"/> (world) is, to 1e-4, the outward normal of a face of box or hull <paramref name="c"/> as it is at <paramref name="time"/>.</summary>
    private bool IsFaceNormal(int c, Vector3 normal, double time)
    {
        ColliderPoseAt(c, time, out _, out Quaternion orientation);
        Vector3 local = Vector3.Transform(normal, Quaternion.Conjugate(orientation));
        ref readonly Shapes.ShapeDef shape = ref _colliderShape[c];
        if (shape.Kind == Shapes.ShapeKind.Box)
        {
            return MathF.Max(MathF.Abs(local.X), MathF.Max(MathF.Abs(local.Y), MathF.Abs(local.Z))) >= 0.9999f;
        }

        if (shape.Hull is { } hull)
        {
            foreach (Plane face in hull.FacePlanes)
            {
                if (Vector3.Dot(face.Normal, local) >= 0.9999f)
                {
                    return true;
                }
            }
        }

        return false;
    }

    /// <summary>A colliding body's pose over local time, as the collision mode sets it: what other colliders see while it squashes.</summary>
    private struct CollisionTrajectory : IBodyTrajectory
    {
        public CartoonWorld World;
        public int Body;

        /// <summary>World time at local time 0.</summary>
        public double Start;

        /// <summary>The collision's local time at local time 0 (s since impact).</summary>
        public float Age;

        public CollisionInterpolation Interpolation;
        public float TurnMid;
        public float Duration;
        public float SquashAngle;
        public float StretchAngle;

        /// <summary>Distance of the centre from the pivot at impact, and the bounding radius (m).</summary>
        public float Arm;
        public float Radius;
        public float MaxScale;
        public DeformationMode Deformation;
        public int Pending;

        /// <summary>Upper bound on the speed of the surface's points the body can touch (m/s).</summary>
        public float SurfaceSpeed;

        public float ReachRadius;

        /// <summary>The contact normal (surface frame), the touching material point's distance from the centre (m), and whether the collision turns.</summary>
        public Vector3 Normal;
        public float ContactArm;
        public bool Straight;

        /// <summary>
        /// How far a point moves per unit of the pose's rate of change (turn x largest scale + change of scale) with no
        /// pending push (m): sqrt(|l|² + R²) + R for the touching point l (stuck) and the bounding radius R, 2 R for a
        /// straight collision (no stick).
        /// </summary>
        public float PointArm;

        /// <summary>
        /// True when the surface's frame cannot turn and moves, if at all, at the constant <see cref="FrameVelocity"/> (a
        /// static collider, or another body's contact frame) and no pending push acts: <see cref="ApproachAlong"/> holds.
        /// </summary>
        public bool Directional;
        public Vector3 FrameVelocity;

        public readonly float Reach => ReachRadius;

        public readonly double JumpTime => double.PositiveInfinity;

        public readonly void PoseAt(double tau, out TrajectoryPose pose) => World.CollisionPose(Body, Start + tau, out pose, out _, out _);

        /// <summary>The step over which <see cref="CenterVelocity(double)"/> differences the pose (s).</summary>
        public const double VelocityStep = 1e-4;

        public readonly Vector3 CenterVelocity(double tau)
        {
            PoseAt(tau, out TrajectoryPose a);
            PoseAt(tau + VelocityStep, out TrajectoryPose b);
            return CenterVelocity(tau, a, b);
        }

        public readonly Vector3 CenterVelocity(double tau, in TrajectoryPose at, in TrajectoryPose after) => ((after.Center - at.Center) * (1.0 / VelocityStep)).ToVector3();

        public readonly Vector3 ShapeShiftVelocity(double tau, in TrajectoryPose at, in TrajectoryPose after) => Vector3.Zero;

        public readonly float MaxApproach(Vector3 n, double t0, double t1) => MaxDisplacement(t0, t1);

        /// <summary>
        /// A bound from how far the collision's parameters actually move over the interval (not their fastest rates):
        /// the turn is linear in time and the stretch monotone within each half, so both changes are exact. A point
        /// x = c + R S u moves by the turn times its distance from the pivot plus the shape's own turn, and by the change of
        /// its largest scale; the stick and push corrections add at most twice that, each pending push at most ten times.
        /// The time-of-impact search steps with this one; <see cref="SweptDisplacement(double, double)"/> is tighter.
        /// </summary>
        public readonly float MaxDisplacement(double t0, double t1)
        {
            Motion(t0, t1, out float turn, out float change);
            return Displacement(turn, change, t0, t1);
        }

        /// <summary>
        /// <see cref="MaxDisplacement(double, double)"/> and <see cref="DirectionalMotion"/> over one interval from one
        /// evaluation of the collision's parameters (the stretch's sines or cosines).
        /// </summary>
        public readonly float MaxDisplacement(double t0, double t1, out float shape, out float contact)
        {
            Motion(t0, t1, out float turn, out float change);
            MotionParts(turn, change, out shape, out contact);
            return Displacement(turn, change, t0, t1);
        }

        /// <summary>As above, with <see cref="SweptDisplacement(double, double)"/> over the same interval (<paramref name="swept"/>).</summary>
        public readonly float MaxDisplacement(double t0, double t1, out float shape, out float contact, out float swept)
        {
            Motion(t0, t1, out float turn, out float change);
            MotionParts(turn, change, out shape, out contact);
            swept = Swept(turn, change, t0, t1);
            return Displacement(turn, change, t0, t1);
        }

        /// <summary>
        /// How far any point of the body may move between local times t0 and t1 (m), from the pose's own form: with no
        /// pending push no more than <see cref="MaxDisplacement(double, double)"/>, and a third to a half less. The culls
        /// and proofs that stand for a search use it; the search itself steps with the looser bound, so the searches
        /// that are still made step where they did.
        /// </summary>
        public readonly float SweptDisplacement(double t0, double t1)
        {
            Motion(t0, t1, out float turn, out float change);
            return Swept(turn, change, t0, t1);
        }

        private readonly float Displacement(float turn, float change, double t0, double t1)
        {
            float shape = turn * Radius * MaxScale + Radius * change;
            // Holding the centre level (LevelDirection) only removes a part of the centre's motion: the bound holds.
            float bound = turn * Arm + 3f * shape;
            return bound * (1f + 10f * Pending) * 1.001f + SurfaceSpeed * (float)(t1 - t0) * 1.0001f + 1e-7f;
        }

        private readonly float Swept(float turn, float change, double t0, double t1)
        {
            if (Pending > 0)
            {
                return Displacement(turn, change, t0, t1);
            }

            // No pending push: the pose is that of ApproachAlong, x = c + A u with c = -P A l - h n (+ const) in the
            // surface's frame, so a point moves by |P ΔA l + Δh n| + |ΔA u|. The first two are at right angles,
            // |ΔA l| <= rate |l|, |Δh| <= rate R (h is a minimum over the points) and |ΔA u| <= rate R, with rate = turn x
            // largest scale + change of scale: rate (sqrt(|l|² + R²) + R) (PointArm). The turned centre offset drops
            // out; a straight bounce (no stick) moves by at most 2 rate R. Holding the centre level and the planar
            // world's z only remove a part of the centre's motion. The frame's own motion is the surface's speed.
            return (turn * MaxScale + change) * PointArm * 1.001f + SurfaceSpeed * (float)(t1 - t0) * 1.0001f + 1e-7f;
        }

        /// <summary>How far the turn runs (rad) and the largest change of any axis' scale between local times t0 and t1.</summary>
        private readonly void Motion(double t0, double t1, out float turn, out float change)
        {
            float a = Math.Clamp(Age + (float)t0, 0f, Duration);
            float b = Math.Clamp(Age + (float)t1, 0f, Duration);
            turn = SquashAngle * MathF.Abs(Fraction(b, 0f, TurnMid) - Fraction(a, 0f, TurnMid)) +
                   StretchAngle * MathF.Abs(Fraction(b, TurnMid, Duration) - Fraction(a, TurnMid, Duration));
            float mid = Interpolation.TimeMid;
            change = ScaleChange(a, MathF.Min(b, MathF.Max(a, mid))) + ScaleChange(MathF.Max(a, MathF.Min(b, mid)), b);
        }

        /// <summary>
        /// The parts of <see cref="ApproachAlong"/> that do not depend on the direction, between
        /// local times t0 and t1: how far any point moves about the centre (<paramref name="shape"/>: the turn times the
        /// largest scale plus the change of scale, times the bounding radius) and how far the touching material point does
        /// (<paramref name="contact"/>: the same times its own distance from the centre).
        /// </summary>
        public readonly void DirectionalMotion(double t0, double t1, out float shape, out float contact)
        {
            Motion(t0, t1, out float turn, out float change);
            MotionParts(turn, change, out shape, out contact);
        }

        private readonly void MotionParts(float turn, float change, out float shape, out float contact)
        {
            float rate = turn * MaxScale + change;
            shape = rate * Radius;
            contact = Straight ? 0f : rate * ContactArm;
        }

        /// <summary>
        /// A bound on how far the body's lowest extent along unit <paramref name="m"/> (min over its points of m·x) can
        /// decrease over the interval (<paramref name="dt"/> long) whose <see cref="DirectionalMotion"/> gave <paramref name="shape"/>
        /// and <paramref name="contact"/>; only where <see cref="Directional"/> holds. In the surface's frame, with no
        /// pending push the pose is x = c + A u (A = R S) with the centre c = -P A l - h n + const: the stick keeps the
        /// touching point l on the contact point along the surface (P projects onto the surface's plane) and the push
        /// puts the lowest point h = min n·A u on the plane, so the turned centre offset drops out. Holding the centre
        /// level and the planar world's z only project c further (the same bound with m's plane part). So the extent
        /// m·c + min m·A u changes by at most |P m| |ΔA l| + |m·n| |Δh| + max |m·ΔA u|, and |ΔA v| &lt;= (turn x largest
        /// scale + change of scale) |v|: a straight bounce (no turn, no stick) moves only by its change of shape.
        /// </summary>
        public readonly float ApproachAlong(Vector3 m, float shape, float contact, float dt)
        {
            // The frame carries the whole pose along its velocity: the extent drops by its speed against m.
            float carried = MathF.Max(0f, -Vector3.Dot(m, FrameVelocity)) * dt * 1.0001f;
            if (Deformation == DeformationMode.Planar)
            {
                m.Z = 0f;
            }

            float along = MathF.Abs(Vector3.Dot(m, Normal));
            float across = MathF.Sqrt(MathF.Max(0f, m.LengthSquared() - along * along));
            return (shape * (1f + along) + contact * across) * 1.001f + carried + 1e-7f;
        }

        // As the pose has it: a turn with no time to run is applied whole from the start.
        private static float Fraction(float t, float from, float to) => to > from ? Math.Clamp((t - from) / (to - from), 0f, 1f) : 1f;

        /// <summary>The largest change of any axis' scale between local times a and b of one monotone half.</summary>
        private readonly float ScaleChange(float a, float b)
        {
            if (!(b > a))
            {
                return 0f;
            }

            if (Interpolation.HoldRate > 0f)
            {
                // A rising hold (a squash giving way as its room narrows) against the squash half falling: their larger
                // is no longer monotone, but it strays from its value at a by no more than either does, each monotone.
                return ChangeOf(Interpolation.Unheld(a), Interpolation.Unheld(b)) + ChangeOf(Interpolation.HoldAt(a), Interpolation.HoldAt(b));
            }

            // (A constant hold keeps each half monotone.)
            return ChangeOf(Interpolation.StretchAt(a), Interpolation.StretchAt(b));
        }

        private readonly float ChangeOf(float sa, float sb)
        {
            float lateral = MathF.Abs(Stretch.MaxLateral(sa, Deformation) - Stretch.MaxLateral(sb, Deformation));
            return MathF.Max(MathF.Abs(sa - sb), lateral);
        }
    }

    /// <summary>Largest scale any axis takes over collision interpolation <paramref name="k"/> (its stretches, and the lateral bound of its deepest squash).</summary>
    private float InterpolationMaxScale(in CollisionInterpolation k)
    {
        float low = MathF.Max(MathF.Min(k.StretchMid, MathF.Min(k.StretchIn, k.StretchOut)), CartoonStyle.MinSquashLimit);
        return MathF.Max(MathF.Max(k.StretchIn, k.StretchOut), Stretch.MaxLateral(low, _deformation));
    }

    /// <summary>Body <paramref name="i"/>'s collision trajectory from world time <paramref name="start"/>.</summary>
    private CollisionTrajectory MakeCollisionTrajectory(int i, double start)
    {
        ref readonly CollisionState c = ref _collision[i];
        ref readonly CollisionInterpolation k = ref c.Interpolation;
        float radius = _body[i].BoundingRadius;
        float maxScale = InterpolationMaxScale(k);
        // A running collision keeps the stretches it started with (SetStyle): after a style change its squash may reach
        // past the new style's widest scale, so the reach bounds both (else a wall beside the squash is skipped unsearched).
        float reach = radius * MathF.Max(_body[i].MaxScale(_deformation), maxScale);
        return new CollisionTrajectory
        {
            World = this,
            Body = i,
            Start = start,
            Age = (float)(start - c.StartTime),
            Interpolation = k,
            TurnMid = c.TurnMid,
            Duration = c.Duration,
            SquashAngle = MathF.Abs(c.SquashTurnAngle),
            StretchAngle = MathF.Abs(c.StretchTurnAngle),
            Arm = c.CenterOffset.Length(),
            Radius = radius,
            MaxScale = maxScale,
            Deformation = _deformation,
            Pending = _pending[i].Count,
            SurfaceSpeed = SurfaceSpeedBound(c.Surface, c.CenterOffset.Length() + reach),
            ReachRadius = reach,
            Normal = c.Normal,
            ContactArm = c.LocalContact.Length(),
            Straight = c.Straight,
            PointArm = (c.Straight ? radius : MathF.Sqrt(c.LocalContact.LengthSquared() + radius * radius)) + radius,
            // A static collider's frame is fixed at its anchor, a contact frame moves without turning (SurfaceFrameAt); a
            // kinematic collider or a supporting body may turn.
            // (A centre held under its reach is projected along gravity, not along the normal: no directional bound.)
            Directional = _pending[i].Count == 0 && !c.HoldsUnderReach && ((c.Surface.Kind == SurfaceKind.Collider && !c.Surface.IsBody && !_colliders[c.Surface.Index].IsKinematic)
                || (c.Surface.Kind == SurfaceKind.Frame && c.Surface.FrameRotation == Quaternion.Identity && c.Surface.FrameAcceleration == Vector3.Zero)),
            FrameVelocity = c.Surface.Kind == SurfaceKind.Frame ? c.Surface.FrameVelocity : Vector3.Zero,
        };
    }

    /// <summary>Colliding body <paramref name="body"/>'s lowest extent along unit <paramref name="m"/> (min over its points of m·x) in its collision pose at world <paramref name="time"/> (tests).</summary>
    internal double CollisionExtentAlong(BodyId body, Vector3 m, double time)
    {
        int i = Resolve(body, nameof(body));
        CollisionPose(i, time, out TrajectoryPose pose, out _, out _);
        Vector3 deepest = ShapeSupport.SupportWorld(_shape[i], pose.Local, -m);
        return Double3.Dot(pose.Center, m) + Vector3.Dot(deepest, m);
    }

    /// <summary>
    /// <see cref="CollisionTrajectory.ApproachAlong"/> for colliding body <paramref name="body"/>
    /// between world times <paramref name="t0"/> and <paramref name="t1"/>, or NaN where it does not hold (the surface's
    /// frame may move, or a pending push acts) (tests).
    /// </summary>
    internal float CollisionApproachBound(BodyId body, Vector3 m, double t0, double t1)
    {
        int i = Resolve(body, nameof(body));
        CollisionTrajectory trajectory = MakeCollisionTrajectory(i, t0);
        if (!trajectory.Directional)
        {
            return float.NaN;
        }

        trajectory.DirectionalMotion(0.0, t1 - t0, out float shape, out float contact);
        return trajectory.ApproachAlong(m, shape, contact, (float)(t1 - t0));
    }

    /// <summary>
    /// <see cref="CollisionTrajectory.SweptDisplacement(double, double)"/> for colliding body <paramref name="body"/> between
    /// world times <paramref name="t0"/> and <paramref name="t1"/>: how far any of its points may move (tests).
    /// </summary>
    internal float CollisionDisplacementBound(BodyId body, double t0, double t1) =>
        MakeCollisionTrajectory(Resolve(body, nameof(body)), t0).SweptDisplacement(0.0, t1 - t0);

    /// <summary>Where body-local point <paramref name="local"/> of colliding body <paramref name="body"/> lies in its collision pose at world <paramref name="time"/> (tests).</summary>
    internal Double3 CollisionPointAt(BodyId body, Vector3 local, double time)
    {
        CollisionPose(Resolve(body, nameof(body)), time, out TrajectoryPose pose, out _, out _);
        return pose.Center + pose.Local.Transform(local);
    }

    /// <summary>World time body <paramref name="body"/>'s running collision ends (tests).</summary>
    internal double CollisionEndTime(BodyId body) => _collision[Resolve(body, nameof(body))].EndTime;

    /// <summary>The whole angle a colliding body's collision turns it through (its squash half's and stretch half's, rad; for tests).</summary>
    internal float CollisionTurnAngle(BodyId body)
    {
        ref readonly CollisionState c = ref _collision[Resolve(body, nameof(body))];
        return MathF.Abs(c.SquashTurnAngle) + MathF.Abs(c.StretchTurnAngle);
    }

    /// <summary>World position of the body's material point that touched at the start of its running collision (tests).</summary>
    internal Vector3 ContactMaterialPoint(BodyId body)
    {
        int i = Resolve(body, nameof(body));
        return (CenterOf(i) + LocalPoseOf(i).Transform(_collision[i].LocalContact)).ToVector3();
    }
}
