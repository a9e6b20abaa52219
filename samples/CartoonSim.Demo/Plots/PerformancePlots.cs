using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using ScottPlot;

namespace CartoonSim.Demo.Plots;

/// <summary>
/// The charts of docs/performance.md, drawn from the committed BenchmarkDotNet results (<see cref="BenchmarkResults"/>),
/// the same rows as the table (<see cref="PerformanceTable"/>), so chart and table cannot disagree.
/// </summary>
public static class PerformancePlots
{
    /// <summary>File name of the ns/body against N chart.</summary>
    public const string PerBodyFile = "plot-performance-per-body.png";

    /// <summary>File name of the Breakout chart.</summary>
    public const string BreakoutFile = "plot-performance-breakout.png";

    /// <summary>The charts, by file name.</summary>
    public static IEnumerable<(string File, Func<Plot> Draw)> All(BenchmarkResults results)
    {
        yield return (PerBodyFile, () => PerBody(results));
        yield return (BreakoutFile, () => Breakout(results));
    }

    /// <summary>
    /// ns/body against the body count, log-log: one line per benchmark method whose cases are body counts
    /// (<c>N</c>), as the table's ns/body column gives them.
    /// </summary>
    public static Plot PerBody(BenchmarkResults results)
    {
        ArgumentNullException.ThrowIfNull(results);
        Plot plot = PlotStyle.Create("One Step(1/60 s) per body, from the results table", "bodies N", "ns per body (median)");
        var series = results.Rows
            .Where(r => r.ParameterName == "N" && r.NanosecondsPerBody is > 0 && r.Class is not ("PoseExportBenchmarks" or "SnapshotBenchmarks"))   // copies, not steps
            .GroupBy(r => (r.Class, r.Method))
            .Where(g => g.Count() >= 2)
            .ToArray();
        double minY = double.MaxValue, maxY = double.MinValue;
        string[] scenes = series.Select(g => g.Key.Class).Distinct().ToArray();
        foreach (var group in series)
        {
            BenchmarkRow[] rows = group.OrderBy(r => int.Parse(r.Parameter, CultureInfo.InvariantCulture)).ToArray();
            double[] xs = rows.Select(r => Math.Log10(int.Parse(r.Parameter, CultureInfo.InvariantCulture))).ToArray();
            double[] ys = rows.Select(r => Math.Log10(r.NanosecondsPerBody!.Value)).ToArray();
            minY = Math.Min(minY, ys.Min());
            maxY = Math.Max(maxY, ys.Max());
            // Colour by scene; line and marker by method: CartoonSim stepping its own bodies solid circles, the others dashed or dotted.
            var line = plot.Add.Scatter(xs, ys, PlotStyle.Series(Array.IndexOf(scenes, group.Key.Class)));
            line.LineWidth = 2f;
            line.MarkerSize = 8f;
            (line.LinePattern, line.MarkerShape) = group.Key.Method switch
            {
                "Jitter2" => (LinePattern.Dashed, MarkerShape.FilledSquare),
                "floor SoA SIMD" => (LinePattern.Dotted, MarkerShape.FilledTriangleUp),
                "floor AoS scalar" => (LinePattern.Dotted, MarkerShape.FilledDiamond),
                "driven: Step" => (LinePattern.Dashed, MarkerShape.FilledTriangleDown),
                "driven: Drive + Step" => (LinePattern.Dotted, MarkerShape.FilledSquare),
                _ => (LinePattern.Solid, MarkerShape.FilledCircle),
            };
            line.LegendText = $"{PerformanceTable.ShortSceneOf(group.Key.Class)}: {PerformanceTable.EngineOf(group.Key.Method)}";
        }

        double[] decades = [3, 4, 5];
        plot.Axes.Bottom.SetTicks(decades, decades.Select(d => Math.Pow(10, d).ToString("N0", CultureInfo.InvariantCulture)).ToArray());
        double[] yTicks = Enumerable.Range(0, 6).SelectMany(e => new[] { 1.0, 2.0, 5.0 }.Select(m => m * Math.Pow(10, e)))
            .Select(Math.Log10).Where(y => y >= Math.Floor(minY) && y <= Math.Ceiling(maxY)).ToArray();
        plot.Axes.Left.SetTicks(yTicks, yTicks.Select(y => Math.Pow(10, y).ToString("N0", CultureInfo.InvariantCulture)).ToArray());
        plot.Axes.SetLimits(2.8, 5.2, Math.Floor(minY * 4) / 4, Math.Ceiling(maxY * 4) / 4);
        plot.ShowLegend(Edge.Right);
        return plot;
    }

    /// <summary>The Breakout cases (balls x blocks): median time of one Step divided by the balls (the ns/body column), one bar each.</summary>
    public static Plot Breakout(BenchmarkResults results)
    {
        ArgumentNullException.ThrowIfNull(results);
        BenchmarkRow[] rows = results.Rows.Where(r => r.Class == "BreakoutBenchmarks").ToArray();
        Plot plot = PlotStyle.Create("Breakout: one Step(1/60 s) per ball, from the results table", "balls x static box blocks", "median time of one Step per ball (µs)");
        Bar[] bars = rows.Select((r, i) => new Bar
        {
            Position = i,
            Value = (r.NanosecondsPerBody ?? r.MedianNanoseconds) / 1e3,
            FillColor = PlotStyle.Series(i),
            Label = string.Create(CultureInfo.InvariantCulture, $"{(r.NanosecondsPerBody ?? r.MedianNanoseconds) / 1e3:0.00} µs (Step {r.Median})"),
        }).ToArray();
        plot.Add.Bars(bars);

        plot.Axes.Bottom.SetTicks(Enumerable.Range(0, rows.Length).Select(i => (double)i).ToArray(), rows.Select(r => r.Parameter).ToArray());
        plot.Axes.Margins(bottom: 0);
        return plot;
    }
}
