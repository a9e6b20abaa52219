using System;
using System.IO;
using System.Linq;
using CartoonSim.Demo.Plots;
using NUnit.Framework;

namespace CartoonSim.Docs.Tests;

/// <summary>
/// docs/performance.md shows the committed BenchmarkDotNet results exactly: its results table is the one
/// <see cref="PerformanceTable"/> makes from docs/data/benchmarks, the CSV the charts are drawn from.
/// </summary>
public sealed class PerformanceTableTests
{
    private static string Page => File.ReadAllText(Path.Combine(RepoRoot.Path, "docs", "performance.md")).ReplaceLineEndings("\n");

    private static BenchmarkResults Results => BenchmarkResults.Load(Path.Combine(RepoRoot.Path, BenchmarkResults.Folder));

    [Test]
    public void PerformancePage_ShowsTheResultsTable_MadeFromTheCommittedCsv() =>
        AssertShows(PerformanceTable.Begin, PerformanceTable.End, PerformanceTable.Markdown(Results), "results");

    [Test]
    public void PerformancePage_ShowsTheGoalsTable_MeasuredFromTheCommittedCsv() =>
        AssertShows(PerformanceGoals.Begin, PerformanceGoals.End, PerformanceGoals.Markdown(Results), "goals");

    [Test]
    public void CommittedResults_CoverEveryBenchmarkClass_FromOneFullRun()
    {
        string[] classes = Results.Rows.Select(r => r.Class).Distinct().ToArray();
        string[] benchmarked = Directory.GetFiles(Path.Combine(RepoRoot.Path, "benchmarks", "CartoonSim.Benchmarks"), "*Benchmarks.cs")
            .Select(Path.GetFileNameWithoutExtension).ToArray()!;

        Assert.That(classes, Is.EquivalentTo(benchmarked), "a CSV report for each benchmark class of benchmarks/CartoonSim.Benchmarks");
        Assert.That(Results.Rows.Select(r => r.MedianNanoseconds), Is.All.GreaterThan(0));
        Assert.That(Results.Rows.Where(r => r.ParameterName == "N").Select(r => int.Parse(r.Parameter, System.Globalization.CultureInfo.InvariantCulture)), Is.All.GreaterThanOrEqualTo(1_000), "timed sizes, not the smoke run's");
    }

    [Test]
    public void PerformancePage_ShowsTheChartsDrawnFromTheSameResults()
    {
        string page = Page;
        foreach (string chart in PerformancePlots.All(Results).Select(p => p.File))
        {
            Assert.That(page, Does.Contain($"(images/{chart})"), $"docs/performance.md shows {chart}");
        }
    }

    private static void AssertShows(string beginMarker, string endMarker, string expected, string what)
    {
        string page = Page;
        int begin = page.IndexOf(beginMarker, StringComparison.Ordinal);
        int end = page.IndexOf(endMarker, StringComparison.Ordinal);
        Assert.That(begin, Is.GreaterThanOrEqualTo(0), $"docs/performance.md has the line {beginMarker}");
        Assert.That(end, Is.GreaterThan(begin), $"and the line {endMarker} after it");

        string shown = page[(begin + beginMarker.Length)..end].Trim('\n') + "\n";
        Assert.That(shown, Is.EqualTo(expected), $"docs/performance.md's {what} table is not the committed CSV's; paste this table between the markers:\n" + expected);
    }
}
