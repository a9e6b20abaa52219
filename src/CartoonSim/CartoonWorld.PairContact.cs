using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// A pair of bodies whose time-of-impact search makes no progress (touching without closing or leaving, overlapping,
/// or hitting again and again at the same place while both squash against other things) becomes a contact that is
/// resolved at once instead of stopping both bodies: a body pressed by gravity onto a resting body rests on it; any other
/// pair is taken out of its collisions, pushed apart to the contact skin (by inverse mass) and given an impulse in the
/// centre-of-mass frame that leaves them separating at no less than the push floor (momentum is conserved).
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Hits of one pair within one island step after which the pair is resolved as a contact.</summary>
    private const int StuckPairHits = 3;

    private byte[] _pairHits = new byte[16];

    /// <summary>
    /// Resolves the stuck pair <paramref name="a"/>, <paramref name="b"/> at <paramref name="time"/> (both states are
    /// there). With <paramref name="bStill"/> body B waits or has stopped: its state is at its own clock (where A's search
    /// held it still), A is pushed clear of that pose alone, A leaves it at no less than the push floor, and B takes the
    /// opposite impulse of the pair's exchange at its own clock (what leaves their velocities opening at the push floor, so
    /// that part conserves momentum; what more A needs to leave B's held pose is A's alone), unless a collider backs B on
    /// the side it is pushed to (that collider takes the push, as for any backed body). Returns false, changing nothing, when A is
    /// held still and A is backed by a collider on the far side: neither can give way now.
    /// </summary>
    private bool ResolvePairContact(StepLane lane, int a, int b, double time, bool bStill = false)
    {
        double timeB = bStill ? _loopClock[b] : time;
        // Touching as they fall together, by their stretch alone: they fly on undeformed, and nothing is exchanged.
        if (!bStill && TryFallTogether(lane, a, b, time))
        {
            return true;
        }

        var held = new BodyPair { World = this, BodyA = a, BodyB = b, A = MakeBodyPath(a, time, false), B = MakeBodyPath(b, timeB, bStill) };
        float d = held.Distance(0.0, out Double3 point, out Vector3 n);
        if (_deformation == DeformationMode.Planar)
        {
            n.Z = 0f;
        }

        if (!(n.LengthSquared() > 0.5f))
        {
            n = _deformation == DeformationMode.Planar ? Vector3.UnitX : Vector3.UnitY;
        }

        n = Vector3.Normalize(n);

        // A body squashing on a support, in a collision that ends at rest, that the push would press onto that support
        // ends its collision now, at rest: the support then takes the push (below), and the other may rest on it.
        if (!bStill && (SettleForContact(lane, a, time, n) | SettleForContact(lane, b, time, -n)))
        {
            return ResolvePairContact(lane, a, b, time);
        }

        // Pressed together by gravity onto a body that rests: the upper one rests on it (the lower one's support takes it).
        if (TryRestOnBody(lane, a, b, time, point, n, d) || (!bStill && TryRestOnBody(lane, b, a, time, point, -n, d)))
        {
            return true;
        }

        // A resting body the push would press onto its support (a stack under a body that touches it from above) stays at
        // rest: its support takes the push, and the other alone leaves. It is resolved as B, held where it rests. So does a
        // resting or sliding body when the pair is not closing (see HeldBySupport): freed, a ball sliding
        // on the floor under one pressing on it at no speed met the floor at once at no speed, slid again, and the pair
        // was resolved again at the same instant until its event budget ran out (a closing pair still frees a body that
        // slides deformed on a collider: the hit is shared as between free bodies). A body sliding undeformed (on a body,
        // or picked up by a moving collider) is held as a resting one is, closing or not: freed, a box sliding on a
        // platform under a ball struck onto it met the platform at once and slid again, every round of the ball's rattle.
        bool closingPair = Vector3.Dot(VelocityOf(a) - VelocityOf(b), n) < 0f;
        bool holdB = !bStill && HeldBySupport(lane, b, a, time, -n, closingPair);
        if (!bStill && !holdB && HeldBySupport(lane, a, b, time, n, closingPair))
        {
            return ResolvePairContact(lane, b, a, time);
        }

        // A body held against a collider on the side it would be pushed to (a body squeezed between a floor and one
        // landing on it) does not give way: that collider takes the push, and the other body alone leaves. So does a still
        // B (at its own clock): freed, a B squashing into a wall jumped at that clock to its free pose, stretched along
        // its new velocity, into a body beside it that had stopped too, and no search sees a pair of which neither body
        // is active (a crowd's published poses overlapped by 8.6 mm).
        bool backedA = Backed(lane, a, time, n);
        bool backedB = holdB || Backed(lane, b, timeB, -n);
        if (bStill && backedA)
        {
            return false;
        }

        // Struck toward a body its support holds (resting, or sliding undeformed, pressed onto that support), a body is
        // backed by that support (BodyBacking.cs): it moves with the held body along the push, and the other alone leaves,
        // at the push floor. Shared as between free bodies, a light ball between a box landing on it and a box sliding on
        // a platform was struck back and forth dozens of times at one instant (an inelastic collapse).
        int heldUnderA = -1, heldUnderB = -1;
        if (closingPair && !backedA && !backedB && !bStill)
        {
            if (BackedByHeldBody(a, b, time, n, out heldUnderA))
            {
                backedA = true;
            }
            else if (BackedByHeldBody(b, a, time, -n, out heldUnderB))
            {
                backedB = true;
            }
        }

        // A backed body squashing against a wall it is pushed into keeps its collision (the wall takes the push, the other
        // alone leaves): freed, its pose would jump to free flight, stretched along its velocity, into that wall. Not
        // against a support (the stacking rules' case: kept on a floor, a body under a stack was hit again and again) nor
        // when both are backed (both take a share of the push).
        // Nor when its squash's turn swings it toward the other body much faster than it moves (SwingsToward): the
        // opening passes would read that swing as closing and throw the other off at its speed.
        bool keepA = backedA && !backedB && SquashesIntoWall(a, time, n) && !SwingsToward(a, time, n);
        bool keepB = !holdB && backedB && !backedA && SquashesIntoWall(b, timeB, -n) && !SwingsToward(b, timeB, -n);
        // A free body's stretch before its speed changes: held, its axis keeps it and relaxes (RelaxHeldStretch).
        float stretchA = StretchBeforePairContact(a);
        float stretchB = StretchBeforePairContact(b);
        if (!keepA)
        {
            FreeForContact(lane, a, time, b);
        }

        if (!holdB && !keepB)
        {
            FreeForContact(lane, b, timeB, a);
        }

        bool fixedB = bStill || holdB;
        float ma = _body[a].Mass;
        float mb = _body[b].Mass;
        float total = ma + mb;
        float wa = mb / total;
        float wb = ma / total;
        if (backedA != backedB)
        {
            wa = backedA ? 0f : 1f;
            wb = 1f - wa;
        }

        // Squeezed between the other body and a third one it touches nearly head-on (SqueezedByFacingBody), a body is
        // pushed apart from the other by moving the other, as far as the other has room before a body it faces
        // (RoomAlong); the squeezed one takes only the rest. Moved by its share of the push, a box between two balls on the
        // floor was pushed into the skin of the one behind it, resolved against that one, pushed back into the first, and
        // so on at one instant (dozens of pair contacts). Given the whole push regardless, a ball in the 200-body crowd was
        // carried 16 mm into a ball 4 mm beside it, 30 degrees off the push, and that ball was then handed between it and a
        // third at one instant until its budget ran out, 0.37 mm into the third. Both squeezed, each is pushed by its share
        // as before. The velocities are exchanged as between free bodies (momentum is kept); only the positional push is
        // moved off the squeezed body.
        bool byRoom = backedA == backedB && !fixedB;
        Vector3 va = VelocityOf(a);
        Vector3 vb = VelocityOf(b);
        if (heldUnderA >= 0)
        {
            va -= Vector3.Dot(va - VelocityOf(heldUnderA), n) * n;
        }
        else if (heldUnderB >= 0)
        {
            vb -= Vector3.Dot(vb - VelocityOf(heldUnderB), n) * n;
        }

        float rate = Vector3.Dot(va - vb, n);
        float e = PairRestitution(_body[a].Style.Restitution, _body[b].Style.Restitution);
        if (heldUnderA >= 0 || heldUnderB >= 0)
        {
            // The squeezed body's round trips between them at one instant would take the approach out, hit by hit.
            e = 0f;
        }

        // Equal and opposite impulses along n: m_a (wa dv) = m_b (wb dv) = m_a m_b dv / (m_a + m_b).
        float dv = MathF.Max(rate < 0f ? -e * rate : rate, MinPushSpeed) - rate;
        // What B takes: the exchange that leaves the pair's velocities opening at the floor. A body held still (at its own
        // clock) does not move away at its velocity before then, so A alone leaves its pose, by no reaction on B: B's
        // velocity already leaves A, and a reaction each time added to it without bound (a ball squeezed between a body
        // sliding on the floor and one held still above it, resolved against each in turn at one instant, sent the one
        // above off at 18 m/s).
        float exchange = dv;
        if (fixedB)
        {
            // B is held where it is (until its clock comes, or at rest): A must leave that pose itself.
            dv = MathF.Max(dv, (MinPushSpeed - Vector3.Dot(va, n)) / wa);
        }

        SetVelocityState(a, va + (wa * dv) * n);
        KeepOutOfColliders(lane, a, time, va);
        RebaseFree(a, time);
        SeatSteepStart(lane, a, time);
        if (!holdB)
        {
            SetVelocityState(b, vb - (wb * exchange) * n);
            KeepOutOfColliders(lane, b, timeB, vb);
            RebaseFree(b, timeB);
            SeatSteepStart(lane, b, timeB);
        }
        // The fastest the passes below may leave the centres opening along their normal: the exchange's own opening (the
        // approach reversed by restitution, an opening kept, at least the push floor) and one push floor more. They outrun the shapes' own turn
        // and stretch; a turn is no impact, and speed given to outrun it is energy the meeting never had (two rigid boxes
        // meeting level at their apex at 1 m/s, restitution 0, their axes swinging round the apex of so slow a path,
        // were thrown 5.2 m/s apart).
        float meeting = MathF.Max(rate < 0f ? -e * rate : rate, MinPushSpeed) + MinPushSpeed;
        // Free flight poses the bodies for their new velocities (stretched along and turned toward them): measured as the
        // time-of-impact search sees them, the pair is pushed apart into the contact skin and must open at no less than
        // the push floor with the shapes' turn and stretch counted, or the same search stops at the same instant again.
        bool heldHere = false;
        for (int pass = 0; pass < 4; pass++)
        {
            var pair = new BodyPair { World = this, BodyA = a, BodyB = b, A = MakeBodyPath(a, time, false), B = MakeBodyPath(b, timeB, bStill) };
            d = pair.Distance(0.0, out point, out Vector3 m);
            if (_deformation == DeformationMode.Planar)
            {
                m.Z = 0f;
            }

            if (!(m.LengthSquared() > 0.5f))
            {
                m = n;
            }

            m = Vector3.Normalize(m);
            bool moved = false;
            if (d < 0.5f * ContactTolerance)
            {
                // Apart to the middle of the contact skin, each by the other's share of the mass (the centre of mass stays
                // where it was); only A when B is held still.
                float push = 0.5f * ContactTolerance - d;
                float pushA = fixedB ? push : wa * push;
                float pushB = wb * push;
                if (byRoom)
                {
                    bool squeezedA = SqueezedByFacingBody(a, b, time, m);
                    bool squeezedB = SqueezedByFacingBody(b, a, time, -m);
                    if (squeezedA != squeezedB)
                    {
                        float room = squeezedA ? RoomAlong(b, a, time, -m, push) : RoomAlong(a, b, time, m, push);
                        pushA = squeezedA ? push - room : room;
                        pushB = push - pushA;
                    }
                }

                SetCenter(a, CenterOf(a) + ClearPush(lane, a, time, pushA * m));
                if (!fixedB)
                {
                    SetCenter(b, CenterOf(b) + ClearPush(lane, b, timeB, -pushB * m));
                }

                RebaseFree(a, time);
                if (!holdB)
                {
                    RebaseFree(b, timeB);
                }

                moved = true;
                pair = new BodyPair { World = this, BodyA = a, BodyB = b, A = MakeBodyPath(a, time, false), B = MakeBodyPath(b, timeB, bStill) };
            }

            // The shapes' part of the opening is a forward difference: a pose that jumps within its 1e-4 s reads as a
            // closing of any speed, which no velocity should be given to outrun. The pair's motion bound (centres
            // exactly, the shapes' turn and stretch bounded as the time-of-impact search bounds them) is the fastest it
            // can close by motion: counted no faster, the pass adds at most that bound plus the push floor. (Over the
            // first 1e-4 s the bound counts the axis's whole turn onto a new velocity, so it is loose.)
            float opening = MathF.Max(pair.ApproachRate(m, 0.0), -pair.MaxApproach(m, 0.0, OpeningWindow) / (float)OpeningWindow);
            // Nor faster than the shapes can move at all (docs/model.md, the pair contact's opening): the centres' part
            // exactly, each free shape's part at most its own turn and stretch rate bound. A reading beyond that is a
            // jump of a pose (a forward-sign flip decided by round-off at a start 90 degrees off the new velocity), and
            // outrunning it fed the passes (the velocity one set turned the axis, the next read 639 m/s).
            opening = MathF.Max(opening, Vector3.Dot(pair.A.CenterVelocity(0.0) - pair.B.CenterVelocity(0.0), m) - ShapeSpeedBound(pair.A) - ShapeSpeedBound(pair.B));

            if (!(opening < MinPushSpeed))
            {
                if (!moved)
                {
                    break;
                }

                continue;
            }

            float more = (MinPushSpeed - opening) * 1.01f + 1e-4f;
            // A pair still well clear of the contact skin over the window its opening is read over is given at most the
            // push floor: the time-of-impact search makes progress from there. A body freed next to one at rest, its
            // free pose turned at once onto the push floor's velocity, stood 5.2 cm clear; the turn read as 6.5 m/s of
            // closing and the pass threw it up at 6.6 m/s, an energy gain (docs/model.md, "Decision (a pair contact
            // left apart)"). (Given nothing, a crowd's bodies met 1.5 mm deep.)
            if (!moved && d + MathF.Min(opening, 0f) * (float)OpeningWindow > ClearOfContact)
            {
                more = MathF.Min(more, MinPushSpeed);
            }
            va = VelocityOf(a);
            vb = VelocityOf(b);
            // Outrun, a free shape's own turn would leave the centres opening faster than that: the free body's axis is
            // held instead (retried on the grid, kept out of the bodies beside it), and the pass reads again. (A body
            // that cannot be held, squashing or already held, is outrun as before.) The pass opens the centres by `more`
            // (A's share and B's add up to it; A alone takes it against a B held still). A pass that adds no more than
            // the push floor (a pair left clear of the skin) outruns nothing: its turn is the free pose's own, and held
            // there a freed box kept the part of its start turn it had reached and rested on one edge 20 degrees off
            // upright; in the 200-body crowd a box freed from its slide 1.2 cm below another, held tilted, later stood
            // 0.34 mm in the floor when a pair contact changed its speed, and so its stretch along that tilted axis.
            float after = Vector3.Dot(va - vb, m) + more;
            if (more > MinPushSpeed && after > meeting && (HoldFreeTurn(a, time) | (!holdB && !bStill && HoldFreeTurn(b, timeB))))
            {
                heldHere = true;
                continue;
            }

            // Held, and still outrun past that: what closes is the shape of a body that cannot be held (a squash kept in
            // its collision), which no speed given to the free body outruns either. The pass adds only what brings the
            // centres to that opening (at least the push floor), and the time-of-impact search meets the pair again if the
            // squash goes on closing: outrun, in the 300-body ball pit a body kept squashing struck a free one at 1.9 m/s
            // and the passes threw the free one off at 63 m/s.
            if (heldHere && more > MinPushSpeed && after > meeting)
            {
                more = MathF.Max(MinPushSpeed, meeting - Vector3.Dot(va - vb, m));
            }

            SetVelocityState(a, va + ((fixedB ? 1f : wa) * more) * m);
            RebaseFree(a, time);
            if (!holdB)
            {
                // A still B takes no reaction: with its pose held, what is read closing is A's own motion and shape (its
                // axis swinging onto its new velocity), and what more A needs to leave that pose is A's alone, as in the
                // exchange above. Given the opposite impulse, in the 300-body ball pit a fast lagging body handed between
                // two held bodies at one instant, each of its reversals swinging its stretched axis back toward the one it
                // left, threw one of them off at 170 m/s.
                if (!bStill)
                {
                    SetVelocityState(b, vb - (wb * more) * m);
                }

                RebaseFree(b, timeB);
            }
        }

        // Pushed apart, and stretched along its new velocity, a free body can reach into a collider beside it (a ball
        // pushed off another back toward the wall it squashed against, 1.9 cm through it): it is held out of it as a
        // body the game pushes is. The pair's search then starts from where it is held (overlapping, they are resolved
        // again, the body backed by that collider).
        RelaxHeldStretch(lane, a, time, stretchA);
        if (!holdB)
        {
            RelaxHeldStretch(lane, b, timeB, stretchB);
        }

        PushFreeOutOfColliders(lane, a, time);
        if (!holdB)
        {
            PushFreeOutOfColliders(lane, b, timeB);
        }

        float closing = MathF.Max(-rate, 0f);
        lane.Push(new CartoonEvent(CartoonEventKind.Impact, Handle(a), default, time, point.ToVector3(), n, closing, Handle(b)));
        lane.Push(new CartoonEvent(CartoonEventKind.Impact, Handle(b), default, timeB, point.ToVector3(), -n, closing, Handle(a)));
        return true;
    }

    /// <summary>
    /// Moving body <paramref name="a"/> (its state at <paramref name="time"/>), refused a pair contact against body
    /// <paramref name="b"/> held still at its own clock (a collider backs <paramref name="a"/> on the far side), is pushed
    /// out of <paramref name="b"/>'s pose to the middle of the contact skin along their normal, as far as colliders allow
    /// (<see cref="ClearPush"/>), its velocity kept; a slide is left for free flight first (its pose is its own state's).
    /// A colliding body is left as it is: freed, its squash would jump to its free pose. True when it moved.
    /// </summary>
    private bool SeparateFromStill(StepLane lane, int a, int b, double time)
    {
        if (_body[a].Mode is not (BodyMode.FreeSpace or BodyMode.Slide))
        {
            return false;
        }

        var pair = new BodyPair { World = this, BodyA = a, BodyB = b, A = MakeBodyPath(a, time, false), B = MakeBodyPath(b, _loopClock[b], true) };
        float d = pair.Distance(0.0, out _, out Vector3 m);
        if (_deformation == DeformationMode.Planar)
        {
            m.Z = 0f;
        }

        if (!(d < -TimeOfImpact.Slack) || !(m.LengthSquared() > 0.5f))
        {
            return false;
        }

        if (_body[a].Mode == BodyMode.Slide)
        {
            EndSlideToFree(lane, a, time);
        }

        m = Vector3.Normalize(m);
        SetCenter(a, CenterOf(a) + ClearPush(lane, a, time, (0.5f * ContactTolerance - d) * m));
        RebaseFree(a, time);
        return true;
    }

    /// <summary>
    /// Holds free body <paramref name="i"/>'s axis where it is (its state at <paramref name="time"/>), as a turn cut for a
    /// body is held: retried on the grid, kept out of the bodies within reach. False when it is not free, already holds
    /// its axis or relaxes a squash.
    /// </summary>
    private bool HoldFreeTurn(int i, double time)
    {
        ref BodyState b = ref _body[i];
        if (b.Mode != BodyMode.FreeSpace || (b.Flags & BodyFlags.HoldAxis) != 0 || _relax[i].Active)
        {
            return false;
        }

        b.Flags |= BodyFlags.HoldAxis | BodyFlags.HeldOffBody;
        RebaseFree(i, time);
        return true;
    }

    /// <summary>
    /// How fast (m/s) any point of <paramref name="path"/>'s shape can move about its centre: 0 held still,
    /// <see cref="FreeTrajectory.MaxShapeSpeed"/> in free flight, unbounded otherwise (a squash or a slide's turn is not
    /// bounded here: such a body's part of the opening is taken as read).
    /// </summary>
    private static float ShapeSpeedBound(in BodyPath path) =>
        path.Still ? 0f : path.Mode == BodyMode.FreeSpace ? path.Free.MaxShapeSpeed : float.PositiveInfinity;

    /// <summary>
    /// How far apart (m) a pair contact's bodies must stay over <see cref="OpeningWindow"/>, as posed for their new
    /// velocities, to be given no more than the push floor by a pass: a hundred contact skins, so the search's next
    /// time of impact is a real one.
    /// </summary>
    private const float ClearOfContact = 1e-3f;

    /// <summary>The interval (s) of the forward difference in <see cref="BodyPair.ApproachRate"/>, over which the pair contact bounds the opening it reads.</summary>
    private const double OpeningWindow = 1e-4;

    /// <summary>
    /// Free body <paramref name="i"/> (its state at <paramref name="time"/>) is pushed out of any collider its pose
    /// overlaps that does not hold it up (see <see cref="HoldsUp"/>), along that collider's separating normal. Off a
    /// support it is not pushed, as a freed body is not lifted (<see cref="HoldOffLeftCollider"/>): the stacking rules
    /// own a push onto a support (pushed up out of the floor, a box under a sphere was hit again and again).
    /// </summary>
    private void PushFreeOutOfColliders(StepLane lane, int i, double time)
    {
        if (_colliderCount == 0 || _body[i].Mode != BodyMode.FreeSpace)
        {
            return;
        }

        bool moved = false;
        for (int pass = 0; pass < 4; pass++)
        {
            var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
            int candidates = GatherCandidates(lane, LocalBounds(i, pose).Expand(ContactTolerance));
            bool any = false;
            for (int k = 0; k < candidates; k++)
            {
                int c = lane.Candidates[k];
                if (!Touches(i, c))
                {
                    continue;
                }

                float d = ColliderDistanceInPlane(i, pose, c, time, out Vector3 normal);

                if (!(d < 0f) || !(normal.LengthSquared() > 0.5f) || HoldsUp(normal))
                {
                    continue;
                }

                // To the middle of the contact skin, as a body the game places is.
                pose.Center = pose.Center - (d - 0.5f * ContactTolerance) * Vector3.Normalize(normal);
                any = true;
            }

            if (!any)
            {
                break;
            }

            SetCenter(i, pose.Center);
            moved = true;
        }

        if (moved)
        {
            RebaseFree(i, time);
        }
    }

    /// <summary>
    /// The part of the push apart <paramref name="delta"/> (m, world) that body <paramref name="i"/> (its state at
    /// <paramref name="time"/>) can take without being carried into a collider: along each collider's normal it moves
    /// toward it no further than the middle of the contact skin, and not at all into one it already reaches into, unless
    /// the push meets it at a grazing angle. When both bodies are backed each takes its share of the push along their
    /// normal: a crowd's ball sliding on the floor,
    /// pressed by one squashing against a wall above it, was pushed partly down, 1.6 cm into the floor over a few
    /// resolutions at one instant, and flew on inside it (a support is not pushed out of afterwards, see
    /// <see cref="PushFreeOutOfColliders"/>).
    /// </summary>
    private Vector3 ClearPush(StepLane lane, int i, double time, Vector3 delta)
    {
        if (_colliderCount == 0)
        {
            return delta;
        }

        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        int candidates = GatherCandidates(lane, LocalBounds(i, pose).Expand(delta.Length() + BackedDistance));
        bool posed = false;
        TrajectoryPose path = default;
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (!Touches(i, c))
            {
                continue;
            }

            float d = ColliderDistanceInPlane(i, pose, c, time, out Vector3 normal);

            if (!(normal.LengthSquared() > 0.5f))
            {
                continue;
            }

            normal = Vector3.Normalize(normal);
            float room = MathF.Max(d - 0.5f * ContactTolerance, 0f);
            float into = -Vector3.Dot(delta, normal);
            // A push at a grazing angle into a wall is left whole: the pair must still part along their normal (the
            // limit, 17 degrees, is where the 200-body crowd keeps its bodies apart: at 9 it overlapped 6 cm), and the
            // body is pushed out of the wall afterwards (PushFreeOutOfColliders).
            if (into > room && into > GrazingPush * delta.Length())
            {
                delta += (into - room) * normal;
                continue;
            }

            if (!(into > room) || !HoldsUp(normal))
            {
                continue;
            }

            // Nothing pushes a body out of a support afterwards, so a support takes the part of a grazing push that
            // would leave the body deeper in it than the bound on penetration the contacts keep: left whole, a ball
            // squashing on the floor, rising, was pushed along a normal 1.6 degrees below level by a neighbour 1 cm into
            // it, 0.17 mm into the floor, and the step ended there (the 200-body crowd with the steep-apex turn, body 26
            // at step 31); another met the floor from inside at once and slid, its rise lost. A push that leaves the
            // body within the bound is left whole (the search meets the support there at once).
            // The room is measured at the pose the body flies on from here (its free path's): a ball freed from rest
            // leaves stretched along its new velocity, narrower, its lowest point a little off the table, and held
            // back by its stored pose it fell that gap after a neighbour's push and bounced off the table at 0.16 m/s.
            if (!posed)
            {
                path = PathPose(i, time);
                posed = true;
            }

            float was = ColliderDistanceInPlane(i, path, c, time, out _);
            room = MathF.Max(was - 0.5f * ContactTolerance, 0f);
            if (into > room && was - into < -SupportGraze)
            {
                delta += (into - room) * normal;
            }
        }

        return delta;
    }

    /// <summary>
    /// Body <paramref name="i"/>'s pose at <paramref name="time"/> (its state there): in free flight as its free path
    /// poses it (the pose the searches and the published pose see: a body freed from rest leaves stretched along its new
    /// velocity, a freed squash relaxing), otherwise its stored pose.
    /// </summary>
    private TrajectoryPose PathPose(int i, double time)
    {
        if (_body[i].Mode != BodyMode.FreeSpace)
        {
            return new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        }

        MakeBodyPath(i, time, false).PoseAt(0.0, out TrajectoryPose pose);
        return pose;
    }

    /// <summary>
    /// Body <paramref name="i"/> comes to rest on body <paramref name="j"/> (resting or squashing in place, which then carries it) when gravity presses it onto it along
    /// <paramref name="n"/> (from j toward i), friction holds it there and it is not leaving faster than the push floor.
    /// </summary>
    private bool TryRestOnBody(StepLane lane, int i, int j, double time, Double3 point, Vector3 n, float distance)
    {
        if (!CanTakeLanding(j) || _body[i].Mode == BodyMode.Rest || distance < -TimeOfImpact.Slack || SupportChainContains(j, i))
        {
            return false;
        }

        float press = -Vector3.Dot(_gravity, n);
        float slope = (_gravity + press * n).Length();
        if (!(press > 0f) || slope > _body[i].Style.Friction * press + 1e-6f)
        {
            return false;
        }

        Surface support = BodySupportSurface(j, UnderCenter(i, point, n), n, time);
        Vector3 relative = VelocityOf(i) - SurfaceFrameAt(support, time).PointVelocity(Vector3.Zero);
        float limit = VisibleBounceSpeed(i) + MinPushSpeed;
        float vn = Vector3.Dot(relative, n);
        Vector3 vt = relative - vn * n;
        // Too fast along j's surface to rest on it (j is carried across under it): it slides on j, in j's frame, slowed
        // by friction as on a moving collider, until it rests on it.
        bool slides = relative.Length() > limit && vt.Length() >= SlideSpeed && MathF.Abs(vn) <= limit;
        if (relative.Length() > limit && !slides)
        {
            return false;
        }

        if (_body[i].Mode == BodyMode.Collision)
        {
            _body[i].Mode = BodyMode.FreeSpace;
        }

        if (slides)
        {
            if (_body[i].Mode == BodyMode.Slide)
            {
                lane.Push(new CartoonEvent(CartoonEventKind.SlideEnded, Handle(i), _slide[i].Collider, time, CenterOf(i).ToVector3(), Vector3.Zero, VelocityOf(i).Length()));
            }

            if (_deformation == DeformationMode.Planar)
            {
                vt.Z = 0f;
            }

            // (The slide's pose puts the body's lowest point, undeformed, on the plane through the contact.)
            _stretch[i] = 1f;
            EnterSlide(lane, i, time, support, n, vt, default);
            return true;
        }

        _stretch[i] = 1f;
        SeatOnBody(i, j, time, n);
        EnterRest(lane, i, time, support, n, default);
        return true;
    }

    /// <summary>
    /// Body <paramref name="i"/>, squashing on a collider that holds it up in a collision planned to end at rest, ends that
    /// collision now (at rest on it, seated out of it) when a push along <paramref name="push"/> would press it onto that
    /// support (within 45 degrees of its normal); true when it did. Freed instead, it jumped from its squash to its free
    /// pose, stretched along its velocity about its centre, into the support (a box squashing on a platform moving at
    /// 1 m/s, pressed by the box landing on it: 2.5 cm, then 7.7 cm into the platform), hit it at once at no speed,
    /// squashed again and was freed again by the same pair, at one instant, until its event budget ran out.
    /// </summary>
    private bool SettleForContact(StepLane lane, int i, double time, Vector3 push)
    {
        ref readonly CollisionState c = ref _collision[i];
        if (_body[i].Mode != BodyMode.Collision || c.Outcome != CollisionOutcome.Rest || c.Surface.Kind != SurfaceKind.Collider || c.Surface.IsBody || !SurfaceAlive(c.Surface))
        {
            return false;
        }

        Vector3 normal = SurfaceFrameAt(c.Surface, time).Rotate(c.Normal);
        if (!HoldsUp(normal) || !(Vector3.Dot(push, normal) < -0.7071f))
        {
            return false;
        }

        EndCollision(lane, i, time);
        return _body[i].Mode == BodyMode.Rest;
    }

    /// <summary>
    /// True when body <paramref name="i"/> keeps its contact with its support through a pair contact with body
    /// <paramref name="other"/> pushing it along <paramref name="push"/>: resting, or sliding as a rigid body
    /// (<see cref="SlideHolds"/>: on a body, picked up by a moving collider, or undeformed along a straight line), when
    /// the push would press it onto its support (within 45 degrees of the support normal); resting or sliding, when the
    /// pair is not
    /// <paramref name="closing"/> (touching by the shapes' motion only, there is no hit to share) and either the push
    /// would press it onto its support or the other body, in flight or squashing and backed by no collider on its side,
    /// can leave alone.
    /// </summary>
    private bool HeldBySupport(StepLane lane, int i, int other, double time, Vector3 push, bool closing)
    {
        Vector3 normal;
        switch (_body[i].Mode)
        {
            case BodyMode.Rest:
                normal = SurfaceFrameAt(_rest[i].Support, time).Rotate(_rest[i].Normal);
                if (Vector3.Dot(push, normal) < -0.7071f)
                {
                    return true;
                }

                break;
            case BodyMode.Slide when !closing || SlideHolds(i):
                normal = SurfaceFrameAt(_slide[i].Support, time).Rotate(_slide[i].Normal);
                if (Vector3.Dot(push, normal) < -0.7071f)
                {
                    return true;
                }

                break;
            default:
                return false;
        }

        // Pushed across its support at no closing speed it is held too, if the other can leave alone: in flight or
        // squashing (freed, a body sliding beside it met the floor at once and slid again, and the pair was resolved again
        // at the same instant, until its event budget ran out), and not squeezed against a collider.
        return !closing && _body[other].Mode is (BodyMode.FreeSpace or BodyMode.Collision) && !Backed(lane, other, time, -push);
    }

    /// <summary>True when a collider touches body <paramref name="i"/> (within a millimetre) on its side facing <paramref name="direction"/>.</summary>
    private bool Backed(StepLane lane, int i, double time, Vector3 direction)
    {
        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        int candidates = GatherCandidates(lane, LocalBounds(i, pose).Expand(BackedDistance));
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (Touches(i, c) && ColliderDistance(i, pose, c, time, out _, out Vector3 normal) < BackedDistance && Vector3.Dot(normal, direction) < -0.1f)
            {
                return true;
            }
        }

        return false;
    }

    /// <summary>
    /// Body <paramref name="i"/>, just taken out of its collision at <paramref name="time"/> (its free state is there), is
    /// held out of the plane of the collider it was squashing against by the take-off lift, and lifted out of it now.
    /// </summary>
    private void HoldOffLeftCollider(int i, double time)
    {
        ref readonly CollisionState c = ref _collision[i];
        if (c.Surface.Kind != SurfaceKind.Collider || c.Surface.IsBody || !SurfaceAlive(c.Surface))
        {
            // A body is no plane (the pair's time of impact keeps bodies apart).
            return;
        }

        SurfaceFrame frame = SurfaceFrameAt(c.Surface, time);
        Vector3 normal = frame.Rotate(c.Normal);
        if (HoldsUp(normal))
        {
            // Off a support the lift raised a body freed under a stack into the body above it, which hit it again at
            // once, again and again (never settling): the stacking rules own a push onto a support.
            return;
        }

        ref LiftState lift = ref _lift[i];
        lift.Active = true;
        lift.Surface = RebasedSurface(c.Surface, frame.Origin, time);
        lift.Normal = normal;
        lift.Collider = ColliderHandle(c.Surface.Index);
        float height = LiftHeight(i, time);
        if (height > 0f)
        {
            SetCenter(i, CenterOf(i) + height * LiftState.Direction(lift.Normal, _gravity));
            RebaseFree(i, time);
        }
    }

    /// <summary>
    /// True when colliding body <paramref name="i"/> squashes against a collider (not a body) on its side facing
    /// <paramref name="direction"/> that does not hold it up against gravity (see <see cref="HoldsUp"/>): a wall a push
    /// along <paramref name="direction"/> would press it into. A floor or a slope under it is no such wall: a push onto a
    /// support is the stacking rules' case (counted as a wall, a box landing on a sphere still squashing on the floor
    /// bounced off the floor's still frame while the squash under it rose, and came back faster, never settling).
    /// </summary>
    private bool SquashesIntoWall(int i, double time, Vector3 direction)
    {
        ref readonly CollisionState c = ref _collision[i];
        if (_body[i].Mode != BodyMode.Collision || c.Surface.Kind != SurfaceKind.Collider || c.Surface.IsBody || !SurfaceAlive(c.Surface))
        {
            return false;
        }

        Vector3 normal = SurfaceFrameAt(c.Surface, time).Rotate(c.Normal);
        return Vector3.Dot(normal, direction) < -0.1f && !HoldsUp(normal);
    }

    /// <summary>
    /// True when colliding body <paramref name="i"/>'s pose at <paramref name="time"/> moves toward the other body of a pair
    /// contact (against <paramref name="n"/>) faster than twice the body's own speed plus 1 m/s: its squash's turn swings
    /// its centre about the contact point (in the 300-body ball pit a ball 0.14 ms into a wall collision swung at
    /// 137.7 m/s, moving at 4 m/s). Kept in that collision, its swing reads as the pair's closing and the wall gives all of
    /// it to the other body (241 m/s there), so such a body is freed instead.
    /// </summary>
    private bool SwingsToward(int i, double time, Vector3 n)
    {
        BodyPath path = MakeBodyPath(i, time, false);
        float swing = -Vector3.Dot(path.CenterVelocity(0.0), n);
        return swing > (2f * VelocityOf(i).Length()) + 1f;
    }

    /// <summary>
    /// True when a surface of outward unit normal <paramref name="normal"/> holds a body up against gravity (the normal
    /// within 45 degrees of straight up; never without gravity). A push onto such a support is the stacking rules' case.
    /// </summary>
    private bool HoldsUp(Vector3 normal) => -Vector3.Dot(normal, _gravity) > 0.7071f * _gravity.Length();

    /// <summary>
    /// A collider touching body <paramref name="i"/> (within <see cref="BackedDistance"/>) takes the part of a pair
    /// contact's push that would drive the body into it (a ball on a table pushed by a neighbour whose squash tilts their
    /// normal): the body's velocity into each such collider is no faster than it was before the push
    /// (<paramref name="before"/>), so the push moves it along the collider instead of bouncing it off.
    /// </summary>
    private void KeepOutOfColliders(StepLane lane, int i, double time, Vector3 before)
    {
        Vector3 v = VelocityOf(i);
        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        int candidates = GatherCandidates(lane, LocalBounds(i, pose).Expand(BackedDistance));
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (!Touches(i, c) || !(ColliderDistance(i, pose, c, time, out _, out Vector3 normal) < BackedDistance))
            {
                continue;
            }

            float floor = MathF.Min(Vector3.Dot(before, normal), 0f);
            float into = Vector3.Dot(v, normal);
            if (into < floor)
            {
                v += (floor - into) * normal;
            }
        }

        SetVelocityState(i, v);
    }

    /// <summary>
    /// <see cref="ColliderDistance(int, in TrajectoryPose, int, double, out Double3, out Vector3)"/> of body <paramref name="i"/> posed at <paramref name="pose"/> from collider
    /// <paramref name="c"/>, its normal kept in the plane of motion in a planar world (not renormalised: a normal out of
    /// the plane comes back short).
    /// </summary>
    private float ColliderDistanceInPlane(int i, in TrajectoryPose pose, int c, double time, out Vector3 normal)
    {
        float d = ColliderDistance(i, pose, c, time, out _, out normal);
        if (_deformation == DeformationMode.Planar)
        {
            normal = InPlane(normal);
            normal.Z = 0f;
        }

        return d;
    }

    /// <summary>Sine of the angle between a push apart and a collider's plane below which <see cref="ClearPush"/> leaves the push whole (about 17 degrees).</summary>
    private const float GrazingPush = 0.3f;

    /// <summary>
    /// How deep (m) a grazing push apart may leave a body in a support and still be left whole (<see cref="ClearPush"/>):
    /// the 1e-4 m bound on penetration the contacts keep. Deeper, the support takes the part of the push into it.
    /// </summary>
    private const float SupportGraze = JumpReach;

    /// <summary>The shortest relax of a freed squash (s): its shape's rate, and so its motion bound, stays finite.</summary>
    private const float MinRelaxSeconds = 1f / 240f;

    /// <summary>The longest relax of a freed squash (s): a collision planned to settle can have seconds left.</summary>
    private const float MaxRelaxSeconds = 0.25f;

    /// <summary>
    /// The fastest (m/s) the relax of a freed squash moves a point of the body about its centre. Relaxed within a few
    /// milliseconds, a sphere under a box on a moving platform grew into the box at 14 m/s, and the pair contact's
    /// opening passes threw the box off to outrun it.
    /// </summary>
    private const float MaxRelaxShapeSpeed = 0.25f;

    /// <summary>
    /// True when colliding body <paramref name="i"/>, freed by a pair contact, relaxes from its squash: a squash against
    /// a static collider does, whatever its velocity (pressed into or along it, a plane queued), and so does one against
    /// another body with nothing queued; one against a kinematic collider that is still in the world, or against a body
    /// with a contact queued, still jumps to its free pose (docs/model.md, "Decision (freed squash)").
    /// </summary>
    private bool RelaxesWhenFreed(int i)
    {
        ref readonly Surface s = ref _collision[i].Surface;
        if (s.IsBody)
        {
            // Relaxing with its table queued, a billiard ball squashing against a ball, lifted 1.3 cm by the table's push
            // out of its bulge, was freed rising at 0.33 m/s (their normal tilted up), met a ball at 0.22 m/s, and that
            // slow body collision (which plays no gravity) carried it 8 cm up; later it flew 0.22 m above the table.
            return _pending[i].Count == 0;
        }

        // Against a moving platform the squash still jumps to its free pose: relaxing in place, a sphere squashing on a
        // platform under a box (PlatformLandingTests) was left behind by the platform and the box thrown 0.83 m off.
        return !(s.Kind == SurfaceKind.Collider && SurfaceAlive(s) && SurfaceIsKinematic(s));
    }

    /// <summary>
    /// How long (s) body <paramref name="i"/>, freed with stretch <paramref name="from"/>, takes
    /// to relax to its free stretch: <paramref name="remaining"/> (the time its squash had left; 0 for a slide), but no
    /// less than keeps the relax's peak shape speed (1.5 × radius × the stretch to recover, its lateral part counted,
    /// over the duration) within <see cref="MaxRelaxShapeSpeed"/>, and within [<see cref="MinRelaxSeconds"/>,
    /// <see cref="MaxRelaxSeconds"/>].
    /// </summary>
    private float RelaxDuration(int i, float from, float remaining)
    {
        ref readonly BodyState b = ref _body[i];
        float free = Stretch.FreeSpace(VelocityOf(i).Length(), b.Style);
        float axial = MathF.Abs(free - from);
        float lateral = MathF.Abs(Stretch.MaxLateral(free, _deformation) - Stretch.MaxLateral(from, _deformation));
        float paced = 1.5f * b.BoundingRadius * MathF.Max(axial, lateral) / MaxRelaxShapeSpeed;
        float duration = MathF.Max(float.IsFinite(remaining) ? remaining : 0f, paced);
        return Math.Clamp(duration, MinRelaxSeconds, MaxRelaxSeconds);
    }

    /// <summary>
    /// Free body <paramref name="i"/> (just freed at <paramref name="time"/>, its stretch <paramref name="from"/>) leaves
    /// with that stretch and relaxes to the free stretch of its speed over <see cref="RelaxDuration"/>
    /// (docs/model.md, "Decision (freed squash)"). Nothing is started when the stretch is already the free one.
    /// </summary>
    private void StartRelax(int i, double time, float from, float remaining)
    {
        if (from == Stretch.FreeSpace(VelocityOf(i).Length(), _body[i].Style))
        {
            return;
        }

        ref RelaxState relax = ref _relax[i];
        relax.Active = true;
        relax.Start = time;
        relax.From = from;
        relax.Duration = RelaxDuration(i, from, remaining);
    }

    /// <summary>
    /// True when body <paramref name="i"/>'s pose (its state at <paramref name="time"/>) reaches into some collider
    /// (other than <paramref name="skip"/>) further, by more than <see cref="JumpReach"/>, than pose
    /// <paramref name="before"/> did (or than its surface, when <paramref name="before"/> was clear of it).
    /// </summary>
    private bool ReachesDeeperIntoCollider(StepLane lane, int i, double time, in TrajectoryPose before, int skip = -1)
    {
        if (_colliderCount == 0)
        {
            return false;
        }

        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        int candidates = GatherCandidates(lane, LocalBounds(i, pose).Expand(ContactTolerance));
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (c == skip || !Touches(i, c))
            {
                continue;
            }

            float d = ColliderDistance(i, pose, c, time, out _, out _);
            if (d < -JumpReach && d < MathF.Min(ColliderDistance(i, before, c, time, out _, out _), 0f) - JumpReach)
            {
                return true;
            }
        }

        return false;
    }

    /// <summary>
    /// How far (m) the free pose a freed squash jumps to may reach into a collider beyond the squash's own depth and still
    /// be kept: the 1e-4 m bound on penetration the contacts keep (the collision it meets at once starts there). Relaxed
    /// from any reach past the search's slack (5e-5 m), billiard balls whose jumps reached 0.05-0.08 mm into the table
    /// relaxed instead, and the break lifted a ball 2.7 cm off the table (ball 13 at step 88).
    /// </summary>
    private const float JumpReach = 1e-4f;

    /// <summary>How close (m) a collider must be to back a body in a pair contact.</summary>
    private const float BackedDistance = 1e-3f;

    /// <summary>
    /// Takes body <paramref name="i"/> out of whatever holds it (a collision, rest, a slide) into free flight with its
    /// velocity state. A collision's turn onto its start line is kept out of <paramref name="partner"/> (the other body of
    /// the pair contact; -1 for none) as well as out of colliders.
    /// </summary>
    private void FreeForContact(StepLane lane, int i, double time, int partner = -1)
    {
        ref BodyState b = ref _body[i];
        switch (b.Mode)
        {
            case BodyMode.Collision:
            {
                // Cut short, the squash leaves with its shape (docs/model.md, "Decision (freed squash)"): its axis held
                // where the squash had it and its stretch relaxing to the free stretch of its speed, so neither the
                // centre nor the shape jumps. Turned onto its velocity and stretched along it at once, a ball squashing
                // on the floor at s = 0.72 stood at s = 1.11 about the same centre, 4.6 cm into the floor; it hit the
                // floor, slid, was freed again, and so on at one instant until its event budget ran out. So does a squash
                // pressed into or along its collider and one against another body: jumping, two balls squashing side by
                // side stood 1 mm inside each other (the 200-body crowd, bodies 42 and 60).
                // Not from a stored state that reaches deeper into a collider than the collision's pose: a collision
                // started at this instant is not evaluated there, and a box that met the floor from inside it (its
                // stored centre 3 cm lower than its collision pose, touching) was freed there by pair contacts, met the
                // floor at once, and so on at that instant until its event budget ran out (the 200-body crowd with
                // the grazing-push rule of ClearPush, body 0 at step 42).
                CollisionPose(i, time, out TrajectoryPose posed, out Quaternion posedQ, out float posedS);
                if (ReachesDeeperIntoCollider(lane, i, time, posed))
                {
                    SetCenter(i, posed.Center);
                    SetOrientation(i, posedQ);
                    _stretch[i] = posedS;
                }

                float remaining = (float)(_collision[i].EndTime - time);
                float squash = _stretch[i];
                bool relax = RelaxesWhenFreed(i);
                b.Mode = BodyMode.FreeSpace;
                _pending[i].Clear();
                _lift[i].Active = false;
                if (!relax)
                {
                    // Against a body with a contact queued, or a kinematic collider in motion, the squash still jumps to
                    // the free pose (stretched along its velocity, its axis turned onto it), unless that pose reaches into
                    // a collider further than the squash did: it relaxes then. Jumping, a ball squashing against the ball
                    // above it with the floor queued, pressed down at 2.1 m/s, stood at s = 1.21 from 0.76 about its
                    // centre, 4.2 cm into the floor, met it at once and was freed from that collision inside it (the
                    // 200-body crowd, body 10 at step 75).
                    var held = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
                    Quaternion q = OrientationOf(i);
                    float sign = _sign[i];
                    BodyFlags flags = b.Flags;
                    _stretch[i] = Stretch.FreeSpace(VelocityOf(i).Length(), b.Style);
                    AlignForStart(lane, i, time, partner);
                    if (ReachesDeeperIntoCollider(lane, i, time, held))
                    {
                        _stretch[i] = squash;
                        SetOrientation(i, q);
                        _sign[i] = sign;
                        b.Flags = flags;
                        relax = true;
                    }
                }

                if (relax)
                {
                    b.Flags |= BodyFlags.HoldAxis;
                    _relax[i].Active = false;
                    StartRelax(i, time, squash, remaining);
                }

                b.Flags |= BodyFlags.Depenetrate;
                RebaseFree(i, time);
                lane.Push(new CartoonEvent(CartoonEventKind.TakeOff, Handle(i), default, time, CenterOf(i).ToVector3(), Vector3.Zero, VelocityOf(i).Length()));
                // Held out of the plane of a wall it was squashing against (while it relaxes: the lift is zero now and
                // grows only as the shape does); not off a support (see HoldOffLeftCollider), nor off a body (the pair's
                // time of impact keeps bodies apart): there the time of impact, whose motion bound covers the relax,
                // finds the support if the growing shape reaches it.
                HoldOffLeftCollider(i, time);
                return;
            }

            case BodyMode.Rest:
                WakeFromRest(lane, i, time, default);
                break;
            case BodyMode.Slide:
            {
                // A slide keeps its stretch along its motion; freed at once to the free stretch of its speed, a box
                // sliding at 0.2 m/s at s = 1.081 stood at s = 1.075 with its axis held along the floor, its sides 0.5 mm
                // in the floor at one instant, and flew on inside it (seed 0000c3-Xy0Po): it relaxes as a freed squash.
                float from = _stretch[i];
                EndSlideToFree(lane, i, time);
                StartRelax(i, time, from, 0f);
                RebaseFree(i, time);
                break;
            }
        }

        _lift[i].Active = false;
    }
}
