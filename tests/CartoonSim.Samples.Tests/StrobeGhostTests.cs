using System;
using CartoonSim.Demo.Drawing;
using CartoonSim.Demo.Headless;
using CartoonSim.Rendering;
using CartoonSim.Scenes;
using NUnit.Framework;

namespace CartoonSim.Samples.Tests;

/// <summary>A Figure 1 strobe holds one separate ghost (connected component) per sampled instant.</summary>
[NonParallelizable]
public sealed class StrobeGhostTests
{
    [TestCase(12, 2.2, 1.6f)]
    [TestCase(20, 3.0, 1.6f)]
    public void Figure1Strobe_HasOneSeparateGhostPerSample(int everyFrames, double seconds, float spread)
    {
        // Samples at frames 0, k, 2k, ... <= seconds * 60. Ghosts are laid out `spread` m apart, more than the widest
        // squash (2 * 0.5 / sqrt(0.6) = 1.3 m), so none may touch; floors are not drawn, so only ghosts differ from
        // the background.
        int expected = ((int)Math.Round(seconds * 60) / everyFrames) + 1;
        var options = new StrobeOptions { EveryFrames = everyFrames, AtEvents = false, To = seconds, Spread = spread };
        StrobeResult result = GlThread.Run(pictures =>
        {
            pictures.DrawHalfSpaces = false;
            return pictures.RenderStrobe([FigureRecipes.Load("figure1.json", SceneLibrary.Figure1)], options, 800, 500);
        });
        GlThread.Save(result.Image, $"figure1_strobe_every{everyFrames}");

        var ghosts = Pixels.Components(result.Image, Pixels.NotBackground(Palette.Background), minPixels: 30);
        TestContext.Out.WriteLine($"expected {expected} ghosts; sampled {result.Ghosts}; components {ghosts.Count}: {string.Join(", ", ghosts)}");
        Assert.That(result.Ghosts, Is.EqualTo(expected), "sampled instants");
        Assert.That(ghosts, Has.Count.EqualTo(expected), "separate ghosts in the picture");
    }

    [Test]
    public void Figure1Strobe_WithOverlappingGhosts_MergesThem()
    {
        // The counter itself can fail: without the sideways layout the ghosts of a vertical bounce overlap.
        var options = new StrobeOptions { EveryFrames = 12, AtEvents = false, To = 2.2, Spread = 0f };
        StrobeResult result = GlThread.Run(pictures =>
        {
            pictures.DrawHalfSpaces = false;
            return pictures.RenderStrobe([SceneLibrary.Figure1()], options, 800, 500);
        });
        var ghosts = Pixels.Components(result.Image, Pixels.NotBackground(Palette.Background), minPixels: 30);
        Assert.That(ghosts.Count, Is.LessThan(result.Ghosts));
    }
}
