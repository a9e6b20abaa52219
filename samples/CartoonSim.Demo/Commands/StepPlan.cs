using System;
using System.Collections.Generic;
using System.Globalization;

namespace CartoonSim.Demo.Commands;

/// <summary>
/// The steps of a <c>simulate</c> run: steady steps of <see cref="Dt"/> for <c>--seconds</c>, except that each
/// <see cref="Hitch"/> replaces the steady steps it covers by one step of its length. Before each hitch come
/// round((At - t) / dt) steady steps from the time t reached so far; after the last, round((S - t) / dt) steady steps
/// (none when a hitch reaches past S). Without hitches that is round(S / dt) steps, as before.
/// </summary>
public sealed class StepPlan
{
    /// <summary>Most steps a run may take.</summary>
    public const long MaxSteps = 1_000_000_000;

    private readonly long[] _hitchSteps;
    private readonly Hitch[] _hitches;

    private StepPlan(float dt, Hitch[] hitches, long[] hitchSteps, long stepCount)
    {
        Dt = dt;
        _hitches = hitches;
        _hitchSteps = hitchSteps;
        StepCount = stepCount;
    }

    /// <summary>The steady step (s).</summary>
    public float Dt { get; }

    /// <summary>The hitches, in time order.</summary>
    public IReadOnlyList<Hitch> Hitches => _hitches;

    /// <summary>Number of steps in the run (hitch steps included).</summary>
    public long StepCount { get; }

    /// <summary>Plans <paramref name="seconds"/> of simulation at <paramref name="dt"/> with <paramref name="hitches"/>.</summary>
    /// <param name="seconds">Length of the run (s).</param>
    /// <param name="dt">The steady step (s).</param>
    /// <param name="hitches">Hitches in increasing time order.</param>
    /// <param name="fps">When &gt; 0, <paramref name="dt"/> is 1/<paramref name="fps"/> and steps are counted as round(span x fps), exactly as before hitches existed.</param>
    /// <exception cref="UsageException">A hitch is outside the run or starts inside the previous one, or the run has no step or too many.</exception>
    public static StepPlan Create(double seconds, float dt, IReadOnlyList<Hitch> hitches, int fps = 0)
    {
        ArgumentNullException.ThrowIfNull(hitches);
        double step = fps > 0 ? 1.0 / fps : dt;
        double Steps(double span) => fps > 0 ? Math.Round(span * fps) : Math.Round(span / dt);
        double t = 0.0;
        long count = 0;
        var at = new long[hitches.Count];
        for (int h = 0; h < hitches.Count; h++)
        {
            Hitch hitch = hitches[h];
            if (!(hitch.At < seconds))
            {
                throw new UsageException($"--hitch at {Text(hitch.At)} s is not inside the run (--seconds {Text(seconds)}).");
            }

            double steady = Steps(hitch.At - t);
            if (steady < 0)
            {
                throw new UsageException($"--hitch at {Text(hitch.At)} s starts inside the previous hitch, which ends at {Text(t)} s.");
            }

            count += CheckSteps(steady, count);
            at[h] = count;
            count++;
            t += steady * step + hitch.Dt;
        }

        count += CheckSteps(Math.Max(0.0, Steps(seconds - t)), count);
        if (count < 1)
        {
            throw new UsageException($"--seconds {Text(seconds)} at a step of {Text(dt)} s is less than one step.");
        }

        return new StepPlan(dt, [.. hitches], at, count);
    }

    /// <summary>The length of step <paramref name="index"/> (0-based): a hitch's, or the steady step.</summary>
    public float StepLength(long index)
    {
        int h = Array.BinarySearch(_hitchSteps, index);
        return h >= 0 ? _hitches[h].Dt : Dt;
    }

    private static long CheckSteps(double steps, long sofar)
    {
        if (steps + sofar > MaxSteps)
        {
            throw new UsageException($"the run would take more than {MaxSteps} steps; shorten --seconds or use a longer step.");
        }

        return (long)steps;
    }

    private static string Text(double value) => value.ToString("R", CultureInfo.InvariantCulture);

    private static string Text(float value) => value.ToString("R", CultureInfo.InvariantCulture);
}
