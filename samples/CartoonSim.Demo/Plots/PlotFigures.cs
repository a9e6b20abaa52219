using System;
using System.Collections.Generic;
using System.IO;
using ScottPlot;

namespace CartoonSim.Demo.Plots;

/// <summary>Writes every plot of docs/images (the <c>figures</c> command's <c>--only plots</c> part).</summary>
public static class PlotFigures
{
    /// <summary>The plots, by file name, each drawn when asked.</summary>
    public static IReadOnlyList<(string File, Func<Plot> Draw)> All(BenchmarkResults? results)
    {
        var plots = new List<(string, Func<Plot>)>
        {
            (StretchPlots.StretchBySpeedFile, () => StretchPlots.SpeedCurves(StretchBySpeed.MeasurePresets())),
            (StretchPlots.CollisionFile, () => StretchPlots.Collision(CollisionTrace.Figure1())),
        };
        if (results is not null)
        {
            plots.AddRange(PerformancePlots.All(results));
        }

        return plots;
    }

    /// <summary>Draws every plot into <paramref name="outDir"/>; returns an exit code.</summary>
    public static int Write(string outDir, TextWriter stdout, TextWriter stderr)
    {
        ArgumentNullException.ThrowIfNull(stdout);
        ArgumentNullException.ThrowIfNull(stderr);
        string? data = RepoPaths.FindRepositoryFolder(BenchmarkResults.Folder);
        if (data is null)
        {
            stderr.WriteLine($"error: {BenchmarkResults.Folder} (the committed benchmark results the charts read) not found above {AppContext.BaseDirectory}.");
            return ExitCodes.Failure;
        }

        try
        {
            Directory.CreateDirectory(outDir);
            foreach ((string file, Func<Plot> draw) in All(BenchmarkResults.Load(data)))
            {
                string path = Path.Combine(outDir, file);
                draw().SavePng(path, PlotStyle.Width, PlotStyle.Height);
                stdout.WriteLine($"wrote {path} (plot, {PlotStyle.Width}x{PlotStyle.Height})");
            }
        }
        catch (Exception ex) when (ex is IOException or UnauthorizedAccessException or FormatException)
        {
            stderr.WriteLine($"error: writing plots to '{outDir}' failed: {ex.Message}");
            return ExitCodes.Failure;
        }

        return ExitCodes.Ok;
    }
}
