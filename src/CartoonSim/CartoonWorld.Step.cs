using System;
using System.Diagnostics;
using System.Numerics;
using CartoonSim.Model;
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
        _stepping = true;
        try
        {
            StepBodies(start, end);
        }
        finally
        {
            _stepping = false;
        }

        EndKinematicStep();
        _previousTime = start;
        _time = end;
        _stepCount++;
        if (_responseFailure is { } failure)
        {
            _responseFailure = null;
            throw new InvalidOperationException("ImpactResponse.OnImpact threw; the step completed with the default bounce for that impact.", failure);
        }
    }

    private Exception? _responseFailure;

    private void StepBodies(double start, double end)
    {
        for (int i = 0; i < _bodyHighWater; i++)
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
                    Depenetrate(i);
                }
            }

            _previous[i] = new PoseSample { Center = m.Center, Orientation = d.Orientation, Stretch = d.Stretch, Mode = _mode[i] };
            AdvanceBody(i, start, end);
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
    private void AdvanceBody(int i, double start, double end)
    {
        double t = start;
        int events = 0;
        while (true)
        {
            switch (_mode[i])
            {
                case BodyMode.FreeSpace:
                    if (events < _maxEventsPerBodyPerStep && FindImpact(i, t, end, out Impact impact))
                    {
                        AdvanceFree(i, impact.Time);
                        BeginCollision(i, impact);
                        t = impact.Time;
                        events++;
                        continue;
                    }

                    if (events >= _maxEventsPerBodyPerStep)
                    {
                        // A degenerate contact kept producing impacts: settle the body instead of looping or tunnelling.
                        ForceRest(i, t);
                        return;
                    }

                    AdvanceFree(i, end);
                    return;

                case BodyMode.Collision:
                    double collisionEnd = _collision[i].StartTime + _collision[i].Interpolation.TimeOut;
                    DetectPendingContacts(i, t, Math.Min(collisionEnd, end));
                    if (collisionEnd <= end)
                    {
                        EvaluateCollision(i, collisionEnd);
                        EndCollision(i, collisionEnd);
                        t = collisionEnd;
                        continue;
                    }

                    EvaluateCollision(i, end);
                    return;

                default:
                    UpdateRest(i, t, end);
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
