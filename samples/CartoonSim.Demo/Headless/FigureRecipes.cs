using System;
using System.Collections.Generic;
using System.IO;
using System.Numerics;
using CartoonSim.Scenes;

namespace CartoonSim.Demo.Headless;

/// <summary>One picture of docs/figures.md or docs/parameters.md: which scenes, sampled how.</summary>
/// <param name="FileName">PNG file name.</param>
/// <param name="Scenes">Scenes drawn side by side (left to right).</param>
/// <param name="Options">Strobe sampling.</param>
/// <param name="Width">Picture width (for a grid: of one panel).</param>
/// <param name="Height">Picture height (for a grid: of one panel).</param>
/// <param name="Grid">Columns and rows of a panel grid (the paper's Figure 7 layout), or null for one composite.</param>
/// <param name="Stacked">Scenes one above the other instead of side by side.</param>
/// <param name="Camera">How the camera is chosen (a composite's; a grid always uses <see cref="CameraMode.Auto"/>).</param>
public sealed record FigureRecipe(string FileName, IReadOnlyList<SceneDef> Scenes, StrobeOptions Options, int Width, int Height, (int Columns, int Rows)? Grid = null, bool Stacked = false, CameraMode Camera = CameraMode.Auto);

/// <summary>The recipes of the reproduced figures and of the parameter pictures (the <c>figures</c> command).</summary>
public static class FigureRecipes
{
    /// <summary>
    /// Figure 1: the ball's drop, bounce and rise to the apex. Ghosts every 12 frames (0.2 s) plus impact, maximum
    /// squash and take-off, laid out 1.5 m apart along X so the ghosts of the vertical bounce stand side by side.
    /// </summary>
    public static StrobeOptions Figure1Options => new() { EveryFrames = 12, AtEvents = true, To = 2.2, Spread = 1.5f };

    /// <summary>The paper's figures, from the shipped scene files.</summary>
    public static IReadOnlyList<FigureRecipe> Figures() =>
    [
        new("figure1-strobe.png", [Load("figure1.json", SceneLibrary.Figure1)], Figure1Options, 800, 500),
        new("figure2-3-strobe.png", [Load("figure2.json", SceneLibrary.Figure2), Load("figure3.json", SceneLibrary.Figure3)],
            new StrobeOptions { EveryFrames = 12, AtEvents = true, AroundFirstImpact = (0.25, 0.72), Spread = 1.4f }, 900, 0),
        new("figure5-strobe.png", [Load("figure5.json", SceneLibrary.Figure5)],
            new StrobeOptions { EveryFrames = 15, CollisionEveryFrames = 3, AtEvents = true, To = 1.45 }, 800, 0),
        new("figure7-strobe.png", [Load("figure7.json", SceneLibrary.Figure7)],
            new StrobeOptions { EveryFrames = 3, AtEvents = true, AroundFirstImpact = (0.12, 0.5) }, 300, 240, (3, 3)),
        new("billiards-strobe.png", [Load("billiards.json", SceneLibrary.Billiards)], BilliardsOptions, 900, 500, Camera: CameraMode.Top),
    ];

    /// <summary>
    /// The ball pit's strobe (docs/figures.md), drawn by <c>figures --only bodies</c>. Not part of the default run, so
    /// not in docs/images yet: on the preview body-body core the 300-body pit throws bodies far out of the box
    /// (docs/reliability.md, open defects), which leaves nothing readable to draw. Once that is fixed, move it to
    /// <see cref="Figures"/> and commit the picture.
    /// </summary>
    public static IReadOnlyList<FigureRecipe> BodyContacts() =>
    [
        new("ball-pit-strobe.png", [Load("ball-pit.json", () => SceneLibrary.BallPit(SceneLibrary.BallPitCount, seed: 1))], BallPitOptions, 900, 600),
    ];

    /// <summary>The ball pit (docs/figures.md): the pour's last bodies landing on the pile.</summary>
    public static StrobeOptions BallPitOptions => new() { EveryFrames = 6, AtEvents = false, From = 1.3, To = 1.6 };

    /// <summary>Billiards (docs/figures.md), seen from above: the cue ball's run and the break.</summary>
    public static StrobeOptions BilliardsOptions => new() { EveryFrames = 4, AtEvents = false, To = 0.5 };

    /// <summary>One picture per style parameter: the Figure 1 drop with a low value (left) and a high value (right).</summary>
    public static IReadOnlyList<FigureRecipe> Parameters()
    {
        CartoonStyle f = CartoonStyle.Figure1;
        var around = new StrobeOptions { EveryFrames = 8, AtEvents = true, AroundFirstImpact = (0.3, 0.55), Spread = 1.45f };
        var rise = around with { AroundFirstImpact = (0.25, 0.75) };
        return
        [
            Pair("param-restitution.png", f.WithRestitution(0.2f), f.WithRestitution(0.9f), rise),
            Pair("param-max-stretch.png", f.WithLimits(1.2f, 0.5f), f.WithLimits(3f, 0.5f), around),
            Pair("param-min-squash.png", f.WithLimits(2f, 0.85f), f.WithLimits(2f, 0.2f), around),
            Pair("param-stretch-rate.png", f.WithRates(0.02f, 1f), f.WithRates(1f, 1f), around),
            Pair("param-squash-rate.png", f.WithRates(0.1f, 0.4f), f.WithRates(0.1f, 3f), around with { EveryFrames = 5, AroundFirstImpact = (0.15, 0.7), Spread = 1.6f }),
            new("param-rest-speed.png", [Drop(f, 2f, SceneLibrary.EarthGravity), Drop(f.WithRestSpeed(7f), 2f, SceneLibrary.EarthGravity)],
                new StrobeOptions { EveryFrames = 6, AtEvents = true, To = 1.6, Spread = 1.45f }, 800, 0, Stacked: true),
            new("param-gravity.png", [Drop(f, 10f, new Vector3(0, -3f, 0)), Drop(f, 10f, new Vector3(0, -30f, 0))], around, 800, 0, Stacked: true),
        ];
    }

    /// <summary>A shipped scene file, or its <see cref="SceneLibrary"/> builder when no samples/scenes folder is found.</summary>
    public static SceneDef Load(string fileName, Func<SceneDef> fallback)
    {
        ArgumentNullException.ThrowIfNull(fallback);
        string? path = SceneFiles.Shipped(fileName);
        return path is not null && File.Exists(path) ? SceneReader.Load(path) : fallback();
    }

    /// <summary>The Figure 1 ball (0.5 m) dropped from <paramref name="height"/> m with <paramref name="style"/> and <paramref name="gravity"/>.</summary>
    public static SceneDef Drop(CartoonStyle style, float height, Vector3 gravity)
    {
        var body = new SceneBody(SceneShape.Sphere(0.5f), new Vector3(0, height + 0.5f, 0), Vector3.Zero, style);
        return new SceneDef("drop", gravity, DeformationMode.Volume, [body], [SceneCollider.HalfSpace(Vector3.UnitY, Vector3.Zero)]);
    }

    private static FigureRecipe Pair(string file, CartoonStyle low, CartoonStyle high, StrobeOptions options) =>
        new(file, [Drop(low, 10f, SceneLibrary.EarthGravity), Drop(high, 10f, SceneLibrary.EarthGravity)], options, 800, 0, Stacked: true);
}
