using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Numerics;
using System.Threading;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

public sealed partial class CartoonWorld
{
    /// <summary>Longest accepted step (s): a one-hour hitch is still stepped exactly, anything longer is a caller bug.</summary>
    public const float MaxStepSeconds = 3600f;

    /// <summary>
    /// Advances the world by <paramref name="dt"/> seconds. Each body moves to the end of the step or to its next
    /// event, whichever comes first, and continues after it within the same step. Allocates nothing.
    /// </summary>
    /// <remarks>
    /// Stages: check the step, hand over events raised since the last step, start the kinematic colliders' motion, step
    /// every body (in parallel ranges when <see cref="WorkerCount"/> allows), finish the colliders' motion, advance the
    /// clock, merge the events in body order. Every body is stepped exactly once whatever an <see cref="IImpactResponse"/>
    /// throws; its exceptions are thrown together (an <see cref="AggregateException"/>) after the step is complete.
    /// </remarks>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="dt"/> is not in (0, <see cref="MaxStepSeconds"/>], or too short for a kinematic collider to reach its target within the speed limits; the world is unchanged.</exception>
    /// <exception cref="AggregateException">The impact hook threw (the step completed, with the default bounce for those impacts).</exception>
    public void Step(float dt)
    {
        if (!(dt > 0f) || !(dt <= MaxStepSeconds))
        {
            throw new ArgumentOutOfRangeException(nameof(dt), dt, $"dt must be in (0, {MaxStepSeconds}] seconds; got {dt}.");
        }

        ThrowIfStepping(nameof(Step));
        ValidateKinematicStep(dt);
        BeginEvents();
        ApplyHostReports(dt);
        double start = _time;
        double end = start + dt;
        _stepStart = start;
        BeginKinematicStep(dt);
        if (_kinematicMoving > 0)
        {
            ExcludeNearMovingKinematics(dt);
        }

        FindIslands(start, end);

        int lanes = LaneCount();
        LastLaneCount = lanes;
        for (int l = 0; l < lanes; l++)
        {
            StepLane lane = _lanes[l];
            lane.EventCount = 0;
            lane.ResponseFailures?.Clear();
            lane.ResponseFailureCount = 0;
            lane.Failure = null;
        }

        _stepping = true;
        int islandFirst = 0;
        try
        {
            if (lanes == 1)
            {
                StepRange(_lanes[0], 0, _bodyHighWater, start, end);
            }
            else
            {
                StepInParallel(lanes, start, end);
            }

            // Islands after the per-body pass: their bodies' bounds meet no other body's, so the order between them is free.
            islandFirst = _lanes[0].EventCount;
            if (_islandCount > 0)
            {
                StepIslands(_lanes[0], start, end);
            }
        }
        finally
        {
            _stepping = false;
        }

        int islandEvents = SortIslandEvents(_lanes[0], islandFirst);
        EndKinematicStep();
        _previousTime = start;
        _time = end;
        _stepCount++;
        AssertFiniteBodies();
        MergeLaneEvents(lanes, islandEvents);
        ThrowStepFailures(lanes);
    }

    /// <summary>How many lanes the last step used (tests).</summary>
    internal int LastLaneCount { get; private set; }

    /// <summary>Bytes allocated so far by the lanes that ran on pool threads (the stepping thread measures its own).</summary>
    internal long WorkerAllocatedBytes
    {
        get
        {
            long sum = 0;
            for (int l = 1; l < _lanes.Length; l++)
            {
                sum += _lanes[l].AllocatedBytes;
            }

            return sum;
        }
    }

    /// <summary>Bodies per lane below which splitting the step costs more than it saves.</summary>
    private const int MinBodiesPerLane = 512;

    private int LaneCount() => Math.Clamp(_bodyHighWater / MinBodiesPerLane, 1, _lanes.Length);

    /// <summary>
    /// Splits the bodies into <paramref name="lanes"/> contiguous ranges; the calling thread steps the first while the
    /// thread pool steps the others. Each range has its own buffers and touches only its own bodies, so the ranges are
    /// independent and the result is identical to a single-threaded step.
    /// </summary>
    private void StepInParallel(int lanes, double start, double end)
    {
        int chunk = (_bodyHighWater + lanes - 1) / lanes;
        _lanesDone.Reset(lanes - 1);
        for (int l = 1; l < lanes; l++)
        {
            StepLane lane = _lanes[l];
            lane.World = this;
            lane.First = l * chunk;
            lane.End = Math.Min(_bodyHighWater, (l + 1) * chunk);
            lane.Start = start;
            lane.Stop = end;
            lane.Done = _lanesDone;
            ThreadPool.UnsafeQueueUserWorkItem(lane, preferLocal: false);
        }

        try
        {
            StepRange(_lanes[0], 0, Math.Min(_bodyHighWater, chunk), start, end);
        }
        catch (Exception e)
        {
            _lanes[0].Failure = e;
        }
        finally
        {
            // The other lanes use the world's arrays: never return before they are done.
            _lanesDone.Wait();
        }
    }

    /// <summary>Steps bodies [<paramref name="first"/>, <paramref name="last"/>) from <paramref name="start"/> to <paramref name="end"/>.</summary>
    internal void StepRange(StepLane lane, int first, int last, double start, double end)
    {
        try
        {
            StepBodies(lane, first, last, start, end);
        }
        finally
        {
            // The collision pass's last straight poses (its batch holds bodies of this range only).
            if (lane.StraightCount > 0)
            {
                PoseStraightBatch(lane);
            }
        }
    }

    /// <summary>The passes and the per-body path over bodies [<paramref name="first"/>, <paramref name="last"/>) (<see cref="StepRange"/>).</summary>
    private void StepBodies(StepLane lane, int first, int last, double start, double end)
    {
        for (int i = first; i < last; i++)
        {
            // Free, on time, and nothing static within reach until after the step: no event can happen. Such bodies
            // (implying alive) go through the free pass in runs; i is then the first body after the run.
            i += AdvanceClearRun(i, last, end);
            if (i >= last)
            {
                break;
            }

            // Body i is not clear, or a clear one the run left to a mixed block. When enough of the 16 from it are clear,
            // those take one mixed block of the free pass and the others are stepped after it: the bodies of this pass are
            // independent (each touches only its own state and events), so the order among them changes no bit.
            uint lanes = MixedBlockLanes(i, last, end);
            if (lanes != 0u)
            {
                AdvanceMixedBlock512(lane, i, end, lanes);
                int blockEnd = i + 16;
                for (int k = i; k < blockEnd; k++)
                {
                    uint ahead = lanes >> (k - i);
                    if ((ahead & 1u) == 0u)
                    {
                        // (A steady driven run from k stops before the block's next clear body, which is stepped already.)
                        int stop = ahead == 0u ? blockEnd : k + BitOperations.TrailingZeroCount(ahead);
                        k += StepUnclear(lane, k, stop, start, end);
                    }
                }

                i = blockEnd - 1;
                continue;
            }

            i += StepUnclear(lane, i, last, start, end);
        }
    }

    /// <summary>
    /// Steps body <paramref name="i"/>, which is not clear, or the run of steady driven bodies from it (before
    /// <paramref name="last"/>); returns how many bodies after <paramref name="i"/> it stepped too.
    /// </summary>
    private int StepUnclear(StepLane lane, int i, int last, double start, double end)
    {
        // Driven bodies in steady flight go through the driven pass in runs the same way.
        int steady = AdvanceSteadyRun(i, last);
        if (steady > 0)
        {
            return steady - 1;
        }

        // Bodies resting quietly on static colliders go through the rest pass in runs the same way.
        int resting = AdvanceQuietRestRun(lane, i, last);
        if (resting > 0)
        {
            return resting - 1;
        }

        // And bodies whose collision goes on through the step with nothing else to find go through the collision pass.
        int colliding = AdvanceQuietCollisionRun(lane, i, last, start, end);
        if (colliding > 0)
        {
            return colliding - 1;
        }

        if (!_bodySlots[i].Alive || (_islandCount > 0 && _inIsland[i] != 0))
        {
            // (An island body is stepped with the others it may meet, after this pass.)
            return 0;
        }

        try
        {
            StepBody(lane, i, start, end);
        }
        catch (Exception e) when (e is not OutOfMemoryException)
        {
            // A defect: keep stepping the others; the step reports it when it completes.
            lane.Failure ??= e;
        }

        return 0;
    }

    /// <summary>The most events one body may go through in a step of <paramref name="dt"/> seconds: the def's budget per 1/60 s, at least that.</summary>
    private int EventBudget(double dt) => (int)Math.Min(int.MaxValue / 2, Math.Max(_maxEventsPerBodyPerStep, Math.Ceiling(_maxEventsPerBodyPerStep * dt * 60.0)));

    /// <summary>
    /// Moves body <paramref name="i"/> from its time (the step start, or its clock when it lags) to <paramref name="end"/>
    /// through every event in between, in time order: predict the next event, move there, apply it. A body that spends
    /// its event budget, or whose way ahead cannot be proved clear, stops where it is proved safe and carries the rest
    /// of the step into the next (it lags; it is never frozen and never tunnels).
    /// </summary>
    private void StepBody(StepLane lane, int i, double start, double end)
    {
        ref BodyState b = ref _body[i];
        if ((b.Flags & BodyFlags.Driven) != 0)
        {
            StepDriven(lane, i, start, end);
            return;
        }

        double t = (b.Flags & BodyFlags.Lagging) != 0 ? b.Clock : start;
        if ((b.Flags & BodyFlags.Depenetrate) != 0)
        {
            b.Flags &= ~BodyFlags.Depenetrate;
            if (b.Mode == BodyMode.FreeSpace)
            {
                Depenetrate(lane, i);
            }
        }

        _previous[i] = SampleOf(i);
        if (RenewsClearance(lane, i, start, end))
        {
            // Free, on time, its clearance only ran out (the look-ahead ended): proved clear again from the step start
            // past its end, no event can happen, so the prediction (every collider's cull and search) is skipped. The
            // same free step and the same clearance at the end as the per-body path below gives.
            AdvanceFreeScalar(i, end);
            _clearUntil[i] = Clearance(lane, i, end);
            lane.RenewedClearances++;
            AssertBodyInvariants(i);
            return;
        }

        int firstEvent = lane.EventCount;
        // The budget follows the step's length, not the time carried: a body that cannot get through its events keeps the
        // same bounded cost every step (it never snowballs), and catches up as soon as it needs fewer.
        int budget = EventBudget(end - start) * (t < start ? 2 : 1);
        while (true)
        {
            Predict(lane, i, t, end, out BodyEvent e);
            if (e.Kind == BodyEventKind.None)
            {
                Advance(i, end);
                t = end;
                break;
            }

            double before = t;
            Advance(i, e.Time);
            t = e.Time;
            if (e.Kind == BodyEventKind.Stall)
            {
                // A search that ran out of iterations proved the way clear up to its stall: the body resumes from there
                // within the step, one event of its budget. Ending the step at every stall let a cylinder cartwheeling in
                // a crease 1.5 mm beside a side wall (just outside the hand-off reach) make 0.46 s of a 8.6 s step and
                // lag for ever (soak world arWkcKx1rHx2). A stall that proves no time clear still ends the step.
                if (!(t > before) || budget-- <= 0)
                {
                    break;
                }

                continue;
            }

            if (budget-- <= 0)
            {
                break;
            }

            if (e.Kind != BodyEventKind.MaxSquash)
            {
                // (Any other event may change the collision the body's reach proof was made for; its maximum squash only
                // marks it reported.)
                ForgetReachProof(i);
            }

            Apply(lane, i, e);
        }

        ref BodyState after = ref _body[i];
        if (t < end)
        {
            after.Flags |= BodyFlags.Lagging;
            after.Clock = t;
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

        if (lane.EventCount - firstEvent > 1)
        {
            lane.SortEventsByTime(firstEvent);
        }

        AssertBodyInvariants(i);
    }

    /// <summary>Whether a free body whose clearance ran out is first proved clear again before it is predicted (tests switch it off to compare).</summary>
    internal bool RenewClearances { get; set; } = true;

    /// <summary>
    /// True when free body <paramref name="i"/> (its state at <paramref name="start"/>) held a clearance that ran out and
    /// the clearance from <paramref name="start"/> reaches <paramref name="end"/>: the proof the free pass rests on, so
    /// no collider can be met this step. Only a finite clearance counts: one voided (-inf) may stand for a moving
    /// kinematic collider within reach, which clearances do not see (<see cref="ExcludeNearMovingKinematics"/>).
    /// </summary>
    private bool RenewsClearance(StepLane lane, int i, double start, double end)
    {
        ref readonly BodyState b = ref _body[i];
        return RenewClearances && b.Flags == BodyFlags.None && b.Mode == BodyMode.FreeSpace && _clearUntil[i] >= double.MinValue &&
               !_lift[i].Active && Clearance(lane, i, start) >= end;
    }

    /// <summary>Predicts body <paramref name="i"/>'s next own event in [t, end] (mode by mode).</summary>
    private void Predict(StepLane lane, int i, double t, double end, out BodyEvent e)
    {
        switch (_body[i].Mode)
        {
            case BodyMode.FreeSpace:
                PredictFree(lane, i, t, end, out e);
                return;
            case BodyMode.Collision:
                PredictCollision(lane, i, t, end, out e);
                return;
            case BodyMode.Rest:
                PredictRest(lane, i, t, end, out e);
                return;
            default:
                PredictSlide(lane, i, t, end, out e);
                return;
        }
    }

    /// <summary>Moves body <paramref name="i"/> along its current motion to world time <paramref name="time"/> (no event lies before it).</summary>
    private void Advance(int i, double time)
    {
        switch (_body[i].Mode)
        {
            case BodyMode.FreeSpace:
                AdvanceFree(i, time);
                return;
            case BodyMode.Collision:
                EvaluateCollision(i, time);
                return;
            case BodyMode.Rest:
                AdvanceRest(i, time);
                return;
            default:
                AdvanceSlide(i, time);
                return;
        }
    }

    /// <summary>Applies a predicted event of body <paramref name="i"/> (its state is at the event's time).</summary>
    private void Apply(StepLane lane, int i, in BodyEvent e)
    {
        ref BodyState b = ref _body[i];
        switch (e.Kind)
        {
            case BodyEventKind.Impact:
            {
                ColliderId collider = ColliderHandle(e.Collider);
                if (b.Mode == BodyMode.Rest)
                {
                    lane.Push(new CartoonEvent(CartoonEventKind.WokeUp, Handle(i), collider, e.Time, CenterOf(i).ToVector3(), Vector3.Zero, VelocityOf(i).Length()));
                }
                else if (b.Mode == BodyMode.Slide)
                {
                    if (RestInCrease(lane, i, e, collider))
                    {
                        return;
                    }

                    lane.Push(new CartoonEvent(CartoonEventKind.SlideEnded, Handle(i), _slide[i].Collider, e.Time, CenterOf(i).ToVector3(), Vector3.Zero, VelocityOf(i).Length()));
                }

                BeginCollision(lane, i, e.Time, e.Point, e.Normal, ColliderSurface(e.Collider, e.Point, e.Time), collider);
                return;
            }

            case BodyEventKind.LiftEnd:
                EndLift(lane, i, e.Time);
                return;
            case BodyEventKind.LiftClear:
                ClearLift(lane, i, e.Time);
                return;
            case BodyEventKind.PendingTouch:
                QueuePendingContact(lane, i, e);
                return;
            case BodyEventKind.MaxSquash:
            {
                ref CollisionState c = ref _collision[i];
                c.MaxSquashReported = true;
                SurfaceFrame frame = SurfaceFrameAt(c.Surface, e.Time);
                lane.Push(new CartoonEvent(CartoonEventKind.MaxSquash, Handle(i), ColliderHandle(c.Surface.Kind == SurfaceKind.Collider ? c.Surface.Index : -1), e.Time, frame.Origin.ToVector3(), frame.Rotate(c.Normal), 0f, OtherBodyOf(c.Surface)));
                return;
            }

            case BodyEventKind.CollisionEnd:
                EndCollision(lane, i, e.Time);
                return;
            case BodyEventKind.SupportLost:
                if (b.Mode == BodyMode.Rest)
                {
                    WakeFromRest(lane, i, e.Time, _rest[i].Collider);
                }
                else
                {
                    EndSlideToFree(lane, i, e.Time);
                }

                return;
            case BodyEventKind.AxisTurn:
                if (!(_relax[i].Active && e.Time < _relax[i].End))
                {
                    // (A relaxing squash keeps its axis: turned, its squashed shape would swing about its centre.) Held
                    // off a body, it is kept out of the bodies beside it too.
                    AlignForStart(lane, i, e.Time, nearBodies: (b.Flags & BodyFlags.HeldOffBody) != 0);
                }

                return;
            case BodyEventKind.SlideStop:
            case BodyEventKind.SlideSegment:
                if (!StartSlideSegment(lane, i, e.Time))
                {
                    EndStoppedSlideAtRest(lane, i, e.Time);
                }

                return;
        }
    }

    private PoseSample SampleOf(int i) => new() { Center = CenterOf(i), Orientation = OrientationOf(i), Stretch = _stretch[i], Mode = _body[i].Mode };

    /// <summary>
    /// The time until which free body <paramref name="i"/> (its state is at <paramref name="time"/>) certainly reaches no
    /// static collider: its trajectory over a look-ahead is checked against the half-spaces exactly (their gap along the
    /// normal against the parabola) and against the tree by bounds. Moving kinematic colliders are checked every step.
    /// </summary>
    private double Clearance(StepLane lane, int i, double time)
    {
        if ((_body[i].Flags & BodyFlags.HoldAxis) != 0 || _relax[i].Active)
        {
            // A held axis is beside a collider and retries its turn on the grid: never handed to the free pass (nor a
            // relaxing squash, whose stretch the free pass does not evaluate).
            return double.NegativeInfinity;
        }

        if (_colliderCount == 0)
        {
            return double.PositiveInfinity;
        }

        // The half-spaces need only the centre, the velocity and the reach (FreeTrajectory's, from the same fields): the
        // whole trajectory is built for a lifted body (its centre is the unlifted one) and for the tree's bounds.
        ref readonly BodyState b = ref _body[i];
        bool lifted = _lift[i].Active;
        FreeTrajectory trajectory = lifted || _tree.ProxyCount > 0 ? MakeFreeTrajectory(i, time) : default;
        Double3 origin = lifted ? trajectory.Origin : CenterOf(i);
        Vector3 velocity = VelocityOf(i);
        float lookAhead = MathF.Max(0.25f, 8f * _stepDt);
        double clear = time + lookAhead;
        float radius = (lifted || !TightFreeExtent ? b.BoundingRadius * MathF.Max(1f, b.Style.MaxStretch) : FreeExtent(i, velocity, lookAhead)) + 4f * ContactTolerance;
        bool skipFar = SkipFarPlanes;
        double farHorizon = 2.0 * lookAhead;
        for (int k = 0; k < _halfSpaceCount; k++)
        {
            int c = _halfSpaces[k];
            if (!Touches(i, c))
            {
                continue;
            }

            // The centre must stay radius above the plane: first time the parabola's height reaches it. A kinematic
            // half-space counts where it is at this time: if it moves on, every step it moves checks the bodies near it
            // (ExcludeNearMovingKinematics); if it stops, it stays there. (Skipping it, as this did, let a body in the free
            // pass fly through a kinematic floor at rest.)
            Vector3 n = _colliders[c].Normal;
            Double3 plane = _colliders[c].Position;
            if (_colliders[c].IsKinematic)
            {
                ColliderPoseAt(c, time, out plane, out _);
            }

            double gap = Double3.Dot(origin - plane, n) - radius;
            if (gap <= 0.0)
            {
                return double.NegativeInfinity;
            }

            double vn = Vector3.Dot(velocity, n);
            double gn = Vector3.Dot(_gravity, n);
            if (skipFar && FarFromDrop(vn, gn, gap, farHorizon))
            {
                // Its first drop time lies beyond twice the look-ahead, so it cannot lower `clear` (time + the look-ahead
                // at most): the same clearance without solving for it (a square root and two divisions a plane).
                continue;
            }

            double reach = FirstTimeDrop(vn, gn, gap);
            clear = Math.Min(clear, time + reach);
        }

        if (_tree.ProxyCount > 0)
        {
            Aabb bounds = SweptBounds(trajectory, lookAhead);
            var probe = new StaticProbe { World = this, Body = i };
            _tree.Query(bounds, ref probe);
            if (probe.Hit)
            {
                return double.NegativeInfinity;
            }
        }

        return clear;
    }

    /// <summary>Whether clearances skip solving for the half-spaces a free body's centre cannot near within twice the look-ahead (<see cref="FarFromDrop"/>; tests switch it off to compare).</summary>
    internal bool SkipFarPlanes { get; set; } = true;

    /// <summary>Whether clearances bound a free body's extent by the stretch it can reach over the look-ahead, not by s_max (tests switch it off to compare).</summary>
    internal bool TightFreeExtent { get; set; } = true;

    /// <summary>
    /// How far any point of free body <paramref name="i"/> (unlifted, not relaxing, velocity <paramref name="velocity"/>
    /// now) may lie from its centre over the next <paramref name="lookAhead"/> seconds: bounding radius x the largest
    /// stretch it reaches. No scale of a free pose exceeds its stretch s (s &gt;= 1, lateral &lt;= 1), whatever its
    /// orientation; s rises with speed (ds/d|v| = k (s_max - 1) / (k |v| + 1)² &gt;= 0); and the speed along the parabola is
    /// convex in time, so over the look-ahead it peaks at an end. The 1.001 covers the float evaluation of the stretch
    /// along the way. A ball of s_max 2 at 3 m/s reaches 1.27 x its radius instead of 2 x: one flying within a metre of a
    /// wall is no longer searched every step on its way in and out.
    /// </summary>
    private float FreeExtent(int i, Vector3 velocity, float lookAhead)
    {
        float speed = MathF.Max(velocity.Length(), (velocity + (_gravity * lookAhead)).Length());
        float most = MathF.Max(1f, _maxStretch[i]);
        float s = Stretch.FreeSpace(speed, _maxStretch[i], _stretchRate[i]);
        // (An infinite speed makes the rule's quotient NaN: no bound but s_max then.)
        return _body[i].BoundingRadius * (s < most ? MathF.Max(1f, s) : most) * 1.001f;
    }

    /// <summary>
    /// True when the centre cannot drop by <paramref name="gap"/> along the normal within <paramref name="horizon"/>
    /// seconds: its largest drop over that time, max(0, -vn) u + max(0, -gn) u²/2 at u = horizon, is under half the gap,
    /// so every root of <see cref="FirstTimeDrop"/>'s equation lies beyond the horizon, and its computed root (the stable
    /// quadratic formula, a few ulps off) beyond half of it. False for any NaN.
    /// </summary>
    internal static bool FarFromDrop(double vn, double gn, double gap, double horizon) =>
        Math.Max(0.0, -vn) * horizon + (Math.Max(0.0, -gn) * (0.5 * horizon * horizon)) < 0.5 * gap;

    /// <summary>First time u &gt; 0 at which vn u + gn u²/2 = -gap (the centre has dropped by gap along the normal), or +inf.</summary>
    private static double FirstTimeDrop(double vn, double gn, double gap) => Quadratic.FirstPositiveRoot(0.5 * gn, vn, gap);

    /// <summary>
    /// Clearances count only static colliders: a body that a moving kinematic collider may reach during this step takes
    /// the full per-body path (O(bodies x moving kinematic colliders), cheap for the few paddles and platforms a game has).
    /// </summary>
    private void ExcludeNearMovingKinematics(float dt)
    {
        for (int k = 0; k < _kinematicCount; k++)
        {
            int c = _kinematic[k];
            ref readonly ColliderState collider = ref _colliders[c];
            if (!collider.IsMoving)
            {
                continue;
            }

            float advance = collider.Kind == ColliderKind.HalfSpace ? MathF.Max(0f, Vector3.Dot(collider.LinearVelocity, collider.Normal)) * dt : 0f;
            float g = 0.5f * _gravity.Length() * dt * dt;
            for (int i = 0; i < _bodyHighWater; i++)
            {
                if (!(_clearUntil[i] >= double.MinValue))
                {
                    continue;
                }

                float radius = _body[i].BoundingRadius * MathF.Max(1f, _body[i].Style.MaxStretch);
                float reach = VelocityOf(i).Length() * dt + g + advance + 4f * ContactTolerance;
                if (!OutOfReach(c, CenterOf(i), radius, reach))
                {
                    _clearUntil[i] = double.NegativeInfinity;
                }
            }
        }
    }

    /// <summary>Finds whether any static box or hull the body may touch lies in a query box.</summary>
    private struct StaticProbe : Collision.ITreeQueryCallback
    {
        public CartoonWorld World;
        public int Body;
        public bool Hit;

        public bool QueryCallback(int proxyId, int userData)
        {
            if (World.Touches(Body, userData))
            {
                Hit = true;
                return false;
            }

            return true;
        }
    }

    /// <summary>Debug builds only: a stepped body has a finite state, a unit orientation and a stretch in its style's range.</summary>
    [Conditional("DEBUG")]
    private void AssertBodyInvariants(int i)
    {
        if (!ChecksFiniteState && !HasFiniteState(i))
        {
            // A test's non-finite body on purpose: its other invariants (a unit orientation, a stretch in range) cannot
            // hold either; every finite body is still checked in full.
            return;
        }

        bool finite = double.IsFinite(_cx[i]) && double.IsFinite(_cy[i]) && double.IsFinite(_cz[i]) &&
                      float.IsFinite(_vx[i]) && float.IsFinite(_vy[i]) && float.IsFinite(_vz[i]);
        Debug.Assert(finite, $"body {i}: non-finite motion");
        Debug.Assert(MathF.Abs(OrientationOf(i).Length() - 1f) < 1e-3f, $"body {i}: orientation not unit ({OrientationOf(i).Length()})");
        ref readonly CartoonStyle style = ref _body[i].Style;
        Debug.Assert(_stretch[i] >= style.MinSquash * 0.999f - 1e-4f && _stretch[i] <= MathF.Max(style.MaxStretch, 1f) * 1.001f + 1e-4f || _body[i].Mode == BodyMode.Collision, $"body {i}: stretch {_stretch[i]} outside [s_min, s_max]");
        Debug.Assert(_sign[i] == 1f || _sign[i] == -1f, $"body {i}: forward sign {_sign[i]}");
    }

    /// <summary>Throws, after the step, what the lanes caught: a defect first, then the hook's exceptions together.</summary>
    private void ThrowStepFailures(int lanes)
    {
        Exception? failure = null;
        List<Exception>? hook = null;
        int hookCount = 0;
        for (int l = 0; l < lanes; l++)
        {
            StepLane lane = _lanes[l];
            failure ??= lane.Failure;
            if (lane.ResponseFailureCount > 0)
            {
                hookCount += lane.ResponseFailureCount;
                hook ??= new List<Exception>();
                hook.AddRange(lane.ResponseFailures!);
            }
        }

        if (failure is not null)
        {
            throw new InvalidOperationException("A body failed while the world stepped (every other body was stepped).", failure);
        }

        if (hook is not null)
        {
            throw new AggregateException($"ImpactResponse.OnImpact threw {hookCount} time(s) in this step (the first {hook.Count} are attached); the step completed with the default bounce for those impacts.", hook);
        }
    }
}
