using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The collision mode (paper §3.4): where an impact found by detection enters it (<see cref="BeginCollision"/>: the one
/// place, computing the interpolation once) and where it hands back (<see cref="EndCollision"/>: take-off, rest, slide,
/// or the next pending contact).
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// Normal speed (m/s) below which a bounce off a supporting surface is never attempted, whatever the style: the
    /// numerical floor that ends micro-bounces even for <see cref="CartoonStyle.NeverRest"/>.
    /// </summary>
    internal const float MinBounceSpeed = 1e-3f;

    /// <summary>A bounce that would rise less than this fraction of the body's extent l is not visible: the body settles (rests or slides).</summary>
    internal const float VisibleBounceFraction = 0.01f;

    /// <summary>...and never less than this height (m).</summary>
    internal const float MinVisibleBounceHeight = 1e-3f;

    /// <summary>Tangential speed (m/s) from which a settling contact slides instead of resting, and under which a slide stops.</summary>
    internal const float SlideSpeed = 0.01f;

    /// <summary>A tangential speed under this fraction of the approach speed is the normal's round-off, not motion along the surface.</summary>
    private const float RoundOffTangent = 1e-6f;

    /// <summary>A rebuilt collision's rise beyond the planned one that is round-off, not a rise to pay (m).</summary>
    private const float RebuiltRiseRoundOff = 1e-6f;

    /// <summary>A settling contact whose normal speed is under this fraction of its tangential speed is a grazing touch: it slides at once.</summary>
    private const float GrazingSlope = 0.03f;

    /// <summary>A pending surface within this distance (m) when the primary collision ends still counts as touching.</summary>
    private const float PendingTouchDistance = 1e-3f;

    /// <summary>
    /// A moving wall or ceiling that pushes a body sends it off at least this much faster than itself along the normal
    /// (m/s): otherwise a body it pushes along a floor, slowed by friction, is touched again at once, for ever.
    /// </summary>
    internal const float MinPushSpeed = 0.05f;

    /// <summary>The lowest bounce that counts as visible for body <paramref name="i"/> (m).</summary>
    private float VisibleBounceHeight(int i) => MathF.Max(MinVisibleBounceHeight, VisibleBounceFraction * _body[i].Extent);

    /// <summary>Speed of a just-visible bounce under this world's gravity: the slowest timing a settling contact is given (m/s).</summary>
    private float VisibleBounceSpeed(int i)
    {
        float g = _gravity.Length();
        return g > 0f ? MathF.Sqrt(2f * g * VisibleBounceHeight(i)) : 0.1f;
    }

    /// <summary>
    /// Decides what a contact does: bounce (<c>v_out = v_t - r v_n</c>), or settle on a surface that gravity presses the
    /// body onto when the approach is slower than the rest speed or the bounce would not be visible: slide when it keeps
    /// a tangential speed or the slope is steeper than friction holds, rest otherwise. Walls and ceilings never hold a
    /// body: it bounces off them however slowly (and falls).
    /// </summary>
    private CollisionOutcome ClassifyContact(int i, Vector3 relative, Vector3 n, bool pushing, out Vector3 velocityOut)
    {
        ref readonly CartoonStyle style = ref _body[i].Style;
        float vn = Vector3.Dot(relative, n);
        Vector3 vt = relative - vn * n;
        if (vt.LengthSquared() <= RoundOffTangent * RoundOffTangent * relative.LengthSquared())
        {
            // A head-on approach leaves round-off along the surface (1e-7 of the speed: the normal's float error). Kept,
            // the bounce floor's 1 mm/s turned it into a direction: a 5 m/s head-on hit left 2e-4 rad off the normal,
            // a turning collision at one step length and a straight one at another, whose poses differ (a turning one
            // keeps its touching point, a straight one widens about its axis): 1.2 cm apart (steady soak eVq-CC0ziOw2).
            vt = Vector3.Zero;
        }

        // A contact made while already leaving (the shape turned into the surface) keeps its normal speed.
        float outNormal = vn < 0f ? -style.Restitution * vn : vn;
        velocityOut = vt + outNormal * n;
        float gn = Vector3.Dot(_gravity, n);
        if (!(gn < 0f))
        {
            // A wall pushing the body: it leaves a little faster than the wall, so it leads it between touches. Any wall
            // is left at least at the bounce floor: a body that only touched it (its stretch growing into it as it falls
            // alongside) must move off, or it would touch again at the same instant.
            float least = pushing ? MinPushSpeed : MinBounceSpeed;
            if (outNormal < least)
            {
                outNormal = least;
                velocityOut = vt + outNormal * n;
            }

            return CollisionOutcome.TakeOff;
        }

        float press = -gn;
        if (style.NeverRest)
        {
            if (outNormal >= MinBounceSpeed)
            {
                return CollisionOutcome.TakeOff;
            }
        }
        else
        {
            bool slow = -vn < style.RestSpeed;
            bool visible = outNormal * outNormal >= 2f * press * VisibleBounceHeight(i);
            if (!slow && visible && outNormal >= MinBounceSpeed)
            {
                return CollisionOutcome.TakeOff;
            }
        }

        if (vt.Length() >= SlideSpeed || !FrictionHolds(i, n))
        {
            velocityOut = vt;
            return CollisionOutcome.Slide;
        }

        velocityOut = Vector3.Zero;
        return CollisionOutcome.Rest;
    }

    /// <summary>
    /// A slope (gravity along the surface over gravity into it) under which a surface holds a body whatever its friction:
    /// a vertex's or an edge's normal carries float noise (1.3e-6 off level on a hull's apex), and a frictionless body
    /// that may not rest there hops on it at the bounce floor, 0.2 ms a hop, for ever.
    /// </summary>
    internal const float LevelSlope = 1e-4f;

    /// <summary>True when a surface of normal <paramref name="n"/> is steeper than 45 degrees from level under gravity (gravity along it exceeds gravity into it): wall-like.</summary>
    private bool SteeperThanLevel(Vector3 n)
    {
        float press = -Vector3.Dot(_gravity, n);
        return (_gravity + press * n).Length() > press;
    }

    /// <summary>True when gravity presses body <paramref name="i"/> onto a surface of normal <paramref name="n"/> and friction holds it there on the slope.</summary>
    private bool FrictionHolds(int i, Vector3 n)
    {
        float press = -Vector3.Dot(_gravity, n);
        return press > 0f && (_gravity + press * n).Length() <= (_body[i].Style.Friction + LevelSlope) * press;
    }

    /// <summary>
    /// Starts a collision of body <paramref name="i"/> (its state is at <paramref name="time"/>) with
    /// <paramref name="surface"/> at <paramref name="point"/>, normal <paramref name="n"/> away from the surface.
    /// </summary>
    private void BeginCollision(StepLane lane, int i, double time, Double3 point, Vector3 n, Surface surface, ColliderId collider)
    {
        ref BodyState b = ref _body[i];
        if (_deformation == DeformationMode.Planar)
        {
            // A 2D world stays exactly in its plane: normals and points carry float noise out of it.
            n = InPlane(n);
            n.Z = 0f;
            n = Vector3.Normalize(n);
            point = new Double3(point.X, point.Y, _cz[i]);
            surface.Anchor = point;
        }

        SurfaceFrame frame = SurfaceFrameAt(surface, time);
        Vector3 surfaceVelocity = frame.PointVelocity(Vector3.Zero);
        Vector3 relative = VelocityOf(i) - surfaceVelocity;
        float normalSpeed = Vector3.Dot(relative, n);
        CollisionOutcome outcome = ClassifyContact(i, relative, n, Vector3.Dot(surfaceVelocity, n) > 0f, out Vector3 velocityOut);
        bool pinched = false;
        if (outcome == CollisionOutcome.Slide && !OnFace(surface, n, time))
        {
            if (velocityOut.Length() < SlideSpeed && -_body[i].Style.Restitution * normalSpeed < MinBounceSpeed && HeldInCrease(lane, i, n, time, surface, supportCarries: false))
            {
                // Settling on an edge or a corner gravity presses it onto while it touches a second collider that makes a
                // crease with it holding the body: it rests in the crease (the rest is kept while it touches it). Skimmed
                // off at the bounce floor, the body met the second surface at once and was left from it at the bounce
                // floor into the corner again, at the same instant, until its event budget ran out, every step: a ball
                // (restitution 0.085) pinched between a box's corner and a hull's face 166 degrees from it lagged for ever
                // (soak world 1cpmxjBxVHG2).
                outcome = CollisionOutcome.Rest;
                velocityOut = Vector3.Zero;
            }
            else
            {
                // An edge or a corner has no plane to slide along (the tangent plane there dips into the face beside it): the
                // body skims off it instead, at least at the bounce floor.
                outcome = CollisionOutcome.TakeOff;
                Vector3 along = velocityOut - Vector3.Dot(velocityOut, n) * n;
                velocityOut = along + MathF.Max(-_body[i].Style.Restitution * normalSpeed, MinBounceSpeed) * n;
                if (PinchedAcross(lane, i, time, surface, velocityOut + surfaceVelocity, out Vector3 far))
                {
                    // Pinched (CartoonWorld.Pinch.cs): a collider touching the body on the far side would be closed on at
                    // once by that skim, and no crease of the two holds the body (above). Skimmed, the body was handed to that collider at
                    // the same instant, left from it at the bounce floor into the corner again, and so on: each collision
                    // held it still for 0.73 ms and gravity never acted, so it hung there (a never-rest box pinched
                    // between a hull's tip and a box's corner facing it, 69 events every 1/60 s, over its budget: soak
                    // world 4wOYEkkkDDj1). It leaves along the surface only (from still when it has no speed along it):
                    // the far collider, not closed on, is not handed the body, and gravity takes it down between the two.
                    velocityOut = along;
                    pinched = true;
                    // Where the gap opens away from the edge, the skim runs along the far collider's plane instead: off the
                    // edge without closing on the far side. From still with gravity along the edge (a body wedged in a
                    // vertical slot between a hull's upright edge and a box's face, 143 degrees apart), leaving along the
                    // surface only left it touching the edge, met again at once at zero speed: 129 events a step at one
                    // instant, lagging for ever (soak world 3Y7PAr2SGpu2).
                    Vector3 open = n - Vector3.Dot(n, far) * far;
                    float openLength = open.Length();
                    if (openLength <= 0.1f && Vector3.Dot(_gravity, n) < 0f)
                    {
                        // A channel: the far collider faces the edge across the body (its normal nearly the edge's
                        // reversed), and gravity presses the body onto the edge. Left along the surface in free flight,
                        // gravity's part into the edge closed on it again at once, at zero speed: a box tilted 2.5
                        // degrees between a box's corner and a hull's vertex touching its two parallel sides, gravity
                        // along them, was handed from collision to take-off at one instant until its budget ran out
                        // and lagged for ever (soak world ekv7bQ9KMfx2). Its side slides along the edge's contact plane,
                        // a plane the collider lies wholly behind, until it leaves the edge and falls.
                        outcome = CollisionOutcome.Slide;
                    }
                    else if (openLength > 0.1f)
                    {
                        Vector3 skimAlong = along - MathF.Min(Vector3.Dot(along, far), 0f) * far;
                        // Scaled so that its part along the normal is the skim's (open · n = |open|²).
                        Vector3 skimmed = skimAlong + MathF.Max(-_body[i].Style.Restitution * normalSpeed, MinBounceSpeed) / (openLength * openLength) * open;
                        if (!PinchedAcross(lane, i, time, surface, skimmed + surfaceVelocity, out _))
                        {
                            velocityOut = skimmed;
                            pinched = false;
                        }
                    }
                }
            }
        }

        if (outcome == CollisionOutcome.Slide && -normalSpeed <= GrazingSlope * velocityOut.Length() && velocityOut.Length() >= SlideSpeed)
        {
            // A grazing touch that slides on: there is no visible squash to play (and turning the axis onto the normal
            // and back would stand a sliding body up), so it slides at once, keeping its stretch along its motion (its
            // direction changes by under two degrees, so the pose does not jump).
            lane.Push(new CartoonEvent(CartoonEventKind.Impact, Handle(i), collider, time, point.ToVector3(), n, -normalSpeed, OtherBodyOf(surface)));
            b.Mode = BodyMode.Collision;
            b.Flags &= ~(BodyFlags.HoldAxis | BodyFlags.HeldOffBody);
            ReleaseStretch(i);
            _lift[i].Active = false;
            // A freed squash relaxing in free flight that grazes its collider at once relaxes on in the slide (the
            // slide's stretch would otherwise jump: two balls freed side by side at s = 0.758 slid on at s = 1.002).
            EnterSlide(lane, i, time, surface, frame.Unrotate(n), frame.Unrotate(velocityOut), collider, keepRelax: true);
            return;
        }

        var impactEvent = new CartoonEvent(CartoonEventKind.Impact, Handle(i), collider, time, point.ToVector3(), n, -normalSpeed, OtherBodyOf(surface));
        if (outcome == CollisionOutcome.TakeOff && ImpactResponse is { } response)
        {
            Vector3 standard = velocityOut + surfaceVelocity;
            Vector3 requested = standard;
            try
            {
                response.OnImpact(this, impactEvent, lane.Index, ref requested);
            }
            catch (Exception e)
            {
                // The step must finish consistently: keep the default bounce; the exceptions are thrown once it completes.
                lane.AddResponseFailure(e);
                requested = standard;
            }

            Vector3 requestedRelative = requested - surfaceVelocity;
            if (requested != standard && float.IsFinite(requested.X) && float.IsFinite(requested.Y) && float.IsFinite(requested.Z) &&
                requested.Length() <= MaxSpeed && Vector3.Dot(requestedRelative, n) > MinBounceSpeed && (_deformation != DeformationMode.Planar || requested.Z == 0f))
            {
                velocityOut = requestedRelative;
            }
        }

        float slotPart = BuildCollisionInSlot(lane, i, time, point, n, surface, frame, relative, outcome, velocityOut);
        Vector3 built = velocityOut;
        bool skims = false;
        // A rest the energy rule made out of a bounce or a slide (its turn's rise took the speed back) is no slow contact:
        // its turn onto the normal line is cut to what the impact speed reaches, as a take-off's (TurnRise.cs).
        bool settledByRise = false;
        if (outcome != CollisionOutcome.Rest)
        {
            // Energy: plan the take-off speed for the height the centre will have gained when the collision ends.
            Vector3 corrected = EnergyCorrected(i, time + _collision[i].Duration, velocityOut, 0f, out float rise);
            if (corrected != velocityOut)
            {
                if (outcome == CollisionOutcome.TakeOff && !ReachesBounceFloor(Vector3.Dot(corrected, n)) && Vector3.Dot(_gravity, n) < 0f)
                {
                    // The rise of the centre uses the bounce up: the body settles instead, but only where it can stay. A
                    // surface friction cannot hold is slid down from still (on a face) or, an edge or a vertex having no
                    // plane to slide along, left at the bounce floor like a wall where it is steeper than 45 degrees: a
                    // rest there is let go at once (the rest's own test), and a rigid cylinder woken under a hull's vertex
                    // by gravity turned sideways met it again at zero speed and re-rested at the same instant for ever
                    // (soak world 41k0o4OCjVD1).
                    // For every style: the bounce floor ends micro-bounces even for a never-rest body. Skipped for one, a
                    // cylinder with restitution 0 on a steep box corner took off at zero normal speed and touched the
                    // corner again at the same instant for ever (soak world 75pc1U3E6pZ2).
                    Vector3 vt = corrected - Vector3.Dot(corrected, n) * n;
                    if (vt.Length() >= SlideSpeed)
                    {
                        outcome = CollisionOutcome.Slide;
                        corrected = vt;
                    }
                    else if (FrictionHolds(i, n))
                    {
                        outcome = CollisionOutcome.Rest;
                        corrected = Vector3.Zero;
                        settledByRise = true;
                    }
                    else if (OnFace(surface, n, time))
                    {
                        outcome = CollisionOutcome.Slide;
                        corrected = vt;
                    }
                    else if (pinched)
                    {
                        // Pinched (above): the bounce floor would hand it to the far collider again; it leaves along the surface.
                        corrected = vt;
                    }
                    else if (SteeperThanLevel(n))
                    {
                        corrected = LeavingWall(corrected, n);
                        skims = true;
                    }
                    else
                    {
                        // An edge or a vertex within 45 degrees of level: left at the bounce floor, gravity brings the body
                        // back to it at once (every 0.2 ms for a frictionless cylinder on a hull's edge 1.8 degrees off
                        // level, lagging for ever: soak world 4uRuvQElhNO2), and it has no plane to slide along: it settles.
                        outcome = CollisionOutcome.Rest;
                        corrected = Vector3.Zero;
                    }
                }

                if (outcome == CollisionOutcome.TakeOff && !(Vector3.Dot(_gravity, n) < 0f))
                {
                    corrected = LeavingWall(corrected, n);
                }

                if (outcome == CollisionOutcome.Slide && corrected.Length() < SlideSpeed && FrictionHolds(i, n))
                {
                    // A slide whose speed the rise took back (almost) all of would start still where friction holds, and
                    // stop at once: it rests, as a contact that slow does, its axis turning onto the normal line. Played
                    // as a slide, its turn ended on the downhill line: a disc landing flat on a 17 degree slope stood up
                    // on its rim, its centre 7.3 mm above its energy at impact, and rested so (soak world adN2MTVUaKe1).
                    outcome = CollisionOutcome.Rest;
                    corrected = Vector3.Zero;
                    settledByRise = true;
                }

                slotPart = BuildCollisionInSlot(lane, i, time, point, n, surface, frame, relative, outcome, corrected);
                built = corrected;
                if (skims)
                {
                    // The speed was taken back for the rise of the collision planned at the first take-off speed. Rebuilt
                    // at the bounce floor it turns the axis less (not onto a velocity it no longer has) and may rise less:
                    // the take-off keeps the speed that rise leaves (|v'|^2 = |v|^2 - 2|g| dh of the collision as played,
                    // direction kept), at least the bounce floor along the normal; the collision keeps its rebuilt pose.
                    // Measured on the planned collision, a rigid cylinder on a box's corner 52 degrees from level lost the
                    // 1.26 mm/s gravity gave it down the slope at every hop (planned: a 90 degree turn raising the centre
                    // 3.57 cm; rebuilt: no turn, no rise) and hopped at the bounce floor 2,938 times without moving off
                    // the corner, lagging world time (soak world 2zYXo2FAvAV1).
                    Vector3 kept = EnergyCorrected(i, time + _collision[i].Duration, velocityOut, 0f, out float rebuiltRise);
                    if (rebuiltRise < rise)
                    {
                        rise = rebuiltRise;
                        _collision[i].Interpolation = _collision[i].Interpolation with { VelocityOut = frame.Unrotate(LeavingWall(kept, n)) };
                    }
                }
                else if (outcome == CollisionOutcome.Slide && !OnFace(surface, n, time))
                {
                    // Rebuilt for the slide speed the rise left, the collision can rise further than the one measured:
                    // slower, it carries the centre less far down a sloping contact plane and ends less stretched along it
                    // (wider across it). A take-off pays that when its collision ends; nothing else pays a slide's off an
                    // edge or a vertex, which has no plane to slide on: the body falls off it with the rise unpaid. (On a
                    // face the slide goes on along the surface, and cutting it again changed what a slope or a floor hands
                    // on: a slide slowed into a crease met its wall too slowly to pay the wall's lift.) A
                    // rigid diamond hull meeting a hull's vertex at 0.96 m/s, too slow along the normal to bounce, was
                    // planned a 2.05 cm rise and slid on at 0.73 m/s; the rebuilt collision rose 3.07 cm (2.5 cm less far
                    // down the 18.6 degree plane, 2.4 mm higher on it), and the body fell off the vertex 1 cm of height
                    // above its energy (soak world c46bbDlZKVM2). The slide keeps the speed the rebuilt rise leaves
                    // (|v'|^2 = |v|^2 - 2|g| dh, along the plane); the collision keeps its rebuilt pose.
                    Vector3 kept = EnergyCorrected(i, time + _collision[i].Duration, velocityOut, 0f, out float rebuiltRise);
                    // Only a rise beyond the planned one by more than round-off (well below the 1e-4 m contact tolerance).
                    if (rebuiltRise > rise + RebuiltRiseRoundOff)
                    {
                        rise = rebuiltRise;
                        _collision[i].Interpolation = _collision[i].Interpolation with { VelocityOut = frame.Unrotate(kept - Vector3.Dot(kept, n) * n) };
                    }
                }
            }

            _collision[i].PlannedRise = rise;
        }

        if (_collision[i].Outcome != CollisionOutcome.TakeOff)
        {
            // A settling contact keeps no take-off speed for the energy rule: where its turn would carry the centre up the
            // slope above what the impact speed reaches, the pose keeps its height along the slope (a rigid hull settling
            // on a face 73 degrees from level turned 163 degrees onto the slide line, its centre carried 9.5 cm up where
            // its impact speed reached 3.9 cm, and slid off from still above its energy: soak world aYqJdpTOov02).
            _collision[i].LevelOnSlope = SettlesAboveItsReach(i, time);
        }

        // A take-off's or a slide's turn may not raise the centre further than its impact speed reaches: the energy rule
        // above can only take back the speed it leaves with (a rigid cylinder turning 60 degrees off a box's edge rose
        // 0.406 m where its impact reached 0.238 m, and flew 2.99 J/kg above its energy: soak world 8N94xbjrbfu1). Cut once
        // the outcome is final, so the energy rule's settling (a bounce its rise takes back rests, slides or skims) sees
        // the whole rise; the speed keeps what that rule left (the planned rise stays: the cut only lowers the centre).
        // Rebuilt with the part kept (of the turn the slot rule left), so it is timed and squashed for the turn it plays,
        // as there. A slide is cut after its level decision, which it keeps (what is left is the push along the normal as
        // the body's extent along it grows: a diamond hull settling on a 35 degree face, turned onto the downhill line,
        // stood on its tip, 0.13 m higher, where its impact reached 1.1 cm: soak world aFNsoiaibZa2).
        float rising = RisingTurnPart(i, time, settledByRise);
        if (rising < 1f)
        {
            float planned = _collision[i].PlannedRise;
            bool level = _collision[i].LevelOnSlope;
            Vector3 leaving = _collision[i].Interpolation.VelocityOut;
            BuildCollision(i, time, point, n, surface, frame, relative, _collision[i].Outcome, built, slotPart * rising);
            _collision[i].PlannedRise = planned;
            _collision[i].LevelOnSlope = level;
            _collision[i].Interpolation = _collision[i].Interpolation with { VelocityOut = leaving };
            if (skims)
            {
                // A skim off a steep edge or corner keeps the speed the collision as played leaves, measured on the turn
                // cut here, not on the rebuilt one before the cut (as above, for the same reason). Measured before the cut,
                // a rigid box 0.65 m long on a box's corner 47.7 degrees from level (friction 0.5) rose 0.12-0.16 m in the
                // rebuilt collision, took back the whole of the 1.1 mm/s gravity gave it down the slope in its last hop,
                // while the cut left a collision of no turn and no time: it left along the normal at the bounce floor
                // and was met again at the hop's apex 0.15 ms later, 16,591 times in one step (soak world 6wSUAVJSH601).
                Vector3 kept = EnergyCorrected(i, time + _collision[i].Duration, velocityOut, 0f, out float cutRise);
                if (cutRise < _collision[i].PlannedRise)
                {
                    _collision[i].PlannedRise = cutRise;
                    _collision[i].Interpolation = _collision[i].Interpolation with { VelocityOut = frame.Unrotate(LeavingWall(kept, n)) };
                }
            }
        }

        // What the cuts above leave of the rise under a ceiling, past the impact's reach, the pose drops along gravity
        // (a rigid box un-stretching against a ceiling rose 6.6 cm where its impact reached 4.8 cm: soak world 0IBaeqv_OF_1).
        _collision[i].HoldsUnderReach = RisesAboveReachOverhead(i);
        b.Mode = BodyMode.Collision;
        b.Flags &= ~(BodyFlags.HoldAxis | BodyFlags.HeldOffBody);
        ReleaseStretch(i);
        _lift[i].Active = false;
        _relax[i].Active = false;
        _clearUntil[i] = double.NegativeInfinity;
        SetVelocityState(i, frame.Rotate(_collision[i].Interpolation.VelocityOut) + surfaceVelocity);
        lane.Push(impactEvent);
    }

    /// <summary>
    /// Computes a collision's interpolation once (paper §3.4) and records the pose it starts from, in the surface's frame;
    /// the body's state is at <paramref name="time"/>.
    /// </summary>
    private void BuildCollision(int i, double time, Double3 point, Vector3 n, in Surface surface, in SurfaceFrame frame, Vector3 relative, CollisionOutcome outcome, Vector3 velocityOut, float turnPart = 1f)
    {
        ref readonly BodyState b = ref _body[i];
        ref readonly CartoonStyle style = ref b.Style;
        Double3 center = CenterOf(i);
        float stretchIn = _stretch[i];
        // The paper's phase times grow without bound as the speeds tend to zero (a wall that brushes a body at a micron a
        // second would hold it for the style's cap): every phase is timed no slower than a just-visible bounce.
        Vector3 timingIn = relative;
        float floor = VisibleBounceSpeed(i);
        if (relative.Length() < floor)
        {
            timingIn = relative.LengthSquared() > 1e-20f ? Vector3.Normalize(relative) * floor : n * -floor;
        }

        Vector3 surfaceVelocity = frame.PointVelocity(Vector3.Zero);
        float stretchOutSpeed = outcome == CollisionOutcome.Rest ? 0f : (velocityOut + surfaceVelocity).Length();
        // ...and so is the stretch back (a rest's is timed by the squash, as the paper's).
        float timingOut = outcome == CollisionOutcome.Rest ? 0f : MathF.Max(velocityOut.Length(), floor);
        // A contact that closes slower than a just-visible bounce plays a squash only as deep as its normal approach
        // (docs/model.md, "Decision (the depth of a slow contact)"): set down at a few cm/s, a body barely squashes.
        float depthScale = CollisionInterpolation.SquashDepthScale(-Vector3.Dot(relative, n), floor);
        if (turnPart < 1f)
        {
            // A turn cut back in a slot squashes only by the part kept (the axis meets the normal only so far, and a body
            // squashed across an axis left off the normal widens along the normal, by 1/s in a plane: a thin cylinder
            // whose whole turn was cut squashed to s = 0.19 across its axis, stood 2.9 m tall and was carried 0.35 m into
            // the floor, soak world bZNAQ-kva8F1), and its phases are timed by that depth, as the paper's are by theirs.
            depthScale *= MathF.Max(turnPart, 0f);
        }

        CollisionInterpolation interpolation = CollisionInterpolation.Compute(timingIn, velocityOut, stretchOutSpeed, timingOut, stretchIn, b.Extent, style, outcome == CollisionOutcome.Rest, depthScale);

        Quaternion orientation = OrientationOf(i);
        if (_shape[i].Kind == Shapes.ShapeKind.Sphere && MathF.Abs(stretchIn - 1f) <= 1e-5f)
        {
            // An undeformed sphere looks the same in any frame: put its axis on the line it comes in along, as in free
            // flight, so a resting ball hit by a paddle squashes straight instead of pivoting over the contact point.
            float sign = _sign[i];
            Alignment.Align(ref orientation, ref sign, relative);
            SetOrientation(i, orientation);
            _sign[i] = sign;
        }

        Vector3 axisIn = Alignment.PrincipalAxis(orientation) * _sign[i];
        // The axis passes through the normal line at maximum squash (on the side the body comes from), then turns
        // onto -v_out: the forward sign switches at impact, so a vertical bounce does not turn at all.
        // An axis lying in the surface is as near to +n as to -n: take -n, so float noise never picks the turn's direction.
        float lean = Vector3.Dot(axisIn, n);
        Vector3 axisMid = lean <= 1e-3f ? -n : n;
        // A slide the kinematic collider will pick up (it moves across under the body faster than the body moves: EnterSlide)
        // is rigid, its axis held: its motion relative to the collider is the collider's, so the squash does not turn
        // onto that line either, and ends on the normal line as a rest's does. Planned onto it, a 0.36 m box's turn (90
        // degrees, onto its side) would have raised its centre 6 cm, and the energy rule took the slide's whole 1 m/s for
        // that rise: the box rested on the platform at once, carried, and a body falling onto it at 0 m/s along the
        // platform was left behind (StackProperties seeds 0000c3-Xy0xf, 0000c3-Xy0Zt).
        bool pickedUp = outcome == CollisionOutcome.Slide && surface.Kind == SurfaceKind.Collider && SurfaceIsKinematic(surface) &&
                        (velocityOut + surfaceVelocity).Length() < velocityOut.Length();
        // A take-off off a moving collider turns onto the line it flies along, its velocity in the world (free flight
        // aligns with that), not the one relative to the collider: that one holds the surface's own motion under the
        // body too. A cylinder at rest under a box turning at 1 rad/s left it at 1 mm/s along the normal and 0.1 m/s
        // relative across it, the surface sweeping by; its axis was turned 90 degrees onto the surface, about the contact
        // point at the floor speed, and the collision held it (gravity off) for 1.5 s where a still box let it fall at once.
        Vector3 leaving = outcome == CollisionOutcome.TakeOff && surface.Kind == SurfaceKind.Collider && SurfaceIsKinematic(surface)
            ? velocityOut + surfaceVelocity
            : velocityOut;
        Vector3 axisOut = outcome == CollisionOutcome.Rest || pickedUp || leaving.LengthSquared() < MinBounceSpeed * MinBounceSpeed ? axisMid : -Vector3.Normalize(leaving);
        if (outcome == CollisionOutcome.Slide && !pickedUp && velocityOut.Length() < SlideSpeed)
        {
            // A slide that starts (almost) still goes downhill: the stretch turn ends on that line.
            Vector3 downhill = _gravity - Vector3.Dot(_gravity, n) * n;
            if (downhill.LengthSquared() > 1e-12f)
            {
                axisOut = -Vector3.Normalize(downhill);
            }
        }
        bool keepSign = outcome == CollisionOutcome.Rest || pickedUp;
        if (outcome == CollisionOutcome.TakeOff && Vector3.Dot(axisMid, axisOut) < 0f)
        {
            // The body came in with its forward pointing away from its travel (woken from rest by a body landing on it, the
            // axis still pointing the way it fell): -v_out then lies beyond the normal line from the axis, and turning
            // onto it stood the body on its head about the contact point (half a turn, over seconds for a slow contact).
            // The axis is a line: it turns the short way onto +v_out and the forward sign is kept instead of switched.
            // (A take-off only: a slide's turn still ends on -v_out, where the slide takes the axis over; flipped there,
            // the slide's start came to depend on the step length.)
            axisOut = -axisOut;
            keepSign = true;
        }

        Turn(axisIn, axisMid, n, out Vector3 squashAxis, out float squashAngle);
        Turn(axisMid, axisOut, n, out Vector3 stretchAxis, out float stretchAngle);
        if (turnPart < 1f)
        {
            // The turn cut back in a slot (CartoonWorld.SlotTurn.cs): the collision is timed for the turn it plays.
            squashAngle *= turnPart;
            stretchAngle *= turnPart;
        }

        // The touching point in the body's undeformed local frame, held on the contact point for the whole collision.
        Vector3 centerOffset = (center - point).ToVector3();
        Affine impactPose = Affine.FromRotationScale(orientation, Stretch.Scale(stretchIn, _deformation), centerOffset);
        Vector3 localContact = impactPose.InverseTransform(Vector3.Zero);

        // A turn about the contact point moves the centre: never faster than the body itself moves (a rigid style has no
        // squash phases to hide it in, and would otherwise jump), so the collision lasts at least that long.
        float turnAngle = MathF.Abs(squashAngle) + MathF.Abs(stretchAngle);
        float turnSpeed = MathF.Max(MathF.Max(relative.Length(), velocityOut.Length()), floor);
        float turnTime = turnAngle > 0f ? centerOffset.Length() * turnAngle / turnSpeed : 0f;
        float duration = MathF.Max(interpolation.TimeOut, turnTime);
        // The axis lies on the normal at maximum squash: a collision lengthened for its turn plays its squash and stretch
        // over the same time. Slowing the turn alone left the squash done while the axis still lay near the surface, and a
        // body squashed across its axis widens along the normal (a grazing box at s = 0.1 stood ten times taller).
        // Against a collider only: a body-body collision keeps its paper timing (slowing it changed how stacks settle,
        // not yet examined).
        if (!surface.IsBody)
        {
            interpolation = interpolation.SlowedTo(duration);
        }

        float turnMid = interpolation.TimeOut > 0f
            ? interpolation.TimeMid * (duration / interpolation.TimeOut)
            : (turnAngle > 0f ? duration * MathF.Abs(squashAngle) / turnAngle : 0f);
        if ((squashAngle != 0f && !(turnMid > 0f)) || (stretchAngle != 0f && !(turnMid < duration)))
        {
            // A half with a turn but no time (no squash to play, or none to stretch back): the turn takes its share of
            // the collision by angle instead of happening at once.
            turnMid = duration * MathF.Abs(squashAngle) / turnAngle;
        }

        if (turnAngle > 0f && interpolation.StretchMid >= 1f)
        {
            // A collision that never squashes the body below its rest shape (s_min = 1: s_mid is 1) has
            // no squash to keep on the normal: there each half's turn is bounded like the whole one, never faster than
            // the body moves. A half with almost nothing to play keeps almost no time (slowed, a stretch half of none kept
            // one float step, t_mid k rounding below t_out; a take-off of a few mm/s keeps microseconds), and its whole
            // turn ran in it: a cylinder with s_min = 1 settling on a floor stood up onto the downhill line in 0.1 us at
            // the end of its 1.4 s squash, its centre carried 0.33 m sideways into a wall that the pending-contact search,
            // sampling a pose that jumps between two float times, never found. The split moves no further than it must.
            // (Below s = 1 the squash must meet the normal: squashed across its axis a body widens along the normal.)
            float arm = centerOffset.Length();
            float latest = MathF.Max(0f, duration - arm * MathF.Abs(stretchAngle) / turnSpeed);
            float earliest = MathF.Min(arm * MathF.Abs(squashAngle) / turnSpeed, latest);
            turnMid = Math.Clamp(turnMid, earliest, latest);
        }

        ref CollisionState c = ref _collision[i];
        c = new CollisionState
        {
            Interpolation = interpolation with { VelocityOut = frame.Unrotate(velocityOut) },
            StartTime = time,
            Duration = duration,
            TurnMid = turnMid,
            Surface = surface,
            Normal = frame.Unrotate(n),
            CenterOffset = frame.Unrotate(centerOffset),
            OrientationAtImpact = frame.Unrotated ? orientation : Quaternion.Normalize(Quaternion.Conjugate(frame.Rotation) * orientation),
            SquashTurnAxis = frame.Unrotate(squashAxis),
            SquashTurnAngle = squashAngle,
            StretchTurnAxis = frame.Unrotate(stretchAxis),
            StretchTurnAngle = stretchAngle,
            LocalContact = localContact,
            ForwardSignOut = keepSign ? _sign[i] : -_sign[i],
            VelocityIn = frame.Unrotate(relative),
            MaxSquashReported = false,
            Straight = turnAngle == 0f,
            Outcome = outcome,
            TurningAtImpact = frame.AngularVelocity != Vector3.Zero,
            GravityAtImpact = frame.Unrotate(_gravity),
        };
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

    /// <summary>Ends body <paramref name="i"/>'s running collision at <paramref name="time"/> (its pose is there): take-off, rest, slide, or the next pending contact.</summary>
    private void EndCollision(StepLane lane, int i, double time)
    {
        ref CollisionState c = ref _collision[i];
        _sign[i] = c.ForwardSignOut;
        SurfaceFrame frame = SurfaceFrameAt(c.Surface, time);
        Vector3 n = frame.Rotate(c.Normal);
        Vector3 velocityOut = frame.Rotate(c.Interpolation.VelocityOut);
        CollisionOutcome outcome = c.Outcome;
        ColliderId collider = ColliderHandle(c.Surface.Kind == SurfaceKind.Collider && !c.Surface.IsBody ? c.Surface.Index : -1);
        if (outcome == CollisionOutcome.TakeOff)
        {
            // The take-off speed was planned for the rise at impact; pending contacts may have pushed the centre higher since.
            Vector3 corrected = EnergyCorrected(i, time, velocityOut, c.PlannedRise, out _);
            if (corrected != velocityOut)
            {
                velocityOut = Vector3.Dot(_gravity, n) >= 0f ? LeavingWall(corrected, n)
                    : ReachesBounceFloor(Vector3.Dot(corrected, n)) ? corrected : corrected - Vector3.Dot(corrected, n) * n;
            }
        }

        Vector3 offset = (CenterOf(i) - frame.Origin).ToVector3();
        Vector3 carried = frame.PointVelocity(offset);
        bool removed = IsRemovedCollider(c.Surface);
        if (outcome != CollisionOutcome.TakeOff && removed)
        {
            // The collider was removed while the collision ran (model.md, "Decision (removed collider)"): the collision
            // played on against its plane, but nothing is there to rest or slide on. The body leaves in free space
            // with the velocity the collision planned (a slide's along the plane, a rest's none) and falls; resting on
            // the frozen plane it hung in mid-air (soak world 4cZH5iuGZiP2).
            velocityOut = outcome == CollisionOutcome.Slide ? velocityOut : Vector3.Zero;
            outcome = CollisionOutcome.TakeOff;
        }
        else if (outcome != CollisionOutcome.TakeOff && !TouchesSurface(i, c.Surface, time))
        {
            // The collision played against the contact plane; pushed along it (out of a pending surface) the body can
            // have left the collider's face: nothing holds it there, so it falls.
            velocityOut = outcome == CollisionOutcome.Slide ? velocityOut : Vector3.Zero;
            outcome = CollisionOutcome.TakeOff;
        }
        else if (outcome == CollisionOutcome.Rest && !PressedOnto(i, c.Surface, time))
        {
            // The collision's normal is the contact's at impact; the pose it ends in meets the collider elsewhere (a corner
            // on a corner: the contact normal is wherever the two normal cones overlap). Gravity must press the body onto
            // the collider where it touches it now, or nothing holds it: a rigid box that turned about a box's corner until
            // its own corner sat beside the box's side rested there, held by the impact's normal 34 degrees from
            // vertical, on a wall (soak world 2XuKlP2XjQ92). It falls from still.
            velocityOut = Vector3.Zero;
            outcome = CollisionOutcome.TakeOff;
        }

        if (outcome == CollisionOutcome.Slide && !c.Surface.IsBody && TakeOverSqueezedSlide(lane, i, time, n, carried + velocityOut, collider))
        {
            // Squeezed between the surface and a queued collider facing it (CartoonWorld.SqueezedSlideStart.cs): a slide
            // would start inside that collider. A cylinder pushed out of a diamond hull into the 0.360 m neck between its
            // tip and another diamond's, 0.378 m wide un-stretched, slid on one tip 1.8 cm inside the other for 16 us of
            // every 0.35 ms (soak world 2js8R1wtTWD2).
            return;
        }

        switch (outcome)
        {
            case CollisionOutcome.Rest:
                EnterRest(lane, i, time, c.Surface, frame.Unrotate(n), collider);
                return;
            case CollisionOutcome.Slide:
            {
                // (The slide drops the queue: kept here for a crease the slide starts in.)
                PendingContacts queued = _pending[i];
                EnterSlide(lane, i, time, c.Surface, frame.Unrotate(n), frame.Unrotate(velocityOut), collider);
                SlideIntoQueuedCrease(lane, i, time, queued);
                return;
            }
        }

        // A collision that played nothing (no squash, no turn: a rigid body whose turn the slot rule cut whole) leaves the
        // axis where the body met the surface, off its velocity.
        bool playedNothing = c.Straight && c.Duration == 0.0;
        // A planned take-off leaves at v_out plus the surface's velocity where it touches (docs/model.md, the response), as
        // its impact measured v_in there. Off a turning collider that point is not the centre: taken at the centre, whose
        // arm about the turn's axis is longer, a cylinder at rest under a box turning at 1 rad/s (its top 0.1 m below
        // the axis, its centre 0.48 m) was flung 0.38 m/s sideways off a ceiling that swept by at the contact at 0.1 m/s.
        // A settling contact turned into a fall (above) keeps the centre's carried velocity: it falls from where it was carried.
        Vector3 velocity = (c.Outcome == CollisionOutcome.TakeOff ? frame.PointVelocity(Vector3.Zero) : carried) + velocityOut;
        ref BodyState b = ref _body[i];
        b.Mode = BodyMode.FreeSpace;
        SetVelocityState(i, velocity);
        RebaseFree(i, time);
        Surface takeOff = c.Surface;
        lane.Push(new CartoonEvent(CartoonEventKind.TakeOff, Handle(i), collider, time, CenterOf(i).ToVector3(), n, velocity.Length(), OtherBodyOf(c.Surface)));

        // Pending contacts take over in order if the body still touches and approaches them (§3.6).
        while (_pending[i].Count > 0)
        {
            PendingContact next = _pending[i].RemoveFirst();
            if (!SurfaceAlive(next.Surface) || next.Surface.IsBody || IsRemovedCollider(next.Surface))
            {
                // A queued body is not a plane to bounce off: it moves on its own, and if the two still close, their time
                // of impact finds the contact (and the momentum is exchanged there). A removed collider's plane held the
                // body out only while the collision ran.
                continue;
            }

            SurfaceFrame f = SurfaceFrameAt(next.Surface, time);
            Vector3 n2 = f.Rotate(next.Normal);
            float closing = -Vector3.Dot(velocity - f.PointVelocity(Vector3.Zero), n2);
            if (!(closing > 0f))
            {
                continue;
            }

            Vector3 deepest = ShapeSupport.SupportPatchWorld(_shape[i], LocalPoseOf(i), -n2);
            Double3 lowest = CenterOf(i) + deepest;
            float gap = (float)Double3.Dot(lowest - f.Origin, n2);
            if (gap > PendingTouchDistance)
            {
                continue;
            }

            if (next.Surface.Kind == SurfaceKind.Collider && _colliders[next.Surface.Index].Kind != ColliderKind.HalfSpace)
            {
                // A box's or hull's queued plane reaches past the collider: the body must still touch the collider itself
                // (a ball queued against a box's side and carried 1.9 m above the box by its collision began a collision
                // against the plane there, in the air, and was thrown into the box beside it).
                var now = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
                if (ColliderDistance(i, now, next.Surface.Index, time, out _, out _) > PendingTouchDistance)
                {
                    continue;
                }
            }

            if (LeavesSlotPinch(ref velocity, n, n2, Vector3.Dot(velocityOut, n), closing))
            {
                // Pinched across a slot (CartoonWorld.Pinch.cs): handed over, the body met the queued surface at once at
                // the bounce floor and was left from it into the first one again, 1 ms a collision, for ever; gravity,
                // which acts only in free flight, never moved it. A hull body laid level by its collision on the floor
                // between a wall and a hull's upright face 0.58 m apart, 0.62 m wide, was handed between the two 322
                // times a 1/30 s step and lagged world time (soak world bMi88srw-Jb2). It leaves along the two only.
                SetVelocityState(i, velocity);
                RebaseFree(i, time);
                continue;
            }

            if (LeavesPinchedTakeOff(ref velocity, n, n2, closing))
            {
                // Pinched at take-off (CartoonWorld.Pinch.cs): the body leaves both surfaces instead of being handed to the
                // queued one at once.
                SetVelocityState(i, velocity);
                RebaseFree(i, time);
                continue;
            }

            Double3 point = lowest - gap * n2;
            BeginCollision(lane, i, time, point, n2, RebasedSurface(next.Surface, point, time), next.Collider);
            return;
        }

        // Held out of the plane it left while its free-space turn and stretch could dig it in; off a turning collider the
        // plane turns with it (CartoonWorld.TurningLift.cs).
        // Nor is a body left held off another body: the other moves on its own, and the pair's time of impact keeps them apart.
        // Off a removed collider's plane the lift runs as at any take-off (the take-off plays as the collider would have
        // shaped it; Breakout's balls leave every broken block so), but its end never lands the body on that plane again.
        // (Set before the turn below, which keeps a steep start's upright turn out of that plane.)
        if (!takeOff.IsBody)
        {
            ref LiftState lift = ref _lift[i];
            lift.Active = true;
            lift.Surface = RebasedSurface(takeOff, CenterOf(i) - offset, time);
            lift.Normal = n;
            lift.Collider = collider;
            // Not where the pose already lies past that plane beside the collider and the lift's move out of it, at once
            // and unsearched, would carry it into another collider (CartoonWorld.PastPlaneTakeOff.cs): a rigid box turned
            // about a hull's vertex and pushed out of a queued hull and box left 0.2 m below the vertex's plane, and the
            // lift threw it 0.23 m sideways, 8.7 cm into the hull beside it and 3.6 cm into the box above (soak world
            // ey-x_Q0Zrsi2).
            lift.Active = !TakesOffPastItsPlane(lane, i, time);
        }

        if ((velocity.LengthSquared() < Alignment.HoldSpeed * Alignment.HoldSpeed || Alignment.StartsNearSteepApex(velocity, _gravity) || playedNothing)
            && !(_shape[i].Kind == Shapes.ShapeKind.Sphere && MathF.Abs(_stretch[i] - 1f) <= 1e-5f))
        {
            // A take-off from (almost) still starts to move along a new line, as a body woken from rest does: its axis turns
            // onto that line now, only as far as keeps it out of colliders (docs/model.md, "the turn at a change of
            // mode"). Left to free flight, it snapped round once the speed passed the hold speed a millisecond later,
            // unchecked, into the wall it stood beside. (Not an undeformed sphere: it looks the same in any frame and no
            // turn moves it into anything; turned by a take-off speed that the pending pushes make depend on the step
            // length, its later turns did too.)
            // So does a take-off onto a steep path near its apex with no usable window (leaving a slope along it, slower
            // than the steep speed across gravity): its path would turn the axis onto the full window's lean at its first
            // instant, unchecked. A 0.8 m box leaving a tilted box's top along it at 0.86 m/s, just past the top's end,
            // stood up 61 degrees at once, clear of the box but 0.19 m into the top's plane; the take-off lift held it
            // out of the plane and, ending at its apex 0.1 ms later with the box no longer under it, left its path
            // 0.19 m higher: 1.76 J/kg gained (soak world fsT41Il1uRc2). The upright turn is now kept out of that plane.
            // So does a take-off from a collision that played nothing: its path would turn the axis onto the velocity at
            // its first instant, unchecked, back into the slot the collision's turn was cut for. A rigid cylinder leaving
            // a box's side and a hull's underside above it (both at 5 and 18 mm/s, falling out of the wedge) was turned so
            // into one and then the other, each met again at the same instant, until its event budget ran out, every step
            // (soak world 5QLDu41qBUk1; before its collisions were timed for the turn as cut, the uncut turn's time held it
            // at the contact and it fell clear).
            AlignForStart(lane, i, time);
        }
        else if (!takeOff.IsBody && !(_shape[i].Kind == Shapes.ShapeKind.Sphere && MathF.Abs(_stretch[i] - 1f) <= 1e-5f))
        {
            // Faster, the path turns the axis onto its velocity at its first instant, unchecked: where that swings the body
            // into a collider whose way out raises the centre, the turn is kept out of the colliders and held
            // (CartoonWorld.TakeOffTurn.cs). A rigid hexagon leaving a box's face at 0.32 m/s beside a 76 degree slope,
            // its collision's turn cut to 1.5 % in that slot, was turned 29 degrees, 17 mm into the slope; pushed out of the
            // slope along its normal, 13 mm into the face, and then out of both, it left 7.3 mm above the energy it met the
            // face with (CreaseEnergyProperties seed 0000c3-Xy1vK). The face or half-space it leaves counts too: the lift
            // holds a turn into that plane out of it, across gravity on a steep slope, into the wall beside it (2.5 mm,
            // and the push out of both then raised a hexagon 10.6 mm: CreaseEnergyProperties seed 0000c3-Xy0Di with this
            // rule). An edge or a corner it leaves does not: counted there, a never-rest box leaving a box's corner into a
            // pinch was held across the pinch and lagged (PinchTests). Nor a take-off from a body: a body-body collision
            // keeps its own energy bookkeeping and the other body moves on its own (checked there too, the 200-body
            // crowd's chaotic motion went another way: two bodies 0.16 mm into each other at step 104, and a body in the
            // floor at step 74, BodyContactWorldTests).
            KeepTakeOffTurnFromRising(lane, i, time, takeOff.Kind == SurfaceKind.Collider && !takeOff.IsBody && !OnFace(takeOff, n, time) ? takeOff.Index : -1);
        }
        else if (takeOff.IsBody && BodySupportAlive(takeOff) && !(_shape[i].Kind == Shapes.ShapeKind.Sphere && MathF.Abs(_stretch[i] - 1f) <= 1e-5f))
        {
            // Off a body, the turn onto the velocity is kept out of that body alone, and held where cut
            // (CartoonWorld.TakeOffTurn.cs): off a ball carried by a platform, a box turned 65 degrees onto the carry at
            // once, its corner swung into the ball, and the pair contact read the swing as a closing and threw it up.
            KeepTakeOffTurnOutOfBody(i, takeOff.Index, time);
        }

        // The shape the take-off speed gives it must not reach into another collider either (the lift holds the plane it
        // leaves): where it would, the stretch relaxes to it (CartoonWorld.TakeOffStretch.cs).
        RelaxTakeOffStretch(lane, i, time, takeOff.Kind == SurfaceKind.Collider && !takeOff.IsBody ? takeOff.Index : -1);

        // Pinched at take-off against a collider the pose it flies from touches, queued or not (CartoonWorld.Pinch.cs): its
        // turn onto its new line, cut where it touches one, or a collision that played in no time and queued nothing. A
        // frictionless never-rest box placed under two hulls' lower faces, 95 degrees apart, met one at 7.9e-10 m/s; its
        // take-off along that face's normal turned it 0.8 degrees, cut where its corner touched the other face, which
        // that velocity closed on at 9e-5 m/s: met at the same instant, left along its normal into the first again, and
        // so on, 258 events a step, its clock never moving (soak world 7Aj2uu-RJxj2).
        if (LeavesTouchedPinch(lane, i, time, takeOff, n, ref velocity))
        {
            SetVelocityState(i, velocity);
            RebaseFree(i, time);
        }
    }

    /// <summary>
    /// True when a take-off's normal speed <paramref name="normalSpeed"/>, cut by the energy rule, still reaches the bounce
    /// floor to the floor's round-off (<see cref="BounceFloorRoundOff"/>): a skim left at the floor and cut for a rise of
    /// the poses' round-off keeps it. Read exactly, the rise's sign decided: a rigid box skimming off a hull's edge at the
    /// floor rose +3e-8 m at 144 Hz (cut 6e-8 under the floor, it slid) and -4.5e-8 m at 30 Hz (it took off), and the two
    /// collisions turned it differently, 0.235 m apart by t = 1.167 s (steady soak 0gv41NGyluw2).
    /// </summary>
    private static bool ReachesBounceFloor(float normalSpeed) => normalSpeed >= MinBounceSpeed * (1f - BounceFloorRoundOff);

    /// <summary>A velocity leaving a wall or ceiling (normal <paramref name="n"/>) at no less than the bounce floor.</summary>
    private static Vector3 LeavingWall(Vector3 velocity, Vector3 n)
    {
        float vn = Vector3.Dot(velocity, n);
        return vn >= MinBounceSpeed ? velocity : velocity + (MinBounceSpeed - vn) * n;
    }

    /// <summary>True when <paramref name="n"/> is a face normal of the collider behind <paramref name="surface"/> (always for a half-space or a frame).</summary>
    private bool OnFace(in Surface surface, Vector3 n, double time)
    {
        if (surface.Kind != SurfaceKind.Collider || surface.IsBody)
        {
            return true;
        }

        int c = surface.Index;
        ref readonly ColliderState collider = ref _colliders[c];
        if (collider.Kind == ColliderKind.HalfSpace)
        {
            return true;
        }

        ColliderPoseAt(c, time, out _, out Quaternion orientation);
        Vector3 local = Vector3.Transform(n, Quaternion.Conjugate(orientation));
        const float Face = 0.99999f;
        ref readonly Shapes.ShapeDef shape = ref _colliderShape[c];
        if (_deformation == DeformationMode.Planar)
        {
            // A planar body meets the collider's cross-section with its plane, and a planar contact normal is the in-plane
            // part of the face normal: a side of the cross-section is where the plane cuts a face, often one tilted out of
            // it (a generated planar hull's sides all are edges between two such faces: its apexes lie off the plane). The
            // contact is on a side when a face with that in-plane normal crosses the plane in a segment through the
            // contact point; a face that only touches the plane at a vertex makes no side there.
            Quaternion reference = surface.ColliderOrientation;
            Quaternion toLocal = Quaternion.Conjugate(reference);
            Vector3 planeNormal = Vector3.Transform(Vector3.UnitZ, toLocal);
            Vector3 anchor = Vector3.Transform((surface.Anchor - surface.ColliderPosition).ToVector3(), toLocal);
            if (shape.Kind == Shapes.ShapeKind.Box)
            {
                Vector3 h = shape.HalfExtents;
                for (int face = 0; face < 6; face++)
                {
                    int axis = face >> 1;
                    float side = (face & 1) == 0 ? 1f : -1f;
                    Vector3 u = axis == 0 ? Vector3.UnitY : Vector3.UnitX;
                    Vector3 w = axis == 2 ? Vector3.UnitY : Vector3.UnitZ;
                    Vector3 normal = side * (axis == 0 ? Vector3.UnitX : axis == 1 ? Vector3.UnitY : Vector3.UnitZ);
                    Vector3 centre = normal * Component(h, axis);
                    Vector3 du = u * Component(h, axis == 0 ? 1 : 0);
                    Vector3 dw = w * Component(h, axis == 2 ? 1 : 2);
                    if (SideThrough(centre - du - dw, centre + du - dw, centre + du + dw, normal, local, planeNormal, anchor) ||
                        SideThrough(centre - du - dw, centre + du + dw, centre - du + dw, normal, local, planeNormal, anchor))
                    {
                        return true;
                    }
                }

                return false;
            }

            if (shape.Hull is { } planarHull)
            {
                ReadOnlySpan<Vector3> vertices = planarHull.Vertices;
                ReadOnlySpan<int> triangles = planarHull.TriangleIndices;
                for (int t = 0; t + 2 < triangles.Length; t += 3)
                {
                    Vector3 v0 = vertices[triangles[t]], v1 = vertices[triangles[t + 1]], v2 = vertices[triangles[t + 2]];
                    Vector3 normal = Vector3.Cross(v1 - v0, v2 - v0);
                    if (SideThrough(v0, v1, v2, normal, local, planeNormal, anchor))
                    {
                        return true;
                    }
                }

                return false;
            }

            return true;
        }

        if (shape.Kind == Shapes.ShapeKind.Box)
        {
            return MathF.Max(MathF.Abs(local.X), MathF.Max(MathF.Abs(local.Y), MathF.Abs(local.Z))) >= Face;
        }

        if (shape.Hull is { } hull)
        {
            foreach (System.Numerics.Plane plane in hull.FacePlanes)
            {
                if (Vector3.Dot(plane.Normal, local) >= Face)
                {
                    return true;
                }
            }

            return false;
        }

        // A curved collider (sphere, cylinder side) is smooth: its tangent plane is good for a slide's first moment.
        return true;
    }

    private static float Component(Vector3 v, int axis) => axis == 0 ? v.X : axis == 1 ? v.Y : v.Z;

    /// <summary>
    /// True when triangle (<paramref name="v0"/>, <paramref name="v1"/>, <paramref name="v2"/>) of a collider (its local
    /// frame; <paramref name="normal"/> its outward normal, any length) makes a side of the collider's cross-section with
    /// the plane through <paramref name="anchor"/> normal to unit <paramref name="planeNormal"/>, at the anchor, facing
    /// unit <paramref name="contactNormal"/> (in that plane): the triangle's normal, less its part along the plane normal,
    /// is the contact normal, and the triangle crosses the plane in a segment (longer than the contact tolerance) that
    /// passes within ten contact tolerances of the anchor (the contact point lies in the contact skin, and on a face's
    /// end at a corner of the cross-section).
    /// </summary>
    private static bool SideThrough(Vector3 v0, Vector3 v1, Vector3 v2, Vector3 normal, Vector3 contactNormal, Vector3 planeNormal, Vector3 anchor)
    {
        const float Face = 0.99999f;
        Vector3 inPlane = normal - Vector3.Dot(normal, planeNormal) * planeNormal;
        float length = inPlane.Length();
        if (!(length > 1e-6f * normal.Length()) || Vector3.Dot(inPlane, contactNormal) < Face * length)
        {
            return false;
        }

        // The triangle's crossing of the plane: where its edges change side (heights above the plane through the anchor).
        float h0 = Vector3.Dot(v0 - anchor, planeNormal), h1 = Vector3.Dot(v1 - anchor, planeNormal), h2 = Vector3.Dot(v2 - anchor, planeNormal);
        Vector3 tangent = Vector3.Normalize(Vector3.Cross(planeNormal, contactNormal));
        float lo = float.PositiveInfinity, hi = float.NegativeInfinity;
        float across = float.PositiveInfinity;
        Cross(v0, h0, v1, h1, anchor, tangent, contactNormal, ref lo, ref hi, ref across);
        Cross(v1, h1, v2, h2, anchor, tangent, contactNormal, ref lo, ref hi, ref across);
        Cross(v2, h2, v0, h0, anchor, tangent, contactNormal, ref lo, ref hi, ref across);
        const float Reach = 10f * ContactTolerance;
        return hi - lo > ContactTolerance && lo <= Reach && hi >= -Reach && across <= Reach;
    }

    /// <summary>Widens [<paramref name="lo"/>, <paramref name="hi"/>] (along <paramref name="tangent"/>, from the anchor) by where edge a–b meets the plane.</summary>
    private static void Cross(Vector3 a, float ha, Vector3 b, float hb, Vector3 anchor, Vector3 tangent, Vector3 normal, ref float lo, ref float hi, ref float across)
    {
        if ((ha > 0f && hb > 0f) || (ha < 0f && hb < 0f))
        {
            return;
        }

        float f = ha == hb ? 0f : ha / (ha - hb);
        Vector3 p = a + f * (b - a) - anchor;
        float along = Vector3.Dot(p, tangent);
        lo = MathF.Min(lo, along);
        hi = MathF.Max(hi, along);
        across = MathF.Min(across, MathF.Abs(Vector3.Dot(p, normal)));
        if (ha == 0f && hb == 0f)
        {
            // The edge lies in the plane: both its ends are on the crossing.
            float end = Vector3.Dot(b - anchor, tangent);
            lo = MathF.Min(lo, end);
            hi = MathF.Max(hi, end);
        }
    }

    /// <summary>A supporting surface farther than this from the body (m) does not hold it at the end of a collision.</summary>
    private const float SupportReach = 1e-4f;

    /// <summary>True unless <paramref name="surface"/> is a collider that body <paramref name="i"/> (its pose is at <paramref name="time"/>) no longer touches.</summary>
    private bool TouchesSurface(int i, in Surface surface, double time)
    {
        if (surface.Kind != SurfaceKind.Collider || surface.IsBody)
        {
            // A frame has no extent to leave.
            return true;
        }

        // A half-space is its own plane, but a body lifted off it (out of a wedge between two pending surfaces, pushed
        // off the primary) has left it too: a body so lifted 0.26 m between a wall and a hull came to rest in the air.
        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        return ColliderDistance(i, pose, surface.Index, time, out _, out _) <= SupportReach;
    }

    /// <summary>
    /// True when gravity presses body <paramref name="i"/> (its pose is at <paramref name="time"/>) onto the collider
    /// behind <paramref name="surface"/> along the normal of their nearest features now (always for a frame, which has no
    /// extent, or a body).
    /// </summary>
    private bool PressedOnto(int i, in Surface surface, double time)
    {
        if (surface.Kind != SurfaceKind.Collider || surface.IsBody)
        {
            return true;
        }

        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        ColliderDistance(i, pose, surface.Index, time, out _, out Vector3 normal);
        // (A normal the distance query cannot give, touching at a point it cannot orient, leaves the collision's own.)
        return normal.LengthSquared() < 0.5f || Vector3.Dot(_gravity, normal) < 0f;
    }

    /// <summary>How far colliding body <paramref name="i"/>'s centre has risen against gravity (of length <paramref name="g"/>) from impact to <paramref name="time"/> (m).</summary>
    private float RiseAt(int i, double time, float g)
    {
        ref readonly CollisionState c = ref _collision[i];
        CollisionPose(i, time, out TrajectoryPose end, out _, out _);
        SurfaceFrame frame = SurfaceFrameAt(c.Surface, time);
        Vector3 offsetNow = frame.Unrotate((end.Center - frame.Origin).ToVector3());
        return -Vector3.Dot(frame.Rotate(offsetNow - c.CenterOffset), _gravity) / g;
    }

    /// <summary>
    /// Gravity's part into a surface under this fraction of |g| is its normal's round-off (a unit normal's components
    /// are rounded to 6e-8): the surface is a wall, and the collision pose holds the centre's height on it as on an
    /// upright one.
    /// </summary>
    internal const float WallRoundOff = 1e-7f;

    /// <summary>
    /// True when gravity <paramref name="g"/> presses a body onto a surface of unit normal <paramref name="n"/> by more than
    /// the normal's round-off (<see cref="WallRoundOff"/>). A box turned 2.8e-40 rad has a face normal 5.5e-40 off the
    /// horizontal, and gravity presses onto that face by 5.4e-39 m/s²: read as a slope, a body touching it at no speed
    /// kept its height or turned down about the contact point by the sign of its turn's rise, zero to round-off
    /// (+8.5e-8 m at 30 Hz, -5.1e-8 m at 60 Hz, the pose a frame-rate push apart): 2 cm apart at t = 1.83 s, 7.6 cm by 2 s
    /// (steady soak world 3_OD0di53j62).
    /// </summary>
    private static bool PressesBeyondRoundOff(Vector3 g, Vector3 n) => Vector3.Dot(g, n) < -WallRoundOff * g.Length();

    /// <summary>
    /// True when settling collision <paramref name="i"/> (built at <paramref name="time"/>, not yet levelled) lies on a
    /// slope gravity presses it onto beyond round-off (<see cref="PressesBeyondRoundOff"/>), not a turning one, and its
    /// pose at the end would have the centre higher above its impact height than its speed at impact (relative to the
    /// surface) reaches, |v_in|^2 / 2|g|.
    /// </summary>
    private bool SettlesAboveItsReach(int i, double time)
    {
        ref readonly CollisionState c = ref _collision[i];
        float g = _gravity.Length();
        if (c.Straight || c.Surface.IsBody || !(g > 0f))
        {
            return false;
        }

        SurfaceFrame frame = SurfaceFrameAt(c.Surface, time);
        Vector3 local = frame.Unrotate(_gravity);
        float gn = Vector3.Dot(local, c.Normal);
        Vector3 along = local - gn * c.Normal;
        if (frame.AngularVelocity != Vector3.Zero || !PressesBeyondRoundOff(local, c.Normal) || !(along.LengthSquared() > 1e-6f * local.LengthSquared()))
        {
            return false;
        }

        return RiseAt(i, time + c.Duration, g) > c.VelocityIn.LengthSquared() / (2f * g);
    }

    /// <summary>
    /// Gravity is off during a collision while the body turns about the contact point, so its centre can rise: the
    /// take-off speed (relative to the surface) is reduced by the height the centre gains from impact to
    /// <paramref name="endTime"/>, |v'|² = |v|² - 2|g|dh, direction kept, so a bounce never adds energy (it may lose it; a
    /// centre that ends lower gains nothing back). <paramref name="accounted"/> is the rise already paid for.
    /// </summary>
    private Vector3 EnergyCorrected(int i, double endTime, Vector3 velocityOut, float accounted, out float rise)
    {
        rise = 0f;
        float g = _gravity.Length();
        if (!(g > 0f) || velocityOut == Vector3.Zero)
        {
            return velocityOut;
        }

        rise = RiseAt(i, endTime, g);
        float dh = rise - accounted;
        if (!(dh > 0f))
        {
            return velocityOut;
        }

        float speedSq = velocityOut.LengthSquared() - 2f * g * dh;
        if (!(speedSq > 0f))
        {
            return Vector3.Zero;
        }

        return velocityOut * MathF.Sqrt(speedSq / velocityOut.LengthSquared());
    }
}
