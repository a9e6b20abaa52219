using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// Bodies that can meet this step: a sweep-and-prune broadphase over every body's swept bounds for the step (a
/// persistent order along x, insertion-sorted), union-find islands of overlapping bounds, and each island stepped by one
/// deterministic event loop (the earliest of its bodies' own events and its pairs' times of impact, again and again).
/// Bodies whose bounds meet no other body's are stepped exactly as before, through the free pass when they can be.
/// </summary>
public sealed partial class CartoonWorld
{
    private Aabb[] _sweptBounds = [];
    private float[] _speedBound = [];
    private float[] _speedBoost = [];
    private int[] _sapOrder = [];
    private float[] _sapKeys = [];
    private byte[] _sapMember = [];
    private int _sapCount;
    private int[] _unionParent = [];
    private byte[] _inIsland = [];
    private int[] _rootIsland = [];
    private long[] _bodyPairs = new long[16];
    private int _bodyPairCount;
    private int _islandCount;
    private int[] _islandStart = new int[9];
    private int[] _islandMembers = [];
    private int[] _islandPairStart = new int[9];
    private long[] _islandPairs = new long[16];
    private int[] _islandFill = new int[8];

    // The event loop's per-body and per-pair state (indexed by body slot, and by position in _islandPairs).
    private BodyEvent[] _ownEvent = [];
    private byte[] _ownKind = [];
    private int[] _ownRound = [];
    private double[] _ownTime = [];
    private int[] _dirty = [];
    private byte[] _dirtyMark = [];
    private int _dirtyCount;
    private Double3[] _reachCenter = [];
    private float[] _reachRadius = [];
    private int _round;
    private byte[] _loopStatus = [];
    private int[] _loopBudget = [];
    private double[] _loopLimit = [];
    private double[] _loopClock = [];
    private ToiResult[] _pairResult = new ToiResult[16];
    private int[] _pairRound = new int[16];

    // Each island body's pairs (positions in _islandPairs): slot i's are _adjPairs[_adjStart[i] .. _adjStart[i + 1]).
    private int[] _adjStart = new int[1];
    private int[] _adjPairs = new int[32];
    private double[] _pairLastHit = new double[16];
    private double[] _pairSearchedAt = new double[16];
    private long[] _eventKeys = new long[16];
    private CartoonEvent[] _islandEvents = new CartoonEvent[16];

    private const byte Active = 0, Waiting = 1, Stopped = 2;

    /// <summary>Islands found for the current step (tests).</summary>
    internal int IslandCount => _islandCount;

    /// <summary>Events the island loops applied so far, and pair searches they ran (diagnostics; not state).</summary>
    internal long IslandRounds, IslandSearches;

    /// <summary>Body <paramref name="body"/>'s swept bounds of the last step with body contacts (tests).</summary>
    internal Aabb SweptBoundsOf(BodyId body) => _sweptBounds[Resolve(body, nameof(body))];

    /// <summary>Overlapping swept-bound pairs found for the current step (tests).</summary>
    internal int BroadphasePairCount => _bodyPairCount;

    private void EnsureIslandCapacity()
    {
        int n = _bodySlots.Length;
        if (_eventKeys.Length < _events.Length)
        {
            // The island events are sorted through these: as large as the world's event capacity at once, so that a
            // step with more island events than any before does not allocate while the events fit that capacity.
            Array.Resize(ref _eventKeys, _events.Length);
            Array.Resize(ref _islandEvents, _events.Length);
        }

        EnsureHeldFrameCapacity(n);
        if (_sweptBounds.Length >= n)
        {
            return;
        }

        Array.Resize(ref _sweptBounds, n);
        Array.Resize(ref _speedBound, n);
        Array.Resize(ref _speedBoost, n);
        Array.Resize(ref _sapOrder, n);
        Array.Resize(ref _sapKeys, n);
        Array.Resize(ref _sapMember, n);
        Array.Resize(ref _unionParent, n);
        Array.Resize(ref _inIsland, n);
        Array.Resize(ref _rootIsland, n);
        Array.Resize(ref _islandMembers, n);
        Array.Resize(ref _ownEvent, n);
        Array.Resize(ref _ownKind, n);
        Array.Resize(ref _ownRound, n);
        Array.Resize(ref _ownTime, n);
        Array.Resize(ref _ownStamp, n);
        Array.Resize(ref _dirty, n);
        Array.Resize(ref _dirtyMark, n);
        Array.Resize(ref _reachCenter, n);
        Array.Resize(ref _reachRadius, n);
        Array.Resize(ref _adjStart, n + 1);
        Array.Resize(ref _loopStatus, n);
        Array.Resize(ref _loopBudget, n);
        Array.Resize(ref _loopLimit, n);
        Array.Resize(ref _loopClock, n);
    }

    /// <summary>Fastest any point of a moving kinematic collider goes this step (m/s).</summary>
    private float KinematicSpeedBound()
    {
        float fastest = 0f;
        for (int k = 0; k < _kinematicCount; k++)
        {
            ref readonly ColliderState c = ref _colliders[_kinematic[k]];
            if (c.IsMoving)
            {
                fastest = MathF.Max(fastest, c.LinearVelocity.Length() + c.AngularVelocity.Length() * c.BoundingRadius);
            }
        }

        return fastest;
    }

    /// <summary>
    /// An upper bound on the speed of body <paramref name="i"/>'s centre from <paramref name="time"/> to the step's end
    /// (<paramref name="horizon"/> s), whatever its own events do: its speed now (or its take-off speed and its surface's),
    /// plus what gravity adds, twice the fastest kinematic collider (a bounce off it) and the push floor; with
    /// <paramref name="extra"/> the displacement the running collision's squash and turn may add.
    /// </summary>
    private float SpeedBound(int i, double time, double horizon, float kinematic, out float extra)
    {
        extra = 0f;
        float speed = VelocityOf(i).Length();
        ref readonly BodyState b = ref _body[i];
        float reach = b.BoundingRadius * KeptMaxScale(i);
        switch (b.Mode)
        {
            case BodyMode.Collision:
                // The squash and turn keep the body within two reaches of its path (the bounds' three reaches): the
                // surface's motion carries the centre, and the take-off speed is the velocity state.
                speed += SurfaceSpeedBound(_collision[i].Surface, _collision[i].CenterOffset.Length() + reach);
                break;

            case BodyMode.Rest:
                speed = SurfaceSpeedBound(_rest[i].Support, _rest[i].CenterOffset.Length() + reach);
                break;
            case BodyMode.Slide:
                speed += SurfaceSpeedBound(_slide[i].Support, reach + b.Extent);
                break;
        }

        return speed + _gravity.Length() * (float)horizon + 2f * kinematic + MinPushSpeed;
    }

    /// <summary>Bounds of everything body <paramref name="i"/> can cover from <paramref name="time"/> to <paramref name="end"/>.</summary>
    private Aabb StepSweptBounds(int i, double time, double end, float kinematic)
    {
        double horizon = Math.Max(0.0, end - time);
        float speed = SpeedBound(i, time, horizon, kinematic, out float extra);
        _speedBound[i] = speed;
        speed = MathF.Max(speed, _speedBoost[i]);
        // Three reaches about the centre's path: whatever collision the body enters during the step keeps it within two
        // of the contact point, which lies within one of its path (so a bounce off a collider never stops it at its
        // bounds). A colliding body is bounded about its centre too, never about its contact point: a plane moving with a
        // pair's centre of mass may travel on while a floor (a queued contact) holds the body where it is.
        Vector3 p = LimitAnchor(i, time, out _);
        float r = 3f * BodyReach(i) + speed * (float)horizon * 1.001f + extra + BoundsSlack(p);
        return new Aabb(p - new Vector3(r), p + new Vector3(r));
    }

    /// <summary>
    /// The point body <paramref name="i"/> stays near at <paramref name="time"/>: its centre (every point within one
    /// reach), in every mode; during a collision the centre moves with the surface's motion (in the speed bound).
    /// </summary>
    private Vector3 LimitAnchor(int i, double time, out float within)
    {
        within = BodyReach(i);
        return CenterOf(i).ToVector3();
    }

    /// <summary>Largest distance of any point of body <paramref name="i"/> from its centre this step (a take-off lift adds up to twice as much again), with the contact skin.</summary>
    private float BodyReach(int i) => _body[i].BoundingRadius * KeptMaxScale(i) * LiftReachFactor(i) + 4f * ContactTolerance;

    /// <summary>
    /// Largest scale any axis of body <paramref name="i"/> can take from now on: its style's, or the wider shape its
    /// running collision or relax keeps. Both keep the shape they started with when the style changes (SetStyle): a
    /// squash begun under a deeper style stays wider than the new style allows until it ends.
    /// </summary>
    private float KeptMaxScale(int i)
    {
        ref readonly BodyState b = ref _body[i];
        float scale = b.MaxScale(_deformation);
        if (b.Mode == BodyMode.Collision)
        {
            scale = MathF.Max(scale, InterpolationMaxScale(_collision[i].Interpolation));
        }
        else if ((b.Mode == BodyMode.FreeSpace || b.Mode == BodyMode.Slide) && _relax[i].Active)
        {
            float from = MathF.Max(_relax[i].From, CartoonStyle.MinSquashLimit);
            scale = MathF.Max(scale, MathF.Max(from, Stretch.MaxLateral(MathF.Min(from, 1f), _deformation)));
        }

        return scale;
    }

    /// <summary>
    /// 1, or while body <paramref name="i"/>'s take-off lift is on, 1 + the length of the way it moves the centre per
    /// metre of overlap (<see cref="LiftState.Direction"/>; the overlap is at most one reach), for the plane's normal
    /// as its frame has it at the body's clock.
    /// </summary>
    private float LiftReachFactor(int i)
    {
        ref readonly LiftState lift = ref _lift[i];
        if (!lift.Active)
        {
            return 1f;
        }

        Vector3 n = SurfaceFrameAt(lift.Surface, ClockOf(i)).Rotate(lift.Normal);
        return LiftState.ReachFactor(n, LiftState.Direction(n, _gravity));
    }

    /// <summary>
    /// Finds the islands of the step [<paramref name="start"/>, <paramref name="end"/>]: bodies (cartoon, not driven)
    /// whose swept bounds overlap another's that they may collide with. Island bodies are taken out of the per-body pass.
    /// </summary>
    private void FindIslands(double start, double end)
    {
        _islandCount = 0;
        _bodyPairCount = 0;
        if (!_bodyContacts)
        {
            return; // bodies meet only colliders: no pairs, no islands, every body in the per-body pass
        }

        int hw = _bodyHighWater;
        EnsureIslandCapacity();
        Array.Clear(_inIsland, 0, hw);
        // The persistent order: drop bodies that are gone (or driven), append new ones.
        int kept = 0;
        for (int k = 0; k < _sapCount; k++)
        {
            int i = _sapOrder[k];
            if (i < hw && _bodySlots[i].Alive && (_body[i].Flags & BodyFlags.Driven) == 0)
            {
                _sapOrder[kept++] = i;
            }
            else
            {
                _sapMember[i] = 0;
            }
        }

        if (_bodyCount < 2 && kept == 0 && _sapCount == 0)
        {
            return;
        }

        for (int i = 0; i < hw; i++)
        {
            if (_sapMember[i] == 0 && _bodySlots[i].Alive && (_body[i].Flags & BodyFlags.Driven) == 0)
            {
                _sapMember[i] = 1;
                _sapOrder[kept++] = i;
            }
        }

        _sapCount = kept;
        if (kept < 2)
        {
            return;
        }

        float kinematic = _kinematicMoving > 0 ? KinematicSpeedBound() : 0f;
        for (int k = 0; k < kept; k++)
        {
            _speedBoost[_sapOrder[k]] = 0f;
        }

        Sweep(start, end, kinematic);
        if (_bodyPairCount == 0)
        {
            return;
        }

        // A body another may push can leave faster than it came: in the pair's centre-of-mass frame its speed is at most
        // the pair's relative speed, so at most U_i + U_j + max(U_i, U_j). The bounds are drawn again with that speed
        // (a chain of pushes beyond it stops the body at its bounds: it lags).
        for (int p = 0; p < _bodyPairCount; p++)
        {
            int i = (int)(_bodyPairs[p] >> 32);
            int j = (int)(uint)_bodyPairs[p];
            float pushed = _speedBound[i] + _speedBound[j] + MathF.Max(_speedBound[i], _speedBound[j]);
            _speedBoost[i] = MathF.Max(_speedBoost[i], pushed);
            _speedBoost[j] = MathF.Max(_speedBoost[j], pushed);
        }

        Array.Clear(_inIsland, 0, hw);
        Sweep(start, end, kinematic);
        if (_bodyPairCount == 0)
        {
            return;
        }

        BuildIslands(hw);
    }

    /// <summary>Draws every body's swept bounds, sorts them along x and collects the overlapping pairs (joined by union-find).</summary>
    private void Sweep(double start, double end, float kinematic)
    {
        _bodyPairCount = 0;
        int kept = _sapCount;
        for (int k = 0; k < kept; k++)
        {
            int i = _sapOrder[k];
            double clock = (_body[i].Flags & BodyFlags.Lagging) != 0 ? _body[i].Clock : start;
            Aabb bounds = StepSweptBounds(i, clock, end, kinematic);
            _sweptBounds[i] = bounds;
            // A body with non-finite bounds (a NaN state: a defect) takes no part in the sweep. A NaN key compares false
            // both ways, so the sort left the keys beyond it unsorted and the scan stopped at it: bodies beyond it were
            // never paired (the 200-body crowd: one body's NaN velocity, two others 19.6 cm into each other). At -inf it
            // sorts before every finite key and is skipped, so the others' order and pairs are as if it were not there.
            _sapKeys[k] = bounds.IsValid ? bounds.Min.X : float.NegativeInfinity;
            _unionParent[i] = i;
        }

        SortAlongX(kept);
        for (int k = 0; k < kept; k++)
        {
            if (float.IsNegativeInfinity(_sapKeys[k]))
            {
                continue;
            }

            int i = _sapOrder[k];
            Aabb a = _sweptBounds[i];
            for (int m = k + 1; m < kept && _sapKeys[m] <= a.Max.X; m++)
            {
                int j = _sapOrder[m];
                Aabb b = _sweptBounds[j];
                if (a.Max.Y < b.Min.Y || b.Max.Y < a.Min.Y || a.Max.Z < b.Min.Z || b.Max.Z < a.Min.Z || !BodiesTouch(i, j))
                {
                    continue;
                }

                if (_bodyPairCount == _bodyPairs.Length)
                {
                    Array.Resize(ref _bodyPairs, _bodyPairs.Length * 2);
                }

                _bodyPairs[_bodyPairCount++] = PairKey(i, j);
                _inIsland[i] = 1;
                _inIsland[j] = 1;
                Union(i, j);
            }
        }
    }

    /// <summary>
    /// Sorts the order by the bounds' lower x: insertion sort, linear when the order barely changed since the last step;
    /// a shuffled order (the first step, a teleport) falls back to an introsort after a linear number of moves.
    /// </summary>
    private void SortAlongX(int count)
    {
        float[] keys = _sapKeys;
        int[] order = _sapOrder;
        long moves = 0;
        long cap = 8L * count + 64;
        for (int k = 1; k < count; k++)
        {
            float key = keys[k];
            int item = order[k];
            int j = k - 1;
            while (j >= 0 && keys[j] > key)
            {
                keys[j + 1] = keys[j];
                order[j + 1] = order[j];
                j--;
                moves++;
            }

            keys[j + 1] = key;
            order[j + 1] = item;
            if (moves > cap)
            {
                Array.Sort(keys, order, 0, count);
                return;
            }
        }
    }

    private int Find(int i)
    {
        int[] parent = _unionParent;
        while (parent[i] != i)
        {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }

        return i;
    }

    /// <summary>Joins two sets; the lower slot becomes the root, so the islands never depend on the order pairs were found in.</summary>
    private void Union(int i, int j)
    {
        int a = Find(i);
        int b = Find(j);
        if (a == b)
        {
            return;
        }

        if (a < b)
        {
            _unionParent[b] = a;
        }
        else
        {
            _unionParent[a] = b;
        }
    }

    /// <summary>Groups island bodies by root in slot order, and the pairs (sorted) by island: a canonical layout whatever the broadphase order.</summary>
    private void BuildIslands(int hw)
    {
        int islands = 0;
        for (int i = 0; i < hw; i++)
        {
            if (_inIsland[i] != 0)
            {
                _rootIsland[i] = -1;
            }
        }

        for (int i = 0; i < hw; i++)
        {
            if (_inIsland[i] == 0)
            {
                continue;
            }

            int root = Find(i);
            if (_rootIsland[root] < 0)
            {
                _rootIsland[root] = islands++;
            }
        }

        if (_islandStart.Length < islands + 1)
        {
            Array.Resize(ref _islandStart, islands + 1);
            Array.Resize(ref _islandPairStart, islands + 1);
            Array.Resize(ref _islandFill, islands);
        }

        Array.Clear(_islandStart, 0, islands + 1);
        Array.Clear(_islandPairStart, 0, islands + 1);
        for (int i = 0; i < hw; i++)
        {
            if (_inIsland[i] != 0)
            {
                _islandStart[_rootIsland[Find(i)] + 1]++;
                _clearUntil[i] = double.NegativeInfinity;
            }
        }

        Array.Sort(_bodyPairs, 0, _bodyPairCount);
        if (_islandPairs.Length < _bodyPairCount)
        {
            Array.Resize(ref _islandPairs, _bodyPairs.Length);
            Array.Resize(ref _pairResult, _bodyPairs.Length);
            Array.Resize(ref _pairRound, _bodyPairs.Length);
            Array.Resize(ref _pairStamp, _bodyPairs.Length);
            Array.Resize(ref _adjPairs, 2 * _bodyPairs.Length);
            Array.Resize(ref _pairLastHit, _bodyPairs.Length);
            Array.Resize(ref _pairSearchedAt, _bodyPairs.Length);
            Array.Resize(ref _pairHits, _bodyPairs.Length);
        }

        for (int p = 0; p < _bodyPairCount; p++)
        {
            _islandPairStart[_rootIsland[Find((int)(_bodyPairs[p] >> 32))] + 1]++;
        }

        for (int k = 0; k < islands; k++)
        {
            _islandStart[k + 1] += _islandStart[k];
            _islandPairStart[k + 1] += _islandPairStart[k];
        }

        Array.Clear(_islandFill, 0, islands);
        for (int i = 0; i < hw; i++)
        {
            if (_inIsland[i] != 0)
            {
                int id = _rootIsland[Find(i)];
                _islandMembers[_islandStart[id] + _islandFill[id]++] = i;
            }
        }

        Array.Clear(_islandFill, 0, islands);
        for (int p = 0; p < _bodyPairCount; p++)
        {
            int id = _rootIsland[Find((int)(_bodyPairs[p] >> 32))];
            _islandPairs[_islandPairStart[id] + _islandFill[id]++] = _bodyPairs[p];
        }

        // Each body's pairs, in pair order (the loop searches again only the pairs of the bodies an event changed).
        Array.Clear(_adjStart, 0, hw + 1);
        for (int p = 0; p < _bodyPairCount; p++)
        {
            long key = _islandPairs[p];
            _adjStart[(int)(key >> 32) + 1]++;
            _adjStart[(int)(uint)key + 1]++;
        }

        for (int i = 0; i < hw; i++)
        {
            _adjStart[i + 1] += _adjStart[i];
        }

        for (int p = 0; p < _bodyPairCount; p++)
        {
            long key = _islandPairs[p];
            _adjPairs[_adjStart[(int)(key >> 32)]++] = p;
            _adjPairs[_adjStart[(int)(uint)key]++] = p;
        }

        // The fill moved each start to the next body's: shift back.
        for (int i = hw; i > 0; i--)
        {
            _adjStart[i] = _adjStart[i - 1];
        }

        _adjStart[0] = 0;
        EnsureHeapCapacity(2 * (hw + _bodyPairCount) + 64);
        _islandCount = islands;
    }

    /// <summary>Steps every island (in island order, on the stepping thread) from <paramref name="start"/> to <paramref name="end"/>.</summary>
    private void StepIslands(StepLane lane, double start, double end)
    {
        for (int k = 0; k < _islandCount; k++)
        {
            try
            {
                StepIsland(lane, k, start, end);
            }
            catch (Exception e) when (e is not OutOfMemoryException)
            {
                lane.Failure ??= e;
            }
        }
    }

    /// <summary>
    /// The island's event loop. Each round takes the earliest of: a body's own next event (as it would be stepped alone),
    /// the instant a body could leave its swept bounds (it stops there and lags), and a closing contact of a pair of the
    /// island's bodies (time of impact with both motions); moves the bodies it involves to that instant and applies it.
    /// Equal times go to the body's own event, then to the lower slot; the budget is the bodies' event budgets.
    /// The candidates wait in a heap (<see cref="IslandEntry"/>): after an event only the bodies it changed are predicted
    /// again and only their pairs searched again (at the start of the next round), so a round costs the changed bodies'
    /// pairs and a heap operation, not the whole island.
    /// </summary>
    private void StepIsland(StepLane lane, int island, double start, double end)
    {
        int first = _islandStart[island];
        int last = _islandStart[island + 1];
        int pairFirst = _islandPairStart[island];
        int pairLast = _islandPairStart[island + 1];
        double t = double.PositiveInfinity;
        long guard = 16;
        _heapCount = 0;
        for (int d = 0; d < _dirtyCount; d++)
        {
            _dirtyMark[_dirty[d]] = 0;
        }

        _dirtyCount = 0;
        _round = 0;
        _heldFrameCount = 0;
        _steppingIsland = island;
        for (int k = first; k < last; k++)
        {
            int i = _islandMembers[k];
            ref BodyState b = ref _body[i];
            double clock = (b.Flags & BodyFlags.Lagging) != 0 ? b.Clock : start;
            _loopClock[i] = clock;
            t = Math.Min(t, clock);
            if ((b.Flags & BodyFlags.Depenetrate) != 0)
            {
                b.Flags &= ~BodyFlags.Depenetrate;
                if (b.Mode == BodyMode.FreeSpace)
                {
                    Depenetrate(lane, i);
                }
            }

            _previous[i] = SampleOf(i);
            // (Its events here may change the collision its reach proof was made for.)
            ForgetReachProof(i);
            _loopLimit[i] = double.PositiveInfinity;
            _loopBudget[i] = EventBudget(end - start) * (clock < start ? 2 : 1);
            _ownRound[i] = 0;
            guard += 3L * _loopBudget[i] + 4;
        }

        for (int k = first; k < last; k++)
        {
            int i = _islandMembers[k];
            _loopStatus[i] = _loopClock[i] > t ? Waiting : Active;
            MarkChanged(i);
        }


        ResetPausedSearches(pairFirst, pairLast);
        for (int q = pairFirst; q < pairLast; q++)
        {
            _pairRound[q] = 0;
            _pairLastHit[q] = double.NegativeInfinity;
            _pairHits[q] = 0;
        }

        while (guard-- > 0)
        {
            if (_dirtyCount > 0)
            {
                RefreshChanged(lane, t, end);
            }

            IslandRounds++;
            if (!PopEvent(out IslandEntry next, end))
            {
                t = end;
                break;
            }

            if (next.Key >= PairEntry)
            {
                if (!(next.Time < end))
                {
                    // Every own event left is later still (own events come first at equal times): the step is done.
                    t = end;
                    break;
                }

                t = next.Time;
                int best = (int)(next.Key - PairEntry);
                int a = (int)(_islandPairs[best] >> 32);
                int b = (int)(uint)_islandPairs[best];
                // Spent: a new search (or a change of either body) stamps the pair's next entry.
                _pairStamp[best]++;
                EnsureAt(a, t);
                EnsureAt(b, t);
                CarrySupported(first, last, a, t);
                CarrySupported(first, last, b, t);
                ToiResult r = _pairResult[best];
                bool bothActive = _loopStatus[a] == Active && _loopStatus[b] == Active;
                bool stalled = r.Outcome is ToiOutcome.Touching or ToiOutcome.Stalled;
                if (bothActive && stalled && r.Time > _pairSearchedAt[best])
                {
                    // Proved apart up to here: search on from here (nothing changed: the frames noted stay as they are).
                    _heldFrameCount = 0;
                    RefreshPair(best, t, end);
                }
                else if (bothActive && (stalled || r.Separation < -TimeOfImpact.Slack || ++_pairHits[best] > StuckPairHits))
                {
                    // No progress (touching without closing or leaving, overlapping, or hitting again and again while both
                    // squash against other things): a contact resolved now, so that neither body stops and lags.
                    _pairLastHit[best] = t;
                    WatchCollision(0, a);
                    WatchCollision(1, b);
                    _ = ResolvePairContact(lane, a, b, t);
                    KeepHeldFrames(t);
                    ChangedPair(a, b, t, end);
                    FreeWhereThePartnerLeft(lane, 0, t, end);
                    FreeWhereThePartnerLeft(lane, 1, t, end);
                }
                else if (bothActive)
                {
                    _pairLastHit[best] = t;
                    WatchCollision(0, a);
                    WatchCollision(1, b);
                    ApplyBodyImpact(lane, a, b, t, r.Point, r.Normal);
                    KeepHeldFrames(t);
                    ChangedPair(a, b, t, end);
                    FreeWhereThePartnerLeft(lane, 0, t, end);
                    FreeWhereThePartnerLeft(lane, 1, t, end);
                }
                else
                {
                    // About to run into a body that waits (its state is ahead, at its own clock) or has stopped: that
                    // body is an immovable obstacle for this contact, and the active one is resolved against it rather
                    // than stopped (two bodies stopping each other would lag for ever).
                    int moving = _loopStatus[a] == Active ? a : b;
                    int still = moving == a ? b : a;
                    WatchCollision(0, moving);
                    bool resolved = ResolvePairContact(lane, moving, still, t, bStill: true);
                    KeepHeldFrames(t);
                    FreeWhereThePartnerLeft(lane, 0, t, end);
                    if (!resolved)
                    {
                        // Neither gives way, but the moving body must not be left inside the still one (a box whose pose
                        // changed at a slide's start, its axis and stretch set at once for its new velocity, stood 2 cm
                        // inside a body that had stopped beside it, and stopped there too): it is pushed out of it first.
                        if (SeparateFromStill(lane, moving, still, t))
                        {
                            Changed(moving, t, end);
                        }

                        // Squeezed between a collider and a body that is not at this instant yet: it holds still there
                        // until that body's clock (a hitch of at most the other's lag), or lags with a body that stopped.
                        if (_loopStatus[still] == Waiting)
                        {
                            FreeForContact(lane, moving, t);
                            SetVelocityState(moving, Vector3.Zero);
                            RebaseFree(moving, _loopClock[still]);
                            _loopClock[moving] = _loopClock[still];
                            _loopStatus[moving] = Waiting;
                            MarkChanged(moving);
                        }
                        else
                        {
                            StopInIsland(moving);
                        }

                        continue;
                    }

                    Changed(still, _loopClock[still], end);
                    Changed(moving, t, end);
                    if (--_loopBudget[moving] <= 0)
                    {
                        StopInIsland(moving);
                    }
                }

                continue;
            }

            int who = (int)next.Key;
            if (next.Time > end)
            {
                t = end;
                break;
            }

            t = next.Time;
            _ownStamp[who]++;
            EnsureAt(who, t);
            if (_ownKind[who] == 1)
            {
                _loopStatus[who] = Active;
                Changed(who, t, end);
                continue;
            }

            ref readonly BodyEvent e = ref _ownEvent[who];
            if (_ownKind[who] == 0 && e.Kind != BodyEventKind.Stall && !(t < end))
            {
                // A predicted event at the step's very end waits for the next step, as a pair's does: applied now, its change
                // of mode could move the body (a slide's pose, no longer stretched along the motion, 1.9 mm into a body it
                // had just been pushed clear of) where no pair search has time left to look (seed 0000c3-Xy0Po).
                continue;
            }

            if (_ownKind[who] == 2 || e.Kind == BodyEventKind.Stall || _loopBudget[who]-- <= 0)
            {
                StopInIsland(who);
                continue;
            }

            BodyEvent applied = e;
            CarrySupported(first, last, who, t);
            WatchCollision(0, who);
            Apply(lane, who, applied);
            KeepHeldFrames(t);
            Changed(who, t, end);
            FreeWhereThePartnerLeft(lane, 0, t, end);
            FreeIfThePartnerLeft(lane, who, t, end);
        }

        AdvanceIsland(first, last, t);
        for (int k = first; k < last; k++)
        {
            int i = _islandMembers[k];
            if (_loopStatus[i] == Active && guard < 0)
            {
                _loopStatus[i] = Stopped;
                _loopClock[i] = t;
            }

            ref BodyState after = ref _body[i];
            if (_loopStatus[i] != Active || _loopClock[i] < end)
            {
                after.Flags |= BodyFlags.Lagging;
                after.Clock = _loopStatus[i] == Active ? t : _loopClock[i];
                _clearUntil[i] = double.NegativeInfinity;
                HoldFreePose(lane, i, after.Clock);
            }
            else
            {
                after.Flags &= ~BodyFlags.Lagging;
                if (after.Mode == BodyMode.FreeSpace && !_lift[i].Active)
                {
                    _clearUntil[i] = Clearance(lane, i, end);
                }
            }

            AssertBodyInvariants(i);
        }

    }

    /// <summary>Both bodies of a pair changed at <paramref name="time"/>; each spends one event of its budget (and stops when it is spent).</summary>
    private void ChangedPair(int a, int b, double time, double end)
    {
        Changed(a, time, end);
        Changed(b, time, end);
        if (--_loopBudget[a] <= 0)
        {
            StopInIsland(a);
        }

        if (--_loopBudget[b] <= 0)
        {
            StopInIsland(b);
        }
    }

    /// <summary>Body <paramref name="i"/>'s prediction and its pairs' searches are void: they are done again at the start of the next round.</summary>
    private void MarkChanged(int i)
    {
        _ownStamp[i]++;
        if (_dirtyMark[i] == 0)
        {
            _dirtyMark[i] = 1;
            _dirty[_dirtyCount++] = i;
        }
    }

    /// <summary>
    /// Predicts again every changed body (and the bodies resting on one of them) and searches again each of their pairs
    /// once, at the loop's time <paramref name="t"/>; each result goes into the heap stamped with its version.
    /// </summary>
    private void RefreshChanged(StepLane lane, double t, double end)
    {
        int round = ++_round;
        // First every body whose pose reads a changed body's state (resting on it, or squashing against it as a body
        // support): it moves differently with it, so its prediction and all its pairs' searches are void too. It joins
        // the changed bodies (this loop reaches it, so chains up a stack follow). All are marked before any is
        // predicted: marked after its prediction (a box squashing against a body listed after it), a body's predicted
        // event went stale and was never predicted again this round, and the box, its floor contact lost, was carried
        // 4.7 cm into the floor (crowd seed 0000c3-Xy0Fj).
        for (int d = 0; d < _dirtyCount; d++)
        {
            int i = _dirty[d];
            for (int k = _adjStart[i]; k < _adjStart[i + 1]; k++)
            {
                long key = _islandPairs[_adjPairs[k]];
                int j = (int)(key >> 32) == i ? (int)(uint)key : (int)(key >> 32);
                if (ReadsBodyState(j, i))
                {
                    MarkChanged(j);
                }
            }
        }

        // Then every changed body's reach over the rest of the step (its pairs' culls read both bodies' reaches).
        for (int d = 0; d < _dirtyCount; d++)
        {
            int i = _dirty[d];
            // (Marks stay set until every changed body is refreshed: a body reached twice, or two bodies reading each
            // other, join the list once.)
            RefreshOwn(lane, i, t, end, round);
            for (int k = _adjStart[i]; k < _adjStart[i + 1]; k++)
            {
                long key = _islandPairs[_adjPairs[k]];
                int j = (int)(key >> 32) == i ? (int)(uint)key : (int)(key >> 32);
                // A body resting on a body's plain contact frame only reads it when it wakes: predicted again.
                if (!ReadsBodyState(j, i) && _body[j].Mode == BodyMode.Rest && _rest[j].Support.IsBody)
                {
                    RefreshOwn(lane, j, t, end, round);
                }
            }
        }

        for (int d = 0; d < _dirtyCount; d++)
        {
            int i = _dirty[d];
            EnsureAt(i, t);
            BodyPath path = MakeBodyPath(i, t, _loopStatus[i] != Active);
            path.PoseAt(0.0, out TrajectoryPose pose);
            _reachCenter[i] = pose.Center;
            // Until its next own event: the body changes there (every own event marks it), and its pairs are searched again.
            _reachRadius[i] = path.Reach + (_ownTime[i] > t ? path.MaxDisplacement(0.0, _ownTime[i] - t) : 0f) + 2f * ContactTolerance;
        }

        for (int d = 0; d < _dirtyCount; d++)
        {
            int i = _dirty[d];
            for (int k = _adjStart[i]; k < _adjStart[i + 1]; k++)
            {
                int q = _adjPairs[k];
                long key = _islandPairs[q];
                int j = (int)(key >> 32) == i ? (int)(uint)key : (int)(key >> 32);
                if (_pairRound[q] == round)
                {
                    continue;
                }

                _pairRound[q] = round;
                // Each reach holds while its body keeps the motion it had when the reach was drawn (any change marks it):
                // reaches apart, the pair cannot meet this step, and no search is needed.
                float within = _reachRadius[i] + _reachRadius[j];
                if ((_reachCenter[i] - _reachCenter[j]).LengthSquared() > (double)within * within)
                {
                    _pairStamp[q]++;
                    DropPausedSearch(q);
                    _pairResult[q] = default;
                    continue;
                }

                RefreshPair(q, t, end);
            }
        }

        for (int d = 0; d < _dirtyCount; d++)
        {
            _dirtyMark[_dirty[d]] = 0;
        }

        _dirtyCount = 0;
    }

    /// <summary>
    /// True when body <paramref name="j"/>'s pose is computed from body <paramref name="i"/>'s current state: it rests,
    /// slides or squashes against a body support on <paramref name="i"/> (<see cref="SurfaceKind.Body"/>), whose frame
    /// follows <paramref name="i"/>'s motion as it is now. When that motion changes, so does <paramref name="j"/>'s.
    /// </summary>
    private bool ReadsBodyState(int j, int i) => _body[j].Mode switch
    {
        BodyMode.Rest => _rest[j].Support.Kind == SurfaceKind.Body && _rest[j].Support.Index == i,
        BodyMode.Collision => _collision[j].Surface.Kind == SurfaceKind.Body && _collision[j].Surface.Index == i,
        BodyMode.Slide => _slide[j].Support.Kind == SurfaceKind.Body && _slide[j].Support.Index == i,
        _ => false,
    };

    /// <summary>Body <paramref name="i"/>'s next own event from <paramref name="t"/> (its wait's end, its own event or its bounds' edge), into the heap.</summary>
    private void RefreshOwn(StepLane lane, int i, double t, double end, int round)
    {
        if (_ownRound[i] == round)
        {
            return;
        }

        _ownRound[i] = round;
        int stamp = ++_ownStamp[i];
        byte status = _loopStatus[i];
        _ownTime[i] = end;
        if (status == Stopped)
        {
            return;
        }

        if (status == Waiting)
        {
            _ownKind[i] = 1;
            _ownTime[i] = Math.Min(end, _loopClock[i]);
            PushEntry(_loopClock[i], i, stamp);
            return;
        }

        EnsureAt(i, t);
        Predict(lane, i, t, end, out _ownEvent[i]);
        double et = _ownEvent[i].Kind == BodyEventKind.None ? double.PositiveInfinity : _ownEvent[i].Time;
        _ownKind[i] = 0;
        if (_loopLimit[i] < et)
        {
            et = _loopLimit[i];
            _ownKind[i] = 2;
        }

        if (et <= end)
        {
            _ownTime[i] = et;
            PushEntry(et, i, stamp);
        }
    }

    /// <summary>
    /// Searches pair <paramref name="q"/> from <paramref name="t"/> to the step's end (a body that waits or has stopped
    /// held still) and queues its contact; a pair of two bodies that cannot move now, or that is held (squashing against
    /// each other, or resting one on the other), has no entry until either body changes.
    /// </summary>
    private void RefreshPair(int q, double t, double end)
    {
        int stamp = ++_pairStamp[q];
        DropPausedSearch(q);
        int a = (int)(_islandPairs[q] >> 32);
        int b = (int)(uint)_islandPairs[q];
        byte sa = _loopStatus[a];
        byte sb = _loopStatus[b];
        if ((sa != Active && sb != Active) || PairHeld(a, b) || !(end > t))
        {
            return;
        }

        EnsureAt(a, t);
        EnsureAt(b, t);
        var pair = new BodyPair { World = this, BodyA = a, BodyB = b, A = MakeBodyPath(a, t, sa != Active), B = MakeBodyPath(b, t, sb != Active) };
        // Only until either body's next own event: whatever it does there marks the body changed and this pair is
        // searched again from there.
        double horizon = Math.Min(end, Math.Min(_ownTime[a], _ownTime[b])) - t;
        _pairSearchedAt[q] = t;
        if (ProvedApart(ref pair, horizon))
        {
            _pairResult[q] = default;
            return;
        }

        // Bodies that touch without closing (side by side) end the search after a few steps; it resumes there. The
        // search may pause once it has proved the pair apart past the queue's earliest entry, and its result is queued
        // when it ends (CartoonWorld.PairSearchSlices.cs).
        IslandSearches++;
        float d = pair.Distance(0.0, out Double3 point, out Vector3 normal);
        var progress = ToiProgress.From(d, point, normal);
        if (StartPairSearch(q, ref pair, t, horizon, ref progress, stamp, out ToiResult r))
        {
            QueuePairResult(q, t, r, stamp);
        }
    }

    /// <summary>
    /// The result <paramref name="r"/> of pair <paramref name="q"/>'s search from world time <paramref name="t"/> (local
    /// times), made absolute, kept and queued with <paramref name="stamp"/> unless the pair stays apart.
    /// </summary>
    private void QueuePairResult(int q, double t, ToiResult r, int stamp)
    {
        r.Time += t;
        if (r.Outcome == ToiOutcome.Hit && !(r.Time > _pairLastHit[q]))
        {
            // The pair's contact was applied at this instant already and they still close (bodies squashing
            // against other things, each holding the other queued): no progress, so a contact to resolve.
            r.Outcome = ToiOutcome.Touching;
        }
        else if (r.StartSeparation < -TimeOfImpact.Slack)
        {
            // Overlapping where the search starts (created or moved so): no progress either (a later "hit" is
            // only the overlap seen again), so they are pushed apart rather than left to pass through.
            r.Outcome = ToiOutcome.Touching;
            r.Time = t;
        }

        _pairResult[q] = r;
        if (r.Outcome != ToiOutcome.Separated)
        {
            PushEntry(r.Time, PairEntry + q, stamp);
        }
    }

    /// <summary>
    /// True when the pair cannot come within the contact skin before <paramref name="horizon"/>: the centres are further
    /// apart than both reaches plus the most any point of either can move (the bounds the collider culls use, with their
    /// skin), so the search could only confirm it. Most pairs of a crowd's island end here.
    /// </summary>
    private static bool ProvedApart(ref BodyPair pair, double horizon)
    {
        pair.A.PoseAt(0.0, out TrajectoryPose a);
        pair.B.PoseAt(0.0, out TrajectoryPose b);
        double gap = (a.Center - b.Center).Length() - pair.A.Reach - pair.B.Reach;
        if (gap > pair.A.MaxDisplacement(0.0, horizon) + pair.B.MaxDisplacement(0.0, horizon) + 4f * ContactTolerance)
        {
            return true;
        }

        if (ApartAlongCentres(ref pair, a, b, horizon))
        {
            return true;
        }

        // Two bodies in free flight under the same gravity: their centres' difference moves on a straight line (gravity
        // cancels), so its nearest approach over the horizon is exact; every point lies within its body's reach.
        ref readonly FreeTrajectory fa = ref pair.A.Free;
        ref readonly FreeTrajectory fb = ref pair.B.Free;
        if (pair.A.Still || pair.B.Still || pair.A.Mode != BodyMode.FreeSpace || pair.B.Mode != BodyMode.FreeSpace || fa.Lift || fb.Lift || fa.Gravity != fb.Gravity)
        {
            return false;
        }

        Double3 c = a.Center - b.Center;
        var w = new Double3(fa.Velocity.X - (double)fb.Velocity.X, fa.Velocity.Y - (double)fb.Velocity.Y, fa.Velocity.Z - (double)fb.Velocity.Z);
        double ww = Double3.Dot(w, w);
        double tau = ww > 0.0 ? Math.Clamp(-Double3.Dot(c, w) / ww, 0.0, horizon) : 0.0;
        var nearest = new Double3(c.X + w.X * tau, c.Y + w.Y * tau, c.Z + w.Z * tau);
        double reach = pair.A.Reach + pair.B.Reach + 4f * ContactTolerance;
        return nearest.Length() > reach * (1.0 + 1e-5) + 1e-6;
    }

    /// <summary>Advancement steps <see cref="ApartAlongCentres"/> takes before it leaves a pair to the search.</summary>
    private const int CentreLineSteps = 8;

    /// <summary>
    /// True when the pair's separation along the line between the centres (A's lowest extent along it less B's highest,
    /// a lower bound on their distance) stays above the skin plus a margin for GJK's tolerance and round-off over
    /// [0, <paramref name="horizon"/>]: conservative advancement by each body's bound along that line
    /// (<see cref="BodyPath.ApproachAlong"/>), the line taken again at each step's start, with support queries instead
    /// of distances. Then no distance the search measures can come within the skin, and it could only end Separated.
    /// The poses' extents replace the reaches of the test above, and a colliding body's bound along the line its
    /// displacement, so far more pairs end here.
    /// </summary>
    private static bool ApartAlongCentres(ref BodyPair pair, in TrajectoryPose a0, in TrajectoryPose b0, double horizon)
    {
        CartoonWorld world = pair.World;
        ref readonly Shapes.ShapeDef shapeA = ref world._shape[pair.BodyA];
        ref readonly Shapes.ShapeDef shapeB = ref world._shape[pair.BodyB];
        TrajectoryPose a = a0, b = b0;
        double tau = 0.0;
        for (int step = 0; step < CentreLineSteps; step++)
        {
            if (step > 0)
            {
                pair.A.PoseAt(tau, out a);
                pair.B.PoseAt(tau, out b);
            }

            Double3 between = a.Center - b.Center;
            double length = between.Length();
            if (!(length > 1e-6))
            {
                return false;
            }

            Vector3 u = (between * (1.0 / length)).ToVector3();
            Vector3 lowA = ShapeSupport.SupportWorld(shapeA, a.Local, -u);
            Vector3 highB = ShapeSupport.SupportWorld(shapeB, b.Local, u);
            double separation = Double3.Dot(between, u) + Vector3.Dot(lowA, u) - Vector3.Dot(highB, u);
            // GJK's distance is within 1e-6 of the Minkowski difference's size (about the centres' distance and both reaches).
            double gap = separation - ContactTolerance - (1e-4 + 4e-6 * (length + pair.A.Reach + pair.B.Reach));
            if (!(gap > 0.0))
            {
                return false;
            }

            // The largest advance whose bound stays within the gap (the bound grows with the interval).
            double next = horizon;
            bool safe = false;
            for (int k = 0; k < 6; k++)
            {
                double approach = pair.A.ApproachAlong(u, tau, next) + pair.B.ApproachAlong(-u, tau, next);
                if (approach < gap)
                {
                    safe = true;
                    break;
                }

                next = tau + (next - tau) * 0.9 * gap / approach;
            }

            if (!safe || !(next > tau))
            {
                return false;
            }

            if (next >= horizon)
            {
                return true;
            }

            tau = next;
        }

        return false;
    }

    /// <summary>Moves every active body of the island along its motion to <paramref name="time"/>.</summary>
    private void AdvanceIsland(int first, int last, double time)
    {
        for (int k = first; k < last; k++)
        {
            EnsureAt(_islandMembers[k], time);
        }
    }

    /// <summary>Moves active body <paramref name="i"/> along its motion to <paramref name="time"/> when it is behind (bodies are moved only when looked at).</summary>
    private void EnsureAt(int i, double time)
    {
        if (_loopStatus[i] == Active && _loopClock[i] < time)
        {
            Advance(i, time);
            _loopClock[i] = time;
        }
    }

    /// <summary>Body <paramref name="i"/> stops where it is (its clock stays there; it lags into the next step).</summary>
    private void StopInIsland(int i)
    {
        _loopStatus[i] = Stopped;
        MarkChanged(i);
    }

    /// <summary>
    /// Body <paramref name="i"/>'s motion changed at <paramref name="time"/>: its own prediction and its pairs' are void,
    /// so are those of bodies resting on it, and it may now leave its swept bounds before the step ends.
    /// </summary>
    private void Changed(int i, double time, double end)
    {
        MarkChanged(i);
        MarkSupportedChanged(i, 0);
        if (_loopStatus[i] != Active)
        {
            return;
        }

        // The bounds were drawn for the motion at the step's start: a push by another body may carry it out of them.
        double horizon = end - time;
        float kinematic = _kinematicMoving > 0 ? KinematicSpeedBound() : 0f;
        float speed = SpeedBound(i, time, horizon, kinematic, out float extra);
        Vector3 p = LimitAnchor(i, time, out float within);
        Aabb box = _sweptBounds[i];
        Vector3 inside = Vector3.Min(p - box.Min, box.Max - p);
        // After the collision the body is free again within one reach of its centre, itself within the arm of the anchor.
        float margin = MathF.Min(inside.X, MathF.Min(inside.Y, inside.Z)) - MathF.Max(within, 2f * BodyReach(i)) - BoundsSlack(p) - extra;
        if (RiderTravelBound(i, time, end, speed) * 1.001f <= margin)
        {
            _loopLimit[i] = double.PositiveInfinity;
            return;
        }

        _loopLimit[i] = time + Math.Max(0.0, margin) / (speed * 1.001);
    }

    /// <summary>
    /// How far body <paramref name="i"/>'s centre can travel from <paramref name="time"/> to <paramref name="end"/> at
    /// most <paramref name="speed"/> (its <see cref="SpeedBound"/>): for a body resting or sliding on another body, the
    /// supporting body's displacement bound over that interval stands for its speed bound times the interval. The speed
    /// bound spreads two steps of a squashing support's motion over one (with each pending push ten times over): a ball
    /// that began to slide on a box squashing on the floor 16 ms before the step's end was stopped 2.4 ms short of it,
    /// its bound 49 m/s, and compared at its own clock with the box at the step's end, 3.7 mm into it.
    /// </summary>
    private float RiderTravelBound(int i, double time, double end, float speed)
    {
        float horizon = (float)Math.Max(0.0, end - time);
        float travel = speed * horizon;
        ref readonly BodyState b = ref _body[i];
        float reach = b.BoundingRadius * KeptMaxScale(i);
        if (b.Mode == BodyMode.Rest && _rest[i].Support.Kind == SurfaceKind.Body)
        {
            ref readonly Surface s = ref _rest[i].Support;
            float far = _rest[i].CenterOffset.Length() + reach;
            return MathF.Min(travel, MathF.Max(0f, speed - SurfaceSpeedBound(s, far)) * horizon + BodySupportDisplacement(s, far, time, end));
        }

        if (b.Mode == BodyMode.Slide && _slide[i].Support.Kind == SurfaceKind.Body)
        {
            ref readonly Surface s = ref _slide[i].Support;
            float far = reach + b.Extent;
            return MathF.Min(travel, MathF.Max(0f, speed - SurfaceSpeedBound(s, far)) * horizon + BodySupportDisplacement(s, far, time, end));
        }

        return travel;
    }

    /// <summary>
    /// Sorts the island events (pushed from <paramref name="first"/> on, in time order per body) by body, stably, so that
    /// merged with the other bodies' events the stream stays in body order.
    /// </summary>
    private int SortIslandEvents(StepLane lane, int first)
    {
        int count = lane.EventCount - first;
        if (count <= 0)
        {
            return 0;
        }

        if (_eventKeys.Length < count)
        {
            Array.Resize(ref _eventKeys, Math.Max(count, 2 * _eventKeys.Length));
            Array.Resize(ref _islandEvents, _eventKeys.Length);
        }

        for (int k = 0; k < count; k++)
        {
            _eventKeys[k] = ((long)lane.Events[first + k].Body.Index << 32) | (uint)k;
        }

        Array.Sort(_eventKeys, 0, count);
        for (int k = 0; k < count; k++)
        {
            _islandEvents[k] = lane.Events[first + (int)(uint)_eventKeys[k]];
        }

        lane.EventCount = first;
        return count;
    }
}
