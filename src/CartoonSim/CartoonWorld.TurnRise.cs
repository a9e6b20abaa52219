using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The rise of a collision's turn: gravity is off while a collision turns the body about its contact point, so the turn
/// can carry the centre up against gravity. The energy rule pays such a rise out of the take-off (or slide) speed, but a
/// rise above what the impact speed reaches cannot be paid (that speed is at most the impact speed for r &lt;= 1): there
/// the turn is cut back, when the collision starts, to the largest part whose pose at its end has the centre no higher
/// above its impact height than |v_in|^2 / 2|g|, and the collision rebuilt for the part kept (model.md, "Decision (the
/// rise of a turn)"). A rest on a face is not cut: it turns onto the normal line, the paper's; unless the energy rule
/// made it out of a bounce or a slide whose speed the rise took back (no slow contact: its turn is cut as theirs). A rest on an edge or a
/// corner is, and also wherever its end pose would leave the collider: there the contact plane is no face, and a turn
/// that dips the body's far end below it has the push stand the body on that end, on the plane past the feature.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// The largest part (bisected to 1/4096) of colliding body <paramref name="i"/>'s turn (its take-off or slide collision
    /// just built at <paramref name="time"/>, a slide's level decision made) whose centre at the collision's end has risen
    /// no more than its impact speed reaches: 1 for the whole turn (and for a rest on a face). A rest on an edge or a corner
    /// of a static box or hull also keeps only a part whose end pose still touches the collider: a planar diamond hull
    /// landing slowly with a face 0.86 degrees off level on a thin diamond's vertex, 0.23 m beside its centre, was turned
    /// 31 degrees onto the normal line about the vertex, its far tip 0.32 m away dipped below the contact plane, and the
    /// push stood it on that tip on the plane: lifted 13.7 cm off the collider, its centre 2.24 cm up where its impact
    /// reached 1.46 cm, it fell from still at the rest's end 0.076 J/kg above its energy (soak world a0ctMhNtXOW1;
    /// Reliability/VertexRestTests). A rest on a face that <paramref name="settledByRise"/> (the energy rule made it out of
    /// a bounce or a slide) is cut as a take-off's. The collision is left as built.
    /// </summary>
    private float RisingTurnPart(int i, double time, bool settledByRise = false)
    {
        ref CollisionState c = ref _collision[i];
        float g = _gravity.Length();
        if (c.Straight || !(g > 0f))
        {
            // A straight collision does not turn.
            return 1f;
        }

        bool feature = c.Outcome == CollisionOutcome.Rest && RestsOnFeature(i, time);
        if (c.Outcome == CollisionOutcome.Rest && !feature && !settledByRise)
        {
            // (Settled by the rise, it is not: a never-rest cylinder whose bounce the rise of its planned turn took back,
            // its axis held 15 degrees into a wedge's face, was stood on its end by the rest's turn, its centre 3 cm of
            // height above its energy: soak world fBR_BOhOzUp1.)
            // A rest on a face turns onto the normal line (the paper's) and keeps its height on a slope (LevelOnSlope).
            return 1f;
        }

        double end = time + c.Duration;
        float reach = c.VelocityIn.LengthSquared() / (2f * g);
        if (!TurnEndsOutOfReach(i, end, g, reach, feature))
        {
            return 1f;
        }

        float squash = c.SquashTurnAngle, stretch = c.StretchTurnAngle;
        float lo = 0f, hi = 1f;
        for (int h = 0; h < ClearTurnHalvings; h++)
        {
            float mid = 0.5f * (lo + hi);
            c.SquashTurnAngle = squash * mid;
            c.StretchTurnAngle = stretch * mid;
            if (TurnEndsOutOfReach(i, end, g, reach, feature))
            {
                hi = mid;
            }
            else
            {
                lo = mid;
            }
        }

        // What the turn cannot help (the push along n as the body's extent along it changes) stays for the energy rule.
        c.SquashTurnAngle = squash;
        c.StretchTurnAngle = stretch;
        return lo;
    }

    /// <summary>
    /// True when colliding body <paramref name="i"/>'s pose at <paramref name="end"/> (its collision's end) has the centre
    /// higher above its impact height than <paramref name="reach"/>, or, for a rest on an edge or a corner
    /// (<paramref name="feature"/>), no longer touches the collider: the contact plane stands for the collider only at
    /// the feature, and a turn that stands the body on its own corner on that plane past the feature lifts it off.
    /// </summary>
    private bool TurnEndsOutOfReach(int i, double end, float g, float reach, bool feature)
    {
        if (RiseAt(i, end, g) > reach)
        {
            return true;
        }

        if (!feature)
        {
            return false;
        }

        CollisionPose(i, end, out TrajectoryPose pose, out _, out _);
        return ColliderDistance(i, pose, _collision[i].Surface.Index, end, out _, out _) > SupportReach;
    }

    /// <summary>
    /// True when colliding body <paramref name="i"/>'s collision (built at <paramref name="time"/>) lies on an edge or a
    /// corner of a static box or hull: its contact normal is none of the collider's faces.
    /// </summary>
    private bool RestsOnFeature(int i, double time)
    {
        ref readonly CollisionState c = ref _collision[i];
        if (c.Surface.Kind != SurfaceKind.Collider || c.Surface.IsBody || !SurfaceAlive(c.Surface) || SurfaceIsKinematic(c.Surface)
            || _colliders[c.Surface.Index].Kind == ColliderKind.HalfSpace)
        {
            return false;
        }

        return !OnFace(c.Surface, SurfaceFrameAt(c.Surface, time).Rotate(c.Normal), time);
    }

    /// <summary>
    /// Colliding body <paramref name="i"/> has just queued a pending plane at <paramref name="time"/>: the rise of its
    /// take-off collision's turn is measured again with the push out of that plane (<see cref="RiseAt"/> poses the body
    /// with its pending pushes), and where the take-off pose pushed out of it would have the centre higher above its
    /// impact height than the impact speed reaches, the turn still to come is cut back. Queued at the instant the
    /// collision began (a slide's own support as it slides into a wall), nothing of the turn has played: both angles are
    /// cut together and the collision rebuilt for the part kept, as when it began. Queued later, the turn played so far
    /// stays and only the rest is cut (<see cref="CutTurnStillToCome"/>). A turn that stands the body taller across the
    /// queued plane is pushed along the primary out of it, up a wall for a slope, and the take-off speed cannot pay that
    /// climb. True when the collision changed.
    /// </summary>
    private bool CutRisingTurnForQueuedPlane(int i, double time)
    {
        ref CollisionState c = ref _collision[i];
        if (c.Straight || c.Outcome != CollisionOutcome.TakeOff || c.Surface.IsBody || !(_gravity.Length() > 0f))
        {
            return false;
        }

        if (time != c.StartTime)
        {
            return CutTurnStillToCome(i, time);
        }

        float rising = RisingTurnPart(i, time);
        if (!(rising < 1f))
        {
            return false;
        }

        // The collision is rebuilt from the impact as BeginCollision built it (the pose at its start is the impact pose):
        // the contact point is the surface frame's origin, the body's centre, stretch and orientation are put back there.
        SurfaceFrame frame = SurfaceFrameAt(c.Surface, time);
        Double3 point = frame.Origin;
        SetCenter(i, point + frame.Rotate(c.CenterOffset));
        SetOrientation(i, frame.Unrotated ? c.OrientationAtImpact : Quaternion.Normalize(frame.Rotation * c.OrientationAtImpact));
        _stretch[i] = c.Interpolation.StretchAt(0f);
        Vector3 n = frame.Rotate(c.Normal);
        Vector3 relative = frame.Rotate(c.VelocityIn);
        Vector3 leaving = c.Interpolation.VelocityOut;
        Vector3 velocityOut = frame.Rotate(leaving);
        float planned = c.PlannedRise;
        bool reported = c.MaxSquashReported;
        bool held = c.HoldsUnderReach;
        float played = MathF.Abs(c.SquashTurnAngle) + MathF.Abs(c.StretchTurnAngle);
        Surface surface = c.Surface;
        // The part of the whole turn the collision plays now (the slot and rise cuts at its start): the whole turn is
        // what BuildCollision gives for part 1.
        BuildCollision(i, time, point, n, surface, frame, relative, CollisionOutcome.TakeOff, velocityOut);
        float whole = MathF.Abs(_collision[i].SquashTurnAngle) + MathF.Abs(_collision[i].StretchTurnAngle);
        float part = whole > 0f ? MathF.Min(played / whole, 1f) : 0f;
        BuildCollision(i, time, point, n, surface, frame, relative, CollisionOutcome.TakeOff, velocityOut, part * rising);
        ref CollisionState rebuilt = ref _collision[i];
        rebuilt.PlannedRise = planned;
        rebuilt.MaxSquashReported = reported;
        rebuilt.HoldsUnderReach = held;
        rebuilt.Interpolation = rebuilt.Interpolation with { VelocityOut = leaving };
        return true;
    }

    /// <summary>
    /// Cuts the part of colliding body <paramref name="i"/>'s turn still to come after <paramref name="time"/> (inside its
    /// take-off collision) back to the largest part (bisected to 1/4096) whose take-off pose has the centre no higher
    /// above its impact height than the impact speed reaches, the angle played so far kept: the half that is turning
    /// keeps its rate and ends sooner, or the stretch half, re-timed to end on the collision's end, starts earlier (both
    /// move <see cref="CollisionState.TurnMid"/>), so the pose at <paramref name="time"/> does not change. True when the
    /// turn was cut.
    /// </summary>
    private bool CutTurnStillToCome(int i, double time)
    {
        ref CollisionState c = ref _collision[i];
        float g = _gravity.Length();
        float tau = (float)(time - c.StartTime);
        float d = c.Duration, turnMid = c.TurnMid;
        float reach = c.VelocityIn.LengthSquared() / (2f * g);
        if (!(tau > 0f) || !(tau < d) || !(RiseAt(i, c.EndTime, g) > reach))
        {
            return false;
        }

        float squash = c.SquashTurnAngle, stretch = c.StretchTurnAngle;
        // The angles played by now, as CollisionPose turns them.
        bool inSquash = turnMid > 0f && tau < turnMid;
        float playedSquash = inSquash ? squash * tau / turnMid : squash;
        float playedStretch = inSquash ? 0f : (d > turnMid ? stretch * Math.Clamp((tau - turnMid) / (d - turnMid), 0f, 1f) : stretch);
        if (!inSquash && (stretch == 0f || playedStretch == stretch))
        {
            return false;
        }

        float lo = 0f;
        float hi = 1f;
        for (int h = 0; h < ClearTurnHalvings; h++)
        {
            float mid = 0.5f * (lo + hi);
            c.SquashTurnAngle = playedSquash + mid * (squash - playedSquash);
            c.StretchTurnAngle = playedStretch + mid * (stretch - playedStretch);
            if (RiseAt(i, c.EndTime, g) > reach)
            {
                hi = mid;
            }
            else
            {
                lo = mid;
            }
        }

        c.SquashTurnAngle = playedSquash + lo * (squash - playedSquash);
        c.StretchTurnAngle = playedStretch + lo * (stretch - playedStretch);
        if (inSquash)
        {
            // The squash half keeps its rate: it plays the angle kept by tau' = tau kept / played (no earlier than now).
            c.TurnMid = playedSquash != 0f ? MathF.Max(tau, tau * (c.SquashTurnAngle / playedSquash)) : turnMid;
        }
        else
        {
            // The stretch half plays what it has played by now and the rest kept by the end, (tau - m) / (d - m) = f: its
            // start m moves back, before the impact where more than tau / d of it is cut (the squash half's turn, all
            // played, is then whole from the start). Only poses before now (the last step's, GetPose) read the moved start.
            // All of it cut, f = 1: the start lies so far back that the stretch half's fraction is 1 from now on.
            float f = c.StretchTurnAngle != 0f ? Math.Clamp(playedStretch / c.StretchTurnAngle, 0f, 1f) : 1f;
            c.TurnMid = f < 1f ? MathF.Min((tau - f * d) / (1f - f), tau) : -float.MaxValue;
        }

        return true;
    }
}
