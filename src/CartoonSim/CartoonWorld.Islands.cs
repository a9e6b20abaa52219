using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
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
    private byte[] _ownValid = [];
    private byte[] _loopStatus = [];
    private int[] _loopBudget = [];
    private double[] _loopLimit = [];
    private double[] _loopClock = [];
    private ToiResult[] _pairResult = new ToiResult[16];
    private byte[] _pairValid = new byte[16];
    private double[] _pairLastHit = new double[16];
    private double[] _pairSearchedAt = new double[16];
    private long[] _eventKeys = new long[16];
    private CartoonEvent[] _islandEvents = new CartoonEvent[16];

    private const byte Active = 0, Waiting = 1, Stopped = 2;

    /// <summary>Islands found for the current step (tests).</summary>
    internal int IslandCount => _islandCount;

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
        Array.Resize(ref _ownValid, n);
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
        float reach = b.BoundingRadius * b.MaxScale(_deformation);
        switch (b.Mode)
        {
            case BodyMode.Collision:
                // The squash and turn keep the body within two reaches of the contact point (LimitAnchor): only the
                // surface's motion carries that point, and the take-off speed is the velocity state.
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
        // Three reaches about the anchor: whatever collision the body enters during the step keeps it within two of the
        // contact point, which lies within one of its path (so a bounce off a collider never stops it at its bounds).
        Vector3 p = LimitAnchor(i, time, out _);
        float r = 3f * BodyReach(i) + speed * (float)horizon * 1.001f + extra + BoundsSlack(p);
        return new Aabb(p - new Vector3(r), p + new Vector3(r));
    }

    /// <summary>
    /// The point body <paramref name="i"/> stays near at <paramref name="time"/>: its centre (within one reach), or while
    /// it collides the contact point (within its arm plus its reach: two reaches).
    /// </summary>
    private Vector3 LimitAnchor(int i, double time, out float within)
    {
        if (_body[i].Mode == BodyMode.Collision)
        {
            within = _collision[i].CenterOffset.Length() + BodyReach(i);
            return SurfaceFrameAt(_collision[i].Surface, time).Origin.ToVector3();
        }

        within = BodyReach(i);
        return CenterOf(i).ToVector3();
    }

    /// <summary>Largest distance of any point of body <paramref name="i"/> from its centre this step (a take-off lift doubles it), with the contact skin.</summary>
    private float BodyReach(int i) => _body[i].BoundingRadius * _body[i].MaxScale(_deformation) * (_lift[i].Active ? 2f : 1f) + 4f * ContactTolerance;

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
            _sapKeys[k] = bounds.Min.X;
            _unionParent[i] = i;
        }

        SortAlongX(kept);
        for (int k = 0; k < kept; k++)
        {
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
            Array.Resize(ref _pairValid, _bodyPairs.Length);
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
    /// island's bodies (time of impact with both motions); moves every body of the island to that instant and applies it.
    /// Equal times go to the body's own event, then to the lower slot; the budget is the bodies' event budgets.
    /// </summary>
    private void StepIsland(StepLane lane, int island, double start, double end)
    {
        int first = _islandStart[island];
        int last = _islandStart[island + 1];
        int pairFirst = _islandPairStart[island];
        int pairLast = _islandPairStart[island + 1];
        double t = double.PositiveInfinity;
        long guard = 16;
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
            _ownValid[i] = 0;
            _loopLimit[i] = double.PositiveInfinity;
            _loopBudget[i] = EventBudget(end - start) * (clock < start ? 2 : 1);
            guard += 3L * _loopBudget[i] + 4;
        }

        for (int k = first; k < last; k++)
        {
            int i = _islandMembers[k];
            _loopStatus[i] = _loopClock[i] > t ? Waiting : Active;
        }

        for (int q = pairFirst; q < pairLast; q++)
        {
            _pairValid[q] = 0;
            _pairLastHit[q] = double.NegativeInfinity;
            _pairHits[q] = 0;
        }

        while (guard-- > 0)
        {
            // The earliest own event (a body's own, the end of its wait, or the edge of its bounds).
            double w = double.PositiveInfinity;
            int who = -1;
            int whoKind = 0;
            for (int k = first; k < last; k++)
            {
                int i = _islandMembers[k];
                byte status = _loopStatus[i];
                if (status == Stopped)
                {
                    continue;
                }

                if (status == Waiting)
                {
                    if (_loopClock[i] < w)
                    {
                        w = _loopClock[i];
                        who = i;
                        whoKind = 1;
                    }

                    continue;
                }

                if (_ownValid[i] == 0)
                {
                    EnsureAt(i, t);
                    Predict(lane, i, t, end, out _ownEvent[i]);
                    _ownValid[i] = 1;
                }

                double et = _ownEvent[i].Kind == BodyEventKind.None ? double.PositiveInfinity : _ownEvent[i].Time;
                int kind = 0;
                if (_loopLimit[i] < et)
                {
                    et = _loopLimit[i];
                    kind = 2;
                }

                if (et < w)
                {
                    w = et;
                    who = i;
                    whoKind = kind;
                }
            }

            if (w > end)
            {
                w = end;
                who = -1;
            }

            // The earliest closing contact of a pair before it.
            double pw = w;
            int best = -1;
            for (int q = pairFirst; q < pairLast; q++)
            {
                int a = (int)(_islandPairs[q] >> 32);
                int b = (int)(uint)_islandPairs[q];
                byte sa = _loopStatus[a];
                byte sb = _loopStatus[b];
                if ((sa != Active && sb != Active) || PairHeld(a, b))
                {
                    continue;
                }

                if (_pairValid[q] == 0)
                {
                    if (!(end > t))
                    {
                        continue;
                    }

                    // Searched to the step's end: the result holds until either body's motion changes (one search per
                    // change, not per round).
                    EnsureAt(a, t);
                    EnsureAt(b, t);
                    var pair = new BodyPair { World = this, BodyA = a, BodyB = b, A = MakeBodyPath(a, t, sa != Active), B = MakeBodyPath(b, t, sb != Active) };
                    // Bodies that touch without closing (side by side) end the search after a few steps; it resumes there.
                    TimeOfImpact.Search(ref pair, end - t, out ToiResult r, PendingTouchSteps);
                    r.Time += t;
                    _pairSearchedAt[q] = t;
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
                    _pairValid[q] = 1;
                }

                ref readonly ToiResult result = ref _pairResult[q];
                if (result.Outcome != ToiOutcome.Separated && result.Time < pw)
                {
                    pw = result.Time;
                    best = q;
                }
            }

            if (best >= 0)
            {
                t = pw;
                int a = (int)(_islandPairs[best] >> 32);
                int b = (int)(uint)_islandPairs[best];
                EnsureAt(a, t);
                EnsureAt(b, t);
                CarrySupported(first, last, a, t);
                CarrySupported(first, last, b, t);
                ToiResult r = _pairResult[best];
                bool bothActive = _loopStatus[a] == Active && _loopStatus[b] == Active;
                bool stalled = r.Outcome is ToiOutcome.Touching or ToiOutcome.Stalled;
                if (bothActive && stalled && r.Time > _pairSearchedAt[best])
                {
                    // Proved apart up to here: search on from here.
                    _pairValid[best] = 0;
                }
                else if (bothActive && (stalled || r.Separation < -TimeOfImpact.Slack || ++_pairHits[best] > StuckPairHits))
                {
                    // No progress (touching without closing or leaving, overlapping, or hitting again and again while both
                    // squash against other things): a contact resolved now, so that neither body stops and lags.
                    _pairLastHit[best] = t;
                    _ = ResolvePairContact(lane, a, b, t);
                    ChangedPair(first, last, pairFirst, pairLast, a, b, t, end);
                }
                else if (bothActive)
                {
                    _pairLastHit[best] = t;
                    ApplyBodyImpact(lane, a, b, t, r.Point, r.Normal);
                    ChangedPair(first, last, pairFirst, pairLast, a, b, t, end);
                }
                else
                {
                    // About to run into a body that waits (its state is ahead, at its own clock) or has stopped: that
                    // body is an immovable obstacle for this contact, and the active one is resolved against it rather
                    // than stopped (two bodies stopping each other would lag for ever).
                    int moving = _loopStatus[a] == Active ? a : b;
                    int still = moving == a ? b : a;
                    if (!ResolvePairContact(lane, moving, still, t, bStill: true))
                    {
                        // Squeezed between a collider and a body that is not at this instant yet: it holds still there
                        // until that body's clock (a hitch of at most the other's lag), or lags with a body that stopped.
                        if (_loopStatus[still] == Waiting)
                        {
                            FreeForContact(lane, moving, t);
                            SetVelocityState(moving, Vector3.Zero);
                            RebaseFree(moving, _loopClock[still]);
                            _loopClock[moving] = _loopClock[still];
                            _loopStatus[moving] = Waiting;
                            InvalidatePairs(pairFirst, pairLast, moving);
                            _ownValid[moving] = 0;
                        }
                        else
                        {
                            StopInIsland(pairFirst, pairLast, moving);
                        }

                        continue;
                    }

                    Changed(first, last, pairFirst, pairLast, still, _loopClock[still], end);
                    Changed(first, last, pairFirst, pairLast, moving, t, end);
                    if (--_loopBudget[moving] <= 0)
                    {
                        StopInIsland(pairFirst, pairLast, moving);
                    }
                }

                continue;
            }

            t = w;
            if (who < 0)
            {
                break;
            }

            EnsureAt(who, t);

            if (whoKind == 1)
            {
                _loopStatus[who] = Active;
                Changed(first, last, pairFirst, pairLast, who, t, end);
                continue;
            }

            ref readonly BodyEvent e = ref _ownEvent[who];
            if (whoKind == 2 || e.Kind == BodyEventKind.Stall || _loopBudget[who]-- <= 0)
            {
                StopInIsland(pairFirst, pairLast, who);
                continue;
            }

            BodyEvent applied = e;
            CarrySupported(first, last, who, t);
            Apply(lane, who, applied);
            Changed(first, last, pairFirst, pairLast, who, t, end);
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
    private void ChangedPair(int first, int last, int pairFirst, int pairLast, int a, int b, double time, double end)
    {
        Changed(first, last, pairFirst, pairLast, a, time, end);
        Changed(first, last, pairFirst, pairLast, b, time, end);
        if (--_loopBudget[a] <= 0)
        {
            StopInIsland(pairFirst, pairLast, a);
        }

        if (--_loopBudget[b] <= 0)
        {
            StopInIsland(pairFirst, pairLast, b);
        }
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
    private void StopInIsland(int pairFirst, int pairLast, int i)
    {
        _loopStatus[i] = Stopped;
        InvalidatePairs(pairFirst, pairLast, i);
    }

    private void InvalidatePairs(int pairFirst, int pairLast, int i)
    {
        for (int q = pairFirst; q < pairLast; q++)
        {
            long key = _islandPairs[q];
            if ((int)(key >> 32) == i || (int)(uint)key == i)
            {
                _pairValid[q] = 0;
            }
        }
    }

    /// <summary>
    /// Body <paramref name="i"/>'s motion changed at <paramref name="time"/>: its own prediction and its pairs' are void,
    /// so are those of bodies resting on a body, and it may now leave its swept bounds before the step ends.
    /// </summary>
    private void Changed(int first, int last, int pairFirst, int pairLast, int i, double time, double end)
    {
        _ownValid[i] = 0;
        InvalidatePairs(pairFirst, pairLast, i);
        SupportedChanged(first, last, pairFirst, pairLast, i);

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
        if (speed * (float)horizon * 1.001f <= margin)
        {
            _loopLimit[i] = double.PositiveInfinity;
            return;
        }

        _loopLimit[i] = time + Math.Max(0.0, margin) / (speed * 1.001);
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
