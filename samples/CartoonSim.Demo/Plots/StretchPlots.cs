using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using ScottPlot;

namespace CartoonSim.Demo.Plots;

/// <summary>The stretch plots of docs/parameters.md and docs/model.md: s(v) for each preset and s(t) through the Figure 1 collision.</summary>
public static class StretchPlots
{
    /// <summary>File name of the s(v) plot.</summary>
    public const string StretchBySpeedFile = "plot-stretch-by-speed.png";

    /// <summary>File name of the s(t) plot.</summary>
    public const string CollisionFile = "plot-figure1-collision.png";

    /// <summary>s(v) of every preset, each with its s_max as a dotted line of the same colour.</summary>
    public static Plot SpeedCurves(IReadOnlyList<StretchBySpeed> curves)
    {
        ArgumentNullException.ThrowIfNull(curves);
        Plot plot = PlotStyle.Create("Free-space stretch s(v) of each CartoonStyle preset", "speed |v| (m/s)", "stretch s");
        // Presets with the same s_max and k_str have the same curve: one line, both names.
        var groups = curves.GroupBy(c => (c.Style.MaxStretch, c.Style.StretchRate)).ToArray();
        for (int i = 0; i < groups.Length; i++)
        {
            StretchBySpeed c = groups[i].First();
            Color color = PlotStyle.Series(i);
            var line = plot.Add.ScatterLine(c.Speeds, c.Stretches, color);
            line.LineWidth = 2.5f;
            string names = string.Join(", ", groups[i].Select(g => g.Preset));
            line.LegendText = string.Create(CultureInfo.InvariantCulture, $"{names}: s_max {c.Style.MaxStretch:0.##}, k_str {c.Style.StretchRate:0.##} s/m");
            var limit = plot.Add.HorizontalLine(c.Style.MaxStretch, 1f, color, LinePattern.Dotted);
            limit.ExcludeFromLegend = true;
        }

        plot.Axes.SetLimits(0, Plots.StretchBySpeed.MaxSpeed, 0.9, 2.6);
        plot.ShowLegend(Edge.Right);
        return plot;
    }

    /// <summary>s(t) of the Figure 1 ball from just before its first impact to just after its take-off, phases marked.</summary>
    public static Plot Collision(CollisionTrace trace)
    {
        ArgumentNullException.ThrowIfNull(trace);
        double from = trace.Impact.Time - 0.15, to = trace.TakeOff.Time + 0.15;
        var xs = new List<double>();
        var ys = new List<double>();
        for (int i = 0; i < trace.Times.Length; i++)
        {
            if (trace.Times[i] >= from && trace.Times[i] <= to)
            {
                xs.Add(trace.Times[i]);
                ys.Add(trace.Stretches[i]);
            }
        }

        Plot plot = PlotStyle.Create("Figure 1 ball: stretch s(t) through its first collision", "world time t (s)", "stretch s");
        var curve = plot.Add.ScatterLine(xs.ToArray(), ys.ToArray(), PlotStyle.Series(0));
        curve.LineWidth = 2.5f;
        curve.LegendText = "s(t), GetPose after each 1 ms step";
        Mark(plot, trace.Impact, "impact", PlotStyle.Series(3));
        Mark(plot, trace.MaxSquash, "max squash (t_mid)", PlotStyle.Series(2));
        Mark(plot, trace.TakeOff, "take-off", PlotStyle.Series(1));
        plot.Axes.SetLimits(from, to, 0.4, 2.1);
        plot.ShowLegend(Alignment.UpperRight);
        return plot;
    }

    private static void Mark(Plot plot, (double Time, double Stretch) at, string name, Color color)
    {
        var line = plot.Add.VerticalLine(at.Time, 1.5f, color, LinePattern.Dashed);
        line.LegendText = string.Create(CultureInfo.InvariantCulture, $"{name}: t = {at.Time:0.0000} s, s = {at.Stretch:0.000}");
        plot.Add.Marker(at.Time, at.Stretch, MarkerShape.FilledCircle, 9f, color);
    }
}
