using System;
using System.Diagnostics;
using System.Numerics;
using CartoonSim.Model;
using System.Threading;
using CartoonSim.World;

namespace CartoonSim;

public sealed partial class CartoonWorld
{
    /// <summary>Longest accepted step (s): a one-hour hitch is still stepped exactly, anything longer is a caller bug.</summary>
    public const float MaxStepSeconds = 3600f;

    /// <summary>
    /// Advances the world by <paramref name="dt"/> seconds. Each body moves to the end of the step or to its next
    /// time of impact, whichever comes first, and continues after it within the same step. Allocates nothing.
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="dt"/> is not in (0, <see cref="MaxStepSeconds"/>]; the world is unchanged.</exception>
    public void Step(float dt)
    {
        if (!(dt > 0f) || !(dt <= MaxStepSeconds))
        {
            throw new ArgumentOutOfRangeException(nameof(dt), dt, $"dt must be in (0, {MaxStepSeconds}] seconds; got {dt}.");
        }

        ThrowIfStepping(nameof(Step));
        _eventCount = 0;
        double start = _time;
        double end = start + dt;
        _stepStart = start;
        BeginKinematicStep(dt);
        int lanes = LaneCount();
        LastLaneCount = lanes;
        for (int l = 0; l < lanes; l++)
        {
            StepLane lane = _lanes[l];
            lane.EventCount = 0;
            lane.ResponseFailure = null;
            lane.Failure = null;
        }

        _stepping = true;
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
        }
        finally
        {
            _stepping = false;
        }

        EndKinematicStep();
        _previousTime = start;
        _time = end;
        _stepCount++;

        // Range order is body order: the merged stream is the one a single thread would have produced.
        Exception? responseFailure = null;
        Exception? failure = null;
        for (int l = 0; l < lanes; l++)
        {
            StepLane lane = _lanes[l];
            for (int e = 0; e < lane.EventCount; e++)
            {
                PushEvent(lane.Events[e]);
            }

            responseFailure ??= lane.ResponseFailure;
            failure ??= lane.Failure;
        }

        if (failure is not null)
        {
            throw new InvalidOperationException("A worker failed while stepping the world.", failure);
        }

        if (responseFailure is not null)
        {
            throw new InvalidOperationException("ImpactResponse.OnImpact threw; the step completed with the default bounce for that impact.", responseFailure);
        }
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
    /// thread pool steps the others. Bodies never interact, and each range has its own buffers, so the ranges are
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
        for (int i = first; i < last; i++)
        {
            if (!_bodySlots[i].Alive)
            {
                continue;
            }

            ref MotionState m = ref _motion[i];
            ref DeformationState d = ref _deform[i];
            if (_depenetrate[i])
            {
                _depenetrate[i] = false;
                if (_mode[i] == BodyMode.FreeSpace)
                {
                    Depenetrate(lane, i);
                }
            }

            _previous[i] = new PoseSample { Center = m.Center, Orientation = d.Orientation, Stretch = d.Stretch, Mode = _mode[i] };
            AdvanceBody(lane, i, start, end);
            AssertBodyInvariants(i);
        }
    }

    /// <summary>Debug builds only: a stepped body has a finite state, a unit orientation and a stretch in its style's range.</summary>
    [Conditional("DEBUG")]
    private void AssertBodyInvariants(int i)
    {
        ref readonly MotionState m = ref _motion[i];
        ref readonly DeformationState d = ref _deform[i];
        bool finite = float.IsFinite(m.Center.X) && float.IsFinite(m.Center.Y) && float.IsFinite(m.Center.Z) &&
                      float.IsFinite(m.Velocity.X) && float.IsFinite(m.Velocity.Y) && float.IsFinite(m.Velocity.Z);
        Debug.Assert(finite, $"body {i}: non-finite motion {m.Center} {m.Velocity}");
        Debug.Assert(MathF.Abs(d.Orientation.Length() - 1f) < 1e-3f, $"body {i}: orientation not unit ({d.Orientation.Length()})");
        Debug.Assert(d.Stretch >= _style[i].MinSquash * 0.999f - 1e-4f && d.Stretch <= MathF.Max(_style[i].MaxStretch, 1f) * 1.001f + 1e-4f, $"body {i}: stretch {d.Stretch} outside [s_min, s_max]");
        Debug.Assert(d.ForwardSign == 1f || d.ForwardSign == -1f, $"body {i}: forward sign {d.ForwardSign}");
    }

    /// <summary>Moves one body from <paramref name="start"/> to <paramref name="end"/> through every event in between.</summary>
    private void AdvanceBody(StepLane lane, int i, double start, double end)
    {
        double t = start;
        int events = 0;
        while (true)
        {
            switch (_mode[i])
            {
                case BodyMode.FreeSpace:
                    if (events < _maxEventsPerBodyPerStep && FindImpact(lane, i, t, end, out Impact impact))
                    {
                        AdvanceFree(i, impact.Time);
                        BeginCollision(lane, i, impact);
                        t = impact.Time;
                        events++;
                        continue;
                    }

                    if (events >= _maxEventsPerBodyPerStep)
                    {
                        // A degenerate contact kept producing impacts: settle the body instead of looping or tunnelling.
                        ForceRest(lane, i, t);
                        return;
                    }

                    AdvanceFree(i, end);
                    return;

                case BodyMode.Collision:
                    double collisionEnd = _collision[i].StartTime + _collision[i].Interpolation.TimeOut;
                    DetectPendingContacts(lane, i, t, Math.Min(collisionEnd, end));
                    if (collisionEnd <= end)
                    {
                        EvaluateCollision(lane, i, collisionEnd);
                        EndCollision(lane, i, collisionEnd);
                        t = collisionEnd;
                        continue;
                    }

                    EvaluateCollision(lane, i, end);
                    return;

                default:
                    UpdateRest(lane, i, t, end);
                    if (_mode[i] == BodyMode.Rest)
                    {
                        return;
                    }

                    events++;
                    continue;
            }
        }
    }

    /// <summary>Evaluates the ballistic segment at world time <paramref name="time"/> and aligns the body with its velocity.</summary>
    private void AdvanceFree(int i, double time)
    {
        ref MotionState m = ref _motion[i];
        float t = (float)(time - m.OriginTime);
        m.Center = Ballistic.Position(m.Origin, m.OriginVelocity, _gravity, t);
        m.Velocity = Ballistic.Velocity(m.OriginVelocity, _gravity, t);
        ref DeformationState d = ref _deform[i];
        ref readonly CartoonStyle style = ref _style[i];
        d.Stretch = Stretch.FreeSpace(m.Velocity.Length(), style.MaxStretch, style.StretchRate);
        Alignment.Align(ref d.Orientation, ref d.ForwardSign, m.Velocity);
        if (t > RebaseSeconds)
        {
            // Keep local time small so float evaluation stays exact to float precision after hours of flight.
            m.Origin = m.Center;
            m.OriginVelocity = m.Velocity;
            m.OriginTime = time;
        }
    }

    /// <summary>Free-flight segments longer than this (s) are re-based at the next step.</summary>
    private const float RebaseSeconds = 30f;
}
