using System;
using System.Collections.Generic;

namespace CartoonSim.Benchmarks.Infrastructure;

/// <summary>
/// The sizes each benchmark runs at. <c>--smoke</c> sets <see cref="SmokeVariable"/> so every benchmark runs once at a
/// small size instead (benchmark child processes inherit the variable, so both sides agree on the parameters).
/// </summary>
public static class BenchSizes
{
    public const string SmokeVariable = "CARTOONSIM_BENCH_SMOKE";

    /// <summary>One frame at 60 Hz, the step every benchmark times.</summary>
    public const float Dt = 1f / 60f;

    public static bool Smoke => Environment.GetEnvironmentVariable(SmokeVariable) == "1";

    public static IEnumerable<int> FreeFlight => Smoke ? new[] { 100 } : new[] { 1_000, 10_000, 100_000 };

    /// <summary>Bodies whose poses the export benchmark copies.</summary>
    public static IEnumerable<int> PoseExport => Smoke ? new[] { 100 } : new[] { 1_000, 10_000, 100_000 };

    /// <summary>Bodies in the parallel-step benchmark (enough that each of two lanes has work; smoke keeps two lanes).</summary>
    public static int Parallel => Smoke ? 2_048 : 100_000;

    public static IEnumerable<int> BallInBox => Smoke ? new[] { 100 } : new[] { 1_000, 10_000 };

    /// <summary>Balls in the body-body box (filled to 6 % of its volume).</summary>
    public static IEnumerable<int> BodyBodyBox => Smoke ? new[] { 100 } : new[] { 1_000, 10_000 };

    public static IEnumerable<int> CollisionHeavy => Smoke ? new[] { 100 } : new[] { 1_000, 10_000 };

    public static IEnumerable<BreakoutCase> Breakout => Smoke
        ? new[] { new BreakoutCase(1, 20), new BreakoutCase(4, 50) }
        : new[] { new BreakoutCase(1, 100), new BreakoutCase(1, 1_000), new BreakoutCase(1, 5_000), new BreakoutCase(100, 1_000) };
}

/// <summary>A body count that the ns/body column divides by.</summary>
public interface IBodyCount
{
    int Bodies { get; }
}

/// <summary>One breakout configuration: balls and static box blocks.</summary>
public sealed record BreakoutCase(int Balls, int Blocks) : IBodyCount
{
    public int Bodies => Balls;

    public override string ToString() => $"{Balls} x {Blocks}";
}
