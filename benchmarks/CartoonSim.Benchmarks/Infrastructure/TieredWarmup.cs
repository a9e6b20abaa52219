using System;
using System.Diagnostics;
using System.Threading;

namespace CartoonSim.Benchmarks.Infrastructure;

/// <summary>
/// Runs a benchmark's work in its setup until tiered compilation is done with it (tier 0, the instrumented tier, then
/// tier 1 compiled in the background after a delay). A class with a fixed invocation count has short iterations at
/// small sizes (640 free-flight steps of 1,000 bodies take about 2 ms), so BenchmarkDotNet's three warm-up iterations
/// ended before the step's methods reached tier 1 and the measured iterations timed code part-way through tiering: the
/// 1,000-body free flight read 21.6 ns/body where the same steps cost 3.4 in a plain loop.
/// </summary>
public static class TieredWarmup
{
    /// <summary>Wall time (s) of each of the two warm-up passes.</summary>
    public const double PassSeconds = 0.3;

    /// <summary>Pause (ms) after each pass, for the background compilation to finish and be installed.</summary>
    public const int PauseMilliseconds = 200;

    /// <summary>Runs <paramref name="iteration"/> (one benchmark iteration's work) repeatedly for two passes of <see cref="PassSeconds"/>, pausing after each.</summary>
    public static void Run(Action iteration)
    {
        ArgumentNullException.ThrowIfNull(iteration);
        if (BenchSizes.Smoke)
        {
            // The smoke run times nothing: one call checks the work runs.
            iteration();
            return;
        }

        for (int pass = 0; pass < 2; pass++)
        {
            long start = Stopwatch.GetTimestamp();
            do
            {
                iteration();
            }
            while (Stopwatch.GetElapsedTime(start).TotalSeconds < PassSeconds);

            Thread.Sleep(PauseMilliseconds);
        }
    }
}
