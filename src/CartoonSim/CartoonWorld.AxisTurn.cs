using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The axis turn at a change of mode: a body that starts to move (wakes, leaves a slide, starts a slide segment) turns
/// its principal axis onto the line it moves along at once (paper §3.2). Beside a second surface (the wall behind a body
/// standing in a corner, the wall a collision has just left) that instantaneous turn can swing part of the body into
/// it, where no search can see it coming. The turn is then cut back to the largest part that keeps the body out, and
/// the axis is held there (off its velocity) and the turn retried on the global slide grid until it clears.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Halvings of a blocked turn: the part kept is within 1/4096 of the largest that clears.</summary>
    private const int ClearTurnHalvings = 12;

    /// <summary>True when the body is free with its axis held off its velocity (<see cref="BodyFlags.HoldAxis"/>).</summary>
    internal bool HoldsAxis(BodyId body) => (_body[Resolve(body, nameof(body))].Flags & BodyFlags.HoldAxis) != 0;

    /// <summary>The world time the body's running free-flight segment started (render poses before it are blended).</summary>
    internal double FreeSegmentStart(BodyId body) => _ot[Resolve(body, nameof(body))];

    /// <summary>
    /// Tests only: free body <paramref name="body"/> takes its start turn now as a pair contact with
    /// <paramref name="partner"/> frees it (kept out of colliders and that body), its velocity and centre as they are.
    /// </summary>
    internal void TurnForStart(BodyId body, BodyId partner) =>
        AlignForStart(_lanes[0], Resolve(body, nameof(body)), _time, Resolve(partner, nameof(partner)));

    /// <summary>
    /// Tests only: free body <paramref name="body"/> holds its axis where it is now, as the pair contact's opening passes
    /// hold a free turn they would outrun (<see cref="HoldFreeTurn"/>); false when it cannot be held.
    /// </summary>
    internal bool HoldTurnNow(BodyId body) => HoldFreeTurn(Resolve(body, nameof(body)), _time);

    /// <summary>
    /// Free body <paramref name="i"/> (its state at <paramref name="time"/>) turns onto the line it starts to move along
    /// (<see cref="Alignment.AlignForStart"/>) as far as keeps it out of every collider in reach, and out of body
    /// <paramref name="partner"/> (as that body is posed now) when one is given; held (and retried) when cut short. A steep
    /// start's upright turn is also kept out of the plane its take-off lift holds it off, while the lift is on. With
    /// <paramref name="nearBodies"/> (a retry of a turn held off a body) it is kept out of every body within reach too.
    /// </summary>
    private void AlignForStart(StepLane lane, int i, double time, int partner = -1, bool nearBodies = false)
    {
        Quaternion from = OrientationOf(i);
        float sign = _sign[i];
        Quaternion aligned = from;
        float alignedSign = sign;
        Alignment.AlignForStart(ref aligned, ref alignedSign, VelocityOf(i), _gravity);
        // A steep start at its apex (a slow slide running off an edge) starts upright: turned here, where the turn is
        // kept out of colliders, rather than by the path's first instant, where nothing checks it.
        Quaternion turned = aligned;
        float turnedSign = alignedSign;
        bool steep = Alignment.TurnOntoSteepStart(ref turned, ref turnedSign, VelocityOf(i), _gravity);
        bool offBody = false;
        // Held off the plane it took off from, a steep start must not be turned into that plane either: the lift would
        // hold the turned pose out of it, and where the collider is no longer under the body when the lift ends (a box
        // leaving a slope's top along it, past the top's end) the flight goes on from the lifted centre, higher than its
        // path by the depth the turn dug (0.19 m, 1.76 J/kg, soak world fsT41Il1uRc2).
        float kept = StartTurnKept(lane, i, time, from, turned, steep && _lift[i].Active, partner, nearBodies, ref offBody);
        if (kept >= 1f)
        {
            SetOrientation(i, turned);
            _sign[i] = turnedSign;
            _body[i].Flags &= ~(BodyFlags.HoldAxis | BodyFlags.HeldOffBody);
            return;
        }

        if (steep)
        {
            // The upright turn is cut short (typically by the surface the body is leaving): part of it swings another
            // point of the body down onto that surface, held there while gravity pulls the body onto it, so the flight
            // meets the surface again at once, and the slide that follows runs off the same edge (a rigid hull sliding
            // off a hull's face at 0.59 m/s met that face, slid and left it every 1.6 ns, for ever). The body keeps the
            // ordinary start turn instead, held (the path would otherwise turn onto the lean at its first instant,
            // unchecked), and the upright turn is retried as it falls clear.
            turned = aligned;
            turnedSign = alignedSign;
            kept = StartTurnKept(lane, i, time, from, turned, false, partner, nearBodies, ref offBody);
        }

        SetOrientation(i, TurnPart(from, turned, kept));
        _sign[i] = kept > 0f ? turnedSign : sign;
        _body[i].Flags |= BodyFlags.HoldAxis;
        _body[i].Flags = offBody ? _body[i].Flags | BodyFlags.HeldOffBody : _body[i].Flags & ~BodyFlags.HeldOffBody;
    }

    /// <summary>
    /// The largest part (0 to 1) of free body <paramref name="i"/>'s start turn from <paramref name="from"/> to
    /// <paramref name="to"/> that keeps it out of every collider in reach (and, with <paramref name="liftPlane"/>, out of
    /// the plane its take-off lift holds it off), out of body <paramref name="partner"/> when one is given, and out of
    /// every body in reach with <paramref name="nearBodies"/>; <paramref name="offBody"/> is set when a body cut it.
    /// </summary>
    private float StartTurnKept(StepLane lane, int i, double time, Quaternion from, Quaternion to, bool liftPlane, int partner, bool nearBodies, ref bool offBody)
    {
        float kept = FreeTurnKept(lane, i, time, from, to);
        if (liftPlane && kept > 0f)
        {
            kept = MathF.Min(kept, LiftPlaneTurnKept(i, time, from, to));
        }

        for (int pass = 0; pass < MaxTurnKeptPasses; pass++)
        {
            float cleared = kept;
            if (partner >= 0 && kept > 0f)
            {
                // Freed from its collision by a pair contact, the body turns beside the other body of the pair, which no
                // collider query sees; grown back from its squash it usually overlaps it already, and a turn that goes
                // deeper is cut and the axis held, as against a collider. Turned freely, the middle box of a stack on a
                // moving platform (5 mm into the box below once freed), then pushed slower than the hold speed, had its
                // axis snapped by its path 0.24 degrees onto its velocity 40 us later: its 1 m wide top moved 2 mm within
                // the opening passes' 0.1 ms, read as a closing of 20.7 m/s and outrun, and the box above flew to 7 m.
                float part = BodyTurnKept(i, partner, from, TurnPart(from, to, kept));
                offBody |= part < 1f;
                kept *= part;
            }

            if (nearBodies && kept > 0f)
            {
                float part = NearBodiesTurnKept(i, time, from, TurnPart(from, to, kept));
                offBody |= part < 1f;
                kept *= part;
            }

            if (!(kept < cleared) || kept <= 0f)
            {
                return kept;
            }

            // A part cut back for a body is a pose no collider check saw: a turn that clears a collider whole can swing
            // through it part way. Cut for the bodies beside it, a cylinder's held axis retried beside the floor turned
            // part way and swung its end 1.4 cm into the floor, which the whole turn cleared by 8 mm (the 300-body ball
            // pit, body 56 at step 49). The part is checked against the colliders again, and the bodies
            // again at any part those cut, until a pass cuts nothing.
            float bodiesKept = kept;
            kept *= FreeTurnKept(lane, i, time, from, TurnPart(from, to, kept));
            if (liftPlane && kept > 0f)
            {
                kept *= LiftPlaneTurnKept(i, time, from, TurnPart(from, to, kept));
            }

            if (!(kept < bodiesKept) || kept <= 0f)
            {
                return kept;
            }
        }

        // Still cut on the last pass: no part found that every collider and body clears; the unturned pose does.
        return 0f;
    }

    /// <summary>
    /// Free body <paramref name="i"/> (its state at <paramref name="time"/>), whose velocity was just set (a pair contact's
    /// push), starts a steep path with no usable window (<see cref="Alignment.TurnOntoSteepStart"/>: a body pushed level
    /// along a support is at its apex): its axis turns onto that path's start lean now, as far as keeps it out of every
    /// collider in reach, held (and retried) when cut short. Any other start is left to the path, unchanged.
    /// </summary>
    private void SeatSteepStart(StepLane lane, int i, double time)
    {
        if (_body[i].Mode != BodyMode.FreeSpace || (_body[i].Flags & BodyFlags.HoldAxis) != 0)
        {
            return;
        }

        if (!Alignment.StartsNearSteepApex(VelocityOf(i), _gravity))
        {
            return;
        }

        if (TouchesCollider(lane, i, time))
        {
            // Pushed along a collider it touches (its velocity into it taken out: KeepOutOfColliders), the body is on
            // that surface, not falling from an apex: standing upright, or leaning as a steep fall does, would swing it
            // into the surface and into the body that pushed it (a wide box freed on a moving platform leaned its top
            // into the box above at 3 m/s, and the push out of that threw the box up). Its axis is held.
            _body[i].Flags |= BodyFlags.HoldAxis;
            return;
        }

        Quaternion from = OrientationOf(i);
        Quaternion turned = from;
        float turnedSign = _sign[i];
        if (!Alignment.TurnOntoSteepStart(ref turned, ref turnedSign, VelocityOf(i), _gravity))
        {
            return;
        }

        float kept = FreeTurnKept(lane, i, time, from, turned);
        if (kept >= 1f)
        {
            SetOrientation(i, turned);
            _sign[i] = turnedSign;
            return;
        }

        if (kept > 0f)
        {
            SetOrientation(i, Quaternion.Normalize(Quaternion.Slerp(from, turned, kept)));
            _sign[i] = turnedSign;
        }

        _body[i].Flags |= BodyFlags.HoldAxis;
    }

    /// <summary>True when a collider lies within <see cref="BackedDistance"/> of free body <paramref name="i"/>'s pose at <paramref name="time"/>.</summary>
    private bool TouchesCollider(StepLane lane, int i, double time)
    {
        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        int candidates = GatherCandidates(lane, LocalBounds(i, pose).Expand(BackedDistance));
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (Touches(i, c) && ColliderDistance(i, pose, c, time, out _, out _) < BackedDistance)
            {
                return true;
            }
        }

        return false;
    }

    /// <summary>
    /// The largest part (0 to 1) of the turn from <paramref name="from"/> to <paramref name="to"/> that leaves free body
    /// <paramref name="i"/>'s pose at <paramref name="time"/> no deeper in any collider than the unturned pose is (nor
    /// below a tenth of the contact tolerance).
    /// </summary>
    private float FreeTurnKept(StepLane lane, int i, double time, Quaternion from, Quaternion to)
    {
        float reach = _body[i].BoundingRadius * MathF.Max(1f, _stretch[i]);
        // A turn that moves no point of the body by more than a tenth of the tolerance cannot carry it in: no query.
        if (_colliderCount == 0 || !((Alignment.PrincipalAxis(to) - Alignment.PrincipalAxis(from)).Length() * reach > 0.1f * ContactTolerance))
        {
            return 1f;
        }

        Double3 center = CenterOf(i);
        Vector3 p = center.ToVector3();
        float extent = reach + 4f * ContactTolerance + BoundsSlack(p);
        int candidates = GatherCandidates(lane, new Aabb(p - new Vector3(extent), p + new Vector3(extent)));
        Vector3 scale = Stretch.Scale(_stretch[i], _deformation);
        float kept = 1f;
        // A part cut back for one collider is a pose no collider checked before it saw: each is checked again at the new
        // part until a whole pass cuts nothing. Checked once each in turn, a box held upright beside a wall and the floor
        // kept the whole turn for the floor (3.8 mm clear) and was then cut back for the wall to a part that swung its
        // corner 2.2 cm into the floor (the 200-body crowd, body 78 at step 65).
        for (int pass = 0; pass < MaxTurnKeptPasses; pass++)
        {
            bool cut = false;
            for (int k = 0; k < candidates; k++)
            {
                int c = lane.Candidates[k];
                if (!Touches(i, c) || OutOfReach(c, center, reach, 2f * ContactTolerance))
                {
                    continue;
                }

                float floor = MathF.Min(FreeTurnDistance(i, time, c, center, scale, from), 0f) - 0.1f * ContactTolerance;
                if (!(FreeTurnDistance(i, time, c, center, scale, TurnPart(from, to, kept)) < floor))
                {
                    continue;
                }

                // The part kept so far swings the body into this collider: halve back to the largest part that does not.
                float lo = 0f, hi = kept;
                for (int h = 0; h < ClearTurnHalvings; h++)
                {
                    float mid = 0.5f * (lo + hi);
                    if (FreeTurnDistance(i, time, c, center, scale, TurnPart(from, to, mid)) < floor)
                    {
                        hi = mid;
                    }
                    else
                    {
                        lo = mid;
                    }
                }

                kept = lo;
                cut = true;
            }

            if (!cut || kept <= 0f)
            {
                return kept;
            }
        }

        // Still cut on the last pass: no part found that every collider clears; the unturned pose does.
        return 0f;
    }

    /// <summary>Passes over the colliders in reach after which a turn still being cut back is not turned at all.</summary>
    private const int MaxTurnKeptPasses = 4;

    /// <summary>
    /// The largest part (0 to 1) of the turn from <paramref name="from"/> to <paramref name="to"/> that leaves free body
    /// <paramref name="i"/>'s pose (at its centre, time <paramref name="time"/>) no deeper below the plane of its take-off
    /// lift than the unturned pose is (nor below a tenth of the contact tolerance). The lift must be active.
    /// </summary>
    private float LiftPlaneTurnKept(int i, double time, Quaternion from, Quaternion to)
    {
        Double3 center = CenterOf(i);
        Vector3 scale = Stretch.Scale(_stretch[i], _deformation);
        float ceiling = MathF.Max(LiftPlaneDepth(i, time, center, scale, from), 0f) + 0.1f * ContactTolerance;
        if (!(LiftPlaneDepth(i, time, center, scale, to) > ceiling))
        {
            return 1f;
        }

        float lo = 0f, hi = 1f;
        for (int h = 0; h < ClearTurnHalvings; h++)
        {
            float mid = 0.5f * (lo + hi);
            if (LiftPlaneDepth(i, time, center, scale, TurnPart(from, to, mid)) > ceiling)
            {
                hi = mid;
            }
            else
            {
                lo = mid;
            }
        }

        return lo;
    }

    /// <summary>How far body <paramref name="i"/> posed at <paramref name="center"/> with orientation <paramref name="q"/> lies below its take-off lift's plane at <paramref name="time"/> (m, 0 when clear).</summary>
    private float LiftPlaneDepth(int i, double time, Double3 center, Vector3 scale, Quaternion q) =>
        LiftHeight(i, center, Affine.FromRotationScale(q, scale, Vector3.Zero), time, out _);

    /// <summary>
    /// The largest part (0 to 1) of the turn from <paramref name="from"/> to <paramref name="to"/> that leaves free body
    /// <paramref name="i"/>'s pose no deeper in body <paramref name="j"/> (as it is posed now) than the unturned pose is
    /// (nor below a tenth of the contact tolerance).
    /// </summary>
    private float BodyTurnKept(int i, int j, Quaternion from, Quaternion to) =>
        BodyTurnKept(i, j, new TrajectoryPose { Center = CenterOf(j), Local = LocalPoseOf(j) }, from, to);

    /// <summary>
    /// The largest part (0 to 1) of the turn from <paramref name="from"/> to <paramref name="to"/> that leaves free body
    /// <paramref name="i"/>'s pose no deeper in body <paramref name="j"/> posed at <paramref name="other"/> than the
    /// unturned pose is (nor below a tenth of the contact tolerance).
    /// </summary>
    private float BodyTurnKept(int i, int j, in TrajectoryPose other, Quaternion from, Quaternion to)
    {
        float reach = _body[i].BoundingRadius * MathF.Max(1f, _stretch[i]);
        // A turn that moves no point of the body by more than a tenth of the tolerance cannot carry it in: no query.
        if (!((Alignment.PrincipalAxis(to) - Alignment.PrincipalAxis(from)).Length() * reach > 0.1f * ContactTolerance))
        {
            return 1f;
        }

        Double3 center = CenterOf(i);
        Vector3 scale = Stretch.Scale(_stretch[i], _deformation);
        float floor = MathF.Min(BodyTurnDistance(i, center, scale, from, j, other), 0f) - 0.1f * ContactTolerance;
        if (!(BodyTurnDistance(i, center, scale, to, j, other) < floor))
        {
            return 1f;
        }

        // The whole turn swings the body into the other: halve back to the largest part that does not.
        float lo = 0f, hi = 1f;
        for (int h = 0; h < ClearTurnHalvings; h++)
        {
            float mid = 0.5f * (lo + hi);
            if (BodyTurnDistance(i, center, scale, TurnPart(from, to, mid), j, other) < floor)
            {
                hi = mid;
            }
            else
            {
                lo = mid;
            }
        }

        return lo;
    }

    /// <summary>
    /// The largest part (0 to 1) of the turn from <paramref name="from"/> to <paramref name="to"/> that leaves free body
    /// <paramref name="i"/>'s pose no deeper than unturned in any body within reach that it may touch (each as posed
    /// at <paramref name="time"/>): a held axis retried on the grid turns beside whatever body it was held off, which no
    /// collider query sees.
    /// </summary>
    private float NearBodiesTurnKept(int i, double time, Quaternion from, Quaternion to)
    {
        float kept = 1f;
        if (!_bodyContacts)
        {
            return kept;
        }

        float reach = _body[i].BoundingRadius * MathF.Max(1f, _stretch[i]) + 4f * ContactTolerance;
        Double3 center = CenterOf(i);
        for (int j = 0; j < _bodyHighWater && kept > 0f; j++)
        {
            if (j == i || !_bodySlots[j].Alive || !BodiesTouch(i, j))
            {
                continue;
            }

            float far = reach + _body[j].BoundingRadius * KeptMaxScale(j);
            if ((CenterOf(j) - center).LengthSquared() > (double)far * far)
            {
                continue;
            }

            // Each as a support sees it: a resting body where its support carries it, a squashing one in its squash.
            BodySupportPose(j, time, out Double3 at, out _, out Affine local);
            kept *= BodyTurnKept(i, j, new TrajectoryPose { Center = at, Local = local }, from, TurnPart(from, to, kept));
        }

        return kept;
    }

    /// <summary>Body <paramref name="i"/>'s distance from body <paramref name="j"/> (posed at <paramref name="other"/>) when posed at <paramref name="center"/> with orientation <paramref name="q"/>.</summary>
    private float BodyTurnDistance(int i, Double3 center, Vector3 scale, Quaternion q, int j, in TrajectoryPose other)
    {
        var pose = new TrajectoryPose { Center = center, Local = Affine.FromRotationScale(q, scale, Vector3.Zero) };
        return BodyDistance(i, pose, j, other, out _, out _);
    }

    /// <summary>The orientation the part <paramref name="part"/> of the way from <paramref name="from"/> to <paramref name="to"/> (the ends exactly).</summary>
    private static Quaternion TurnPart(Quaternion from, Quaternion to, float part) =>
        part >= 1f ? to : part > 0f ? Quaternion.Normalize(Quaternion.Slerp(from, to, part)) : from;

    /// <summary>Body <paramref name="i"/>'s distance from collider <paramref name="c"/> at <paramref name="time"/> posed at <paramref name="center"/> with orientation <paramref name="q"/>.</summary>
    private float FreeTurnDistance(int i, double time, int c, Double3 center, Vector3 scale, Quaternion q)
    {
        var pose = new TrajectoryPose { Center = center, Local = Affine.FromRotationScale(q, scale, Vector3.Zero) };
        return ColliderDistance(i, pose, c, time, out _, out _);
    }
}
