using System;
using System.Runtime.CompilerServices;

namespace CartoonSim;

/// <summary>
/// A fixed-timestep accumulator: <see cref="Advance"/> is fed the frame's elapsed time and steps the world in whole
/// steps of <see cref="StepSeconds"/>; <see cref="Alpha"/> is the left-over fraction of a step, used to render
/// between <see cref="CartoonWorld.PreviousTime"/> and <see cref="CartoonWorld.Time"/>.
/// </summary>
public sealed class FixedStepper
{
    /// <summary>A step is taken once the accumulated time is within this fraction of a step, so an engine's fixed frame a hair shorter than the step does not alternate 0 and 2 steps.</summary>
    public const double Slack = 1e-4;

    private double _accumulator;

    /// <summary>Creates a stepper for <paramref name="world"/>.</summary>
    /// <exception cref="ArgumentOutOfRangeException">A step is not in (0, <see cref="CartoonWorld.MaxStepSeconds"/>] or the step cap is under 1.</exception>
    public FixedStepper(CartoonWorld world, float stepSeconds = 1f / 60f, int maxStepsPerAdvance = 8)
    {
        ArgumentNullException.ThrowIfNull(world);
        if (!(stepSeconds > 0f) || !(stepSeconds <= CartoonWorld.MaxStepSeconds))
        {
            throw new ArgumentOutOfRangeException(nameof(stepSeconds), stepSeconds, $"stepSeconds must be in (0, {CartoonWorld.MaxStepSeconds}].");
        }

        ArgumentOutOfRangeException.ThrowIfLessThan(maxStepsPerAdvance, 1);
        World = world;
        StepSeconds = stepSeconds;
        MaxStepsPerAdvance = maxStepsPerAdvance;
    }

    /// <summary>The world this stepper advances.</summary>
    public CartoonWorld World { get; }

    /// <summary>Length of one world step (s).</summary>
    public float StepSeconds { get; }

    /// <summary>Most steps one <see cref="Advance"/> takes; time beyond it is dropped so a long hitch cannot snowball.</summary>
    public int MaxStepsPerAdvance { get; }

    /// <summary>Elapsed time not yet stepped (s), in [0, <see cref="StepSeconds"/>).</summary>
    public double Accumulated => _accumulator;

    /// <summary>Render interpolation fraction in [0, 1): the left-over time over one step.</summary>
    public float Alpha => (float)Math.Clamp(_accumulator / StepSeconds, 0.0, 1.0);

    /// <summary>
    /// Raised before each world step: the place to move kinematic colliders (<see cref="CartoonWorld.MoveKinematic(ColliderId, System.Numerics.Vector3)"/>
    /// targets one step ahead, so a frame stepped in two sub-steps sets a target for each) and to push bodies.
    /// </summary>
    public event Action<CartoonWorld>? BeforeStep;

    /// <summary>Raised after each world step, so the caller can read <see cref="CartoonWorld.Events"/> of every step.</summary>
    public event Action<CartoonWorld>? Stepped;

    /// <summary>Adds <paramref name="elapsedSeconds"/> of frame time and takes every whole step it completes.</summary>
    /// <returns>The number of steps taken.</returns>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="elapsedSeconds"/> is negative or not finite.</exception>
    public int Advance(double elapsedSeconds)
    {
        if (!(elapsedSeconds >= 0.0) || !double.IsFinite(elapsedSeconds))
        {
            throw new ArgumentOutOfRangeException(nameof(elapsedSeconds), elapsedSeconds, "elapsedSeconds must be finite and non-negative.");
        }

        _accumulator += elapsedSeconds;
        int steps = 0;
        double due = StepSeconds * (1.0 - Slack);
        while (_accumulator >= due && steps < MaxStepsPerAdvance)
        {
            BeforeStep?.Invoke(World);
            World.Step(StepSeconds);
            _accumulator = Math.Max(0.0, _accumulator - StepSeconds);
            steps++;
            Stepped?.Invoke(World);
        }

        if (_accumulator >= due)
        {
            // Over the cap: drop whole steps, keep the fraction, so rendering stays smooth after a hitch.
            _accumulator %= StepSeconds;
            if (_accumulator >= due)
            {
                _accumulator = 0.0;
            }
        }

        return steps;
    }

    /// <summary>The world time to render at: <see cref="Alpha"/> of the way from the last step's start to its end.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public double RenderTime() => World.TimeAt(Alpha);
}
