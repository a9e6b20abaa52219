using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using System.Text;

namespace CartoonSim.Demo.Plots;

/// <summary>
/// The results table of docs/performance.md, generated from the committed BenchmarkDotNet results: the docs tests
/// compare the page's table with this text, so the table is the CSV and the charts are drawn from the same rows.
/// </summary>
public static class PerformanceTable
{
    /// <summary>The line before the table in docs/performance.md.</summary>
    public const string Begin = "<!-- results table: generated from docs/data/benchmarks (PerformanceTable) -->";

    /// <summary>The line after the table.</summary>
    public const string End = "<!-- end of results table -->";

    private static readonly Dictionary<string, string> Scenes = new()
    {
        ["FreeFlightBenchmarks"] = "Free flight (no collider)",
        ["BallInBoxBenchmarks"] = "Ball in box (0.5 m balls, 6 half-spaces)",
        ["BodyBodyBoxBenchmarks"] = "Body-body box (Jitter2 with ball-ball contacts)",
        ["BreakoutBenchmarks"] = "Breakout (balls x blocks)",
        ["CollisionHeavyBenchmarks"] = "Collision heavy (floor drop)",
        ["ParallelStepBenchmarks"] = "Parallel step, 100,000 bodies (workers, scene)",
        ["DrivenFlightBenchmarks"] = "Driven flight (the host moves the bodies)",
        ["PoseExportBenchmarks"] = "Bulk pose export (every body's pose into a span)",
        ["SnapshotBenchmarks"] = "Snapshot, restore and state hash (balls in a box)",
    };

    /// <summary>The table's order of classes (others follow by name).</summary>
    private static readonly string[] Order = ["FreeFlightBenchmarks", "PoseExportBenchmarks", "DrivenFlightBenchmarks", "BallInBoxBenchmarks", "BodyBodyBoxBenchmarks", "CollisionHeavyBenchmarks", "BreakoutBenchmarks", "ParallelStepBenchmarks", "SnapshotBenchmarks"];

    private static readonly Dictionary<string, string> ShortScenes = new()
    {
        ["FreeFlightBenchmarks"] = "Free flight",
        ["BallInBoxBenchmarks"] = "Ball in box",
        ["BodyBodyBoxBenchmarks"] = "Body-body box",
        ["BreakoutBenchmarks"] = "Breakout",
        ["CollisionHeavyBenchmarks"] = "Collision heavy",
        ["ParallelStepBenchmarks"] = "Parallel step",
        ["DrivenFlightBenchmarks"] = "Driven flight",
        ["PoseExportBenchmarks"] = "Pose export",
        ["SnapshotBenchmarks"] = "Snapshot",
    };

    /// <summary>The scene's short name, for chart legends.</summary>
    public static string ShortSceneOf(string className) => ShortScenes.TryGetValue(className, out string? s) ? s : className;

    /// <summary>What a benchmark method runs: the classes whose one method is <c>Step</c> time CartoonSim.</summary>
    public static string EngineOf(string method) => method == "Step" ? "CartoonSim" : method;

    /// <summary>The scene a benchmark class measures, as the table names it.</summary>
    public static string SceneOf(string className) => Scenes.TryGetValue(className, out string? s) ? s : className;

    /// <summary>The Markdown table: one row per benchmark method and case, every value as BenchmarkDotNet reported it.</summary>
    public static string Markdown(BenchmarkResults results)
    {
        ArgumentNullException.ThrowIfNull(results);
        var text = new StringBuilder();
        text.Append("| Scene | Case | Method | Median | ns/body | Ratio | Allocated |\n");
        text.Append("| --- | ---: | --- | ---: | ---: | ---: | ---: |\n");
        IEnumerable<BenchmarkRow> rows = results.Rows
            .OrderBy(r => Array.IndexOf(Order, r.Class) is var i and >= 0 ? i : Order.Length)
            .ThenBy(r => r.Class, StringComparer.Ordinal);
        foreach (BenchmarkRow r in rows)
        {
            string perBody = r.NanosecondsPerBody is { } n ? n.ToString("N1", CultureInfo.InvariantCulture) : "";
            string ratio = r.Ratio is { } q ? q.ToString("0.00", CultureInfo.InvariantCulture) : "";
            string scene = SceneOf(r.Class);
            text.Append(CultureInfo.InvariantCulture, $"| {scene} | {Case(r)} | {EngineOf(r.Method)} | {r.Median} | {perBody} | {ratio} | {r.Allocated} |\n");
        }

        return text.ToString();
    }

    private static string Case(BenchmarkRow r) =>
        int.TryParse(r.Parameter, NumberStyles.Integer, CultureInfo.InvariantCulture, out int n) ? n.ToString("N0", CultureInfo.InvariantCulture) : r.Parameter;
}
