using ScottPlot;

namespace CartoonSim.Demo.Plots;

/// <summary>What every plot of docs/images shares: size, font, palette and line widths.</summary>
public static class PlotStyle
{
    /// <summary>Picture width, pixels.</summary>
    public const int Width = 900;

    /// <summary>Picture height, pixels.</summary>
    public const int Height = 450;

    /// <summary>The font every label uses: DejaVu Sans, from Debian's fonts-dejavu-core (.ci/system-packages.txt).</summary>
    public const string Font = "DejaVu Sans";

    /// <summary>The font files, loaded by path so every machine draws the same glyphs (SkiaSharp's NoDependencies build has no fontconfig).</summary>
    public const string FontFolder = "/usr/share/fonts/truetype/dejavu";

    private static readonly object s_fontLock = new();
    private static bool s_fontLoaded;

    /// <summary>Series colours, in order (Tableau 10, distinguishable in print and by most colour-blind readers).</summary>
    public static Color Series(int index) => new ScottPlot.Palettes.Category10().GetColor(index);

    /// <summary>A new plot with the shared font.</summary>
    public static Plot Create(string title, string xLabel, string yLabel)
    {
        LoadFont();
        var plot = new Plot();
        plot.Font.Set(Font);
        plot.Title(title);
        plot.XLabel(xLabel);
        plot.YLabel(yLabel);
        return plot;
    }

    private static void LoadFont()
    {
        lock (s_fontLock)
        {
            if (s_fontLoaded)
            {
                return;
            }

            string regular = System.IO.Path.Combine(FontFolder, "DejaVuSans.ttf"), bold = System.IO.Path.Combine(FontFolder, "DejaVuSans-Bold.ttf");
            if (!System.IO.File.Exists(regular) || !System.IO.File.Exists(bold))
            {
                throw new System.IO.FileNotFoundException($"the plots' font is missing: {regular} and {bold} (Debian: apt-get install fonts-dejavu-core)", regular);
            }

            Fonts.AddFontFile(Font, regular, bold: false, italic: false);
            Fonts.AddFontFile(Font, bold, bold: true, italic: false);
            s_fontLoaded = true;
        }
    }
}
