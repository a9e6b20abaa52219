using ScottPlot;

namespace CartoonSim.Demo.Plots;

/// <summary>What every plot of docs/images shares: size, font, palette and line widths.</summary>
public static class PlotStyle
{
    /// <summary>Picture width, pixels.</summary>
    public const int Width = 900;

    /// <summary>Picture height, pixels.</summary>
    public const int Height = 450;

    /// <summary>The font every label uses (DejaVu Sans, from Debian's fonts-dejavu-core, which Mesa's packages bring).</summary>
    public const string Font = "DejaVu Sans";

    /// <summary>Series colours, in order (Tableau 10, distinguishable in print and by most colour-blind readers).</summary>
    public static Color Series(int index) => new ScottPlot.Palettes.Category10().GetColor(index);

    /// <summary>A new plot with the shared font.</summary>
    public static Plot Create(string title, string xLabel, string yLabel)
    {
        var plot = new Plot();
        plot.Font.Set(Font);
        plot.Title(title);
        plot.XLabel(xLabel);
        plot.YLabel(yLabel);
        return plot;
    }
}
