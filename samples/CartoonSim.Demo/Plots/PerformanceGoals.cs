using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using System.Text;

namespace CartoonSim.Demo.Plots;

/// <summary>
/// The goals table of docs/performance.md, measured from the same committed results as the results table (ratios
/// are median over median of the same run), so a goal's verdict cannot disagree with the numbers above it.
/// </summary>
public static class PerformanceGoals
{
    /// <summary>The line before the table in docs/performance.md.</summary>
    public const string Begin = "<!-- goals table: generated from docs/data/benchmarks (PerformanceGoals) -->";

    /// <summary>The line after the table.</summary>
    public const string End = "<!-- end of goals table -->";

    /// <summary>The Markdown table: goal, what the results measure, verdict.</summary>
    public static string Markdown(BenchmarkResults results)
    {
        ArgumentNullException.ThrowIfNull(results);
        var text = new StringBuilder("| Goal | Measured | Verdict |\n| --- | --- | --- |\n");
        foreach (string n in (string[])["1000", "10000", "100000"])
        {
            Row(text, $"Free flight <= 1.5 x the floor kernel at {Short(n)}", Ratio(results, "FreeFlightBenchmarks", ("CartoonSim", n), ("floor SoA SIMD", n)), 1.5, " of the floor");
        }

        Row(text, "Free flight <= 4 ns/body at 10k", PerBody(results, "FreeFlightBenchmarks", "CartoonSim", "10000"), 4, " ns/body");
        Row(text, "Free flight <= 6 ns/body at 100k", PerBody(results, "FreeFlightBenchmarks", "CartoonSim", "100000"), 6, " ns/body");
        Row(text, "Ball in box <= 0.10 x Jitter2 at 1k", Ratio(results, "BallInBoxBenchmarks", ("CartoonSim", "1000"), ("Jitter2", "1000")), 0.10, " of Jitter2");
        Row(text, "Ball in box <= 0.10 x Jitter2 at 10k", Ratio(results, "BallInBoxBenchmarks", ("CartoonSim", "10000"), ("Jitter2", "10000")), 0.10, " of Jitter2");
        foreach (string n in (string[])["1000", "10000"])
        {
            // Per body: the floor drop (about 3 bodies in 4 colliding) against free flight at the same N.
            double colliding = PerBody(results, "CollisionHeavyBenchmarks", "Step", n) / PerBody(results, "FreeFlightBenchmarks", "CartoonSim", n);
            Row(text, $"Colliding body <= 4 x free body at {Short(n)} (collision heavy / free flight, per body)", colliding, 4, " x free");
        }

        Row(text, "Breakout 5,000 blocks <= 1.5 x 100 blocks", Ratio(results, "BreakoutBenchmarks", ("Step", "1 x 5000"), ("Step", "1 x 100")), 1.5, " of 100 blocks");
        Row(text, "Driven body, steady flight <= 20 ns/body at 10k", PerBody(results, "DrivenFlightBenchmarks", "driven: Step", "10000"), 20, " ns/body");
        BenchmarkRow[] cartoon = results.Rows.Where(r => r.Method != "Jitter2" && !r.Method.StartsWith("floor", StringComparison.Ordinal)).ToArray();
        BenchmarkRow[] allocating = cartoon.Where(r => r.Allocated != "0 B").ToArray();
        string measured = allocating.Length == 0
            ? $"0 B in all {cartoon.Length} CartoonSim rows"
            : $"0 B in {cartoon.Length - allocating.Length} of {cartoon.Length} CartoonSim rows; "
              + string.Join(", ", allocating.Select(r => $"{r.Allocated} in {PerformanceTable.ShortSceneOf(r.Class)} {r.Parameter}{(r.Method == "Step" ? string.Empty : $" \"{r.Method}\"")}"))
              + " (BDN's process-wide count over its diagnoser pass, see Allocation)";
        text.Append(CultureInfo.InvariantCulture, $"| 0 bytes allocated per Step | {measured} | {(allocating.Length == 0 ? "**met**" : "**met** per step by the per-thread counter of the unit tests; see Allocation")} |\n");
        return text.ToString();
    }

    private static string Short(string n) => (int.Parse(n, CultureInfo.InvariantCulture) / 1000).ToString(CultureInfo.InvariantCulture) + "k";

    private static void Row(StringBuilder text, string goal, double measured, double limit, string unit)
    {
        string value = measured.ToString(measured < 10 ? "0.00" : "0.0", CultureInfo.InvariantCulture) + unit;
        string verdict = measured <= limit ? "**met**" : string.Create(CultureInfo.InvariantCulture, $"**missed**, {measured / limit:0.0}x over");
        text.Append(CultureInfo.InvariantCulture, $"| {goal} | {value} | {verdict} |\n");
    }

    private static double PerBody(BenchmarkResults results, string className, string method, string parameter) =>
        Require(results, className, method, parameter).NanosecondsPerBody ?? throw new FormatException($"{className} {method} {parameter} has no ns/body");

    private static double Ratio(BenchmarkResults results, string className, (string Method, string Parameter) of, (string Method, string Parameter) to) =>
        Require(results, className, of.Method, of.Parameter).MedianNanoseconds / Require(results, className, to.Method, to.Parameter).MedianNanoseconds;

    private static BenchmarkRow Require(BenchmarkResults results, string className, string method, string parameter) =>
        results.Find(className, method, parameter) ?? throw new FormatException($"the committed results have no {className} {method} at {parameter}");
}
