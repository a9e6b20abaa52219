using System;
using System.Collections.Generic;
using System.IO;
using CartoonSim.Demo.Headless;
using CartoonSim.Demo.Plots;
using CartoonSim.Rendering;

namespace CartoonSim.Demo.Commands;

/// <summary>
/// <c>figures</c>: regenerates the strobe pictures of docs/figures.md and docs/parameters.md, the Breakout picture
/// (docs/images/breakout.png, drawn by the Breakout sample's strobe: <see cref="BreakoutFigure"/>) and the plots
/// (<see cref="PlotFigures"/>: stretch curves measured on real worlds, charts of the committed benchmark results).
/// </summary>
public sealed class FiguresCommand : ICommand
{
    /// <inheritdoc />
    public string Name => "figures";

    /// <inheritdoc />
    public string Usage => "figures --out DIR [--only figures|parameters|breakout|plots|bodies]";

    /// <inheritdoc />
    public string Summary => "Renders the reproduced paper figures (Breakout's included), the parameter pictures and the plots (stretch curves, benchmark charts) as PNGs into DIR (docs/images).";

    /// <inheritdoc />
    public int Run(string[] args, TextWriter stdout, TextWriter stderr)
    {
        string outDir;
        string? only;
        try
        {
            var o = new OptionSet(args, "--out", "--only");
            outDir = o.Required("--out");
            only = o.Optional("--only");
            if (only is not (null or "figures" or "parameters" or "breakout" or "plots" or "bodies"))
            {
                throw new UsageException($"option '--only' must be figures, parameters, breakout, plots or bodies; got '{only}'.");
            }
        }
        catch (UsageException ex)
        {
            stderr.WriteLine($"error: {ex.Message}");
            stderr.WriteLine($"usage: {Usage}");
            return ExitCodes.Usage;
        }

        var recipes = new List<FigureRecipe>();
        if (only is null or "figures")
        {
            recipes.AddRange(FigureRecipes.Figures());
        }

        if (only is null or "parameters")
        {
            recipes.AddRange(FigureRecipes.Parameters());
        }

        if (only is "bodies")
        {
            // Only on request until the preview body-body core keeps the ball pit's bodies in the box (FigureRecipes.BodyContacts).
            recipes.AddRange(FigureRecipes.BodyContacts());
        }

        if (only is null or "plots")
        {
            int plotted = PlotFigures.Write(outDir, stdout, stderr);
            if (plotted != ExitCodes.Ok || only is "plots")
            {
                return plotted;
            }
        }

        using GlHost? host = RenderCommand.StartHeadless(800, 500, 4, stderr);
        if (host is null)
        {
            return ExitCodes.Failure;
        }

        try
        {
            using var pictures = new PictureRenderer(host);
            foreach (FigureRecipe r in recipes)
            {
                StrobeResult result = r.Grid is (int columns, int rows)
                    ? pictures.RenderStrobeGrid(r.Scenes[0], r.Options, columns, rows, r.Width, r.Height)
                    : pictures.RenderStrobe(r.Scenes, r.Options, r.Width, r.Height, r.Camera, r.Stacked);
                string path = Path.Combine(outDir, r.FileName);
                PngWriter.Write(path, result.Image);
                stdout.WriteLine($"wrote {path} ({result.Ghosts} {(r.Grid is null ? "ghosts" : "panels")}, {result.Image.Width}x{result.Image.Height})");
            }

            if (only is null or "figures" or "breakout")
            {
                (Image image, int ghosts, _) = BreakoutFigure.Render(host);
                string path = Path.Combine(outDir, BreakoutFigure.FileName);
                PngWriter.Write(path, image);
                stdout.WriteLine($"wrote {path} ({ghosts} ghosts, {image.Width}x{image.Height}, Breakout autoplay {BreakoutFigure.Frames} frames)");
            }
        }
        catch (Exception ex) when (ex is IOException or UnauthorizedAccessException)
        {
            stderr.WriteLine($"error: writing figures to '{outDir}' failed: {ex.Message}");
            return ExitCodes.Failure;
        }

        return ExitCodes.Ok;
    }
}
