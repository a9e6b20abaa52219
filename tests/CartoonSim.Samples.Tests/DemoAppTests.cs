using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using CartoonSim.Demo.Interactive;
using CartoonSim.Rendering;
using ImGuiNET;
using NUnit.Framework;
using SDL;

namespace CartoonSim.Samples.Tests;

/// <summary>The interactive demo's frames (panel and scene) drawn offscreen at the default window size.</summary>
[NonParallelizable]
public sealed class DemoAppTests
{
    /// <summary>The demo window's default size (<see cref="DemoApp.Run"/>).</summary>
    private const int Width = 1280, Height = 720;

    private static readonly SDL_Event[] s_noEvents = [];

    [Test]
    public void Panel_FitsEveryLabelAndItsWholeHeight_ForEveryScene()
    {
        var layouts = GlThread.RunOnHost(host =>
        {
            host.Target.Resize(Width, Height);
            using var app = new DemoApp(host, DemoScenes.All(null));
            var result = new List<(string Scene, PanelLayout Layout, Image Picture)>();
            for (int i = 0; i < app.Scenes.Count; i++)
            {
                Assert.That(app.SelectScene(i, TextWriter.Null), Is.True, app.Status);
                for (int f = 0; f < 3; f++)
                {
                    app.Frame(s_noEvents, DemoApp.Dt, TextWriter.Null); // ImGui lays a new window out on its first frame
                }

                result.Add((app.Scenes[i].Label, app.Panel!, host.Capture()));
            }

            return result;
        });

        foreach (var (scene, layout, picture) in layouts)
        {
            string name = "demo_panel_" + new string(scene.Where(char.IsLetterOrDigit).ToArray()).ToLowerInvariant();
            GlThread.Save(picture, name);
            TestContext.Out.WriteLine($"{scene}: {layout}");
            Assert.That((picture.Width, picture.Height), Is.EqualTo((Width, Height)));
            Assert.That(layout.Display, Is.EqualTo(new System.Numerics.Vector2(Width, Height)), scene);
            Assert.That(layout.Items, Is.GreaterThan(20), $"{scene}: every widget was measured");
            Assert.That(layout.WidestItemRight, Is.LessThanOrEqualTo(layout.ContentRight), $"{scene}: no label runs past the panel's edge");
            Assert.That(layout.HiddenHeight, Is.Zero, $"{scene}: nothing is scrolled out of the panel");
            Assert.That(layout.Position.Y + layout.Size.Y, Is.LessThanOrEqualTo(Height), $"{scene}: the panel ends inside the window");
            Assert.That(layout.Fits, Is.True, scene);
        }
    }

    [Test]
    public void Panel_Layout_ReportsOverflow_WhenAnItemIsWiderThanThePanel()
    {
        // The measure itself can fail: a label past the content edge is caught.
        var layout = new PanelLayout(new(10, 10), new(300, 400), ContentRight: 302, WidestItemRight: 340, HiddenHeight: 0, Display: new(Width, Height), Items: 24);
        Assert.That(layout.Fits, Is.False);
        Assert.That((layout with { WidestItemRight = 302 }).Fits, Is.True);
        Assert.That((layout with { WidestItemRight = 302, HiddenHeight = 12 }).Fits, Is.False);
    }

    [Test]
    public void StepReadout_IsInMicroseconds_AndTheFontHasTheMicroSign()
    {
        (string line, bool glyph, int samples) = GlThread.RunOnHost(host =>
        {
            host.Target.Resize(Width, Height);
            using var app = new DemoApp(host, DemoScenes.All(null));
            app.SelectScene(0, TextWriter.Null);
            for (int f = 0; f < 10; f++)
            {
                app.Frame(s_noEvents, DemoApp.Dt, TextWriter.Null);
            }

            bool hasGlyph;
            unsafe
            {
                hasGlyph = ImGui.GetFont().FindGlyphNoFallback('\u00b5').NativePtr != null;
            }

            return (app.Timing.Describe(), hasGlyph, app.Timing.Samples);
        });

        TestContext.Out.WriteLine(line);
        Assert.That(samples, Is.EqualTo(10), "one step per 1/60 s frame");
        Assert.That(line, Does.Match(@"^world\.Step \d+\.\d \u00b5s \(avg \d+\.\d \u00b5s over 10\)$"));
        Assert.That(glyph, Is.True, "ImGui's default font draws µ (not the fallback box)");
    }

    [Test]
    public void FigureScene_StartsOver_OnceItHasSettled_AndThePlaygroundDoesNot()
    {
        // 8 steps a frame: 12 s of Figure 1 (it rests at about 8.5 s; the loop holds 1.5 s) in 90 frames.
        (int figureRestarts, double figureTime, double figureLongest, int playgroundRestarts, double playgroundTime) = GlThread.RunOnHost(host =>
        {
            host.Target.Resize(Width, Height);
            List<DemoScene> scenes = DemoScenes.All(null);
            using var app = new DemoApp(host, scenes);
            app.SelectScene(scenes.FindIndex(s => s.Files.SequenceEqual(["figure1.json"])), TextWriter.Null);
            double longest = 0;
            for (int f = 0; f < 90; f++)
            {
                app.Frame(s_noEvents, 8 * DemoApp.Dt, TextWriter.Null);
                longest = Math.Max(longest, app.SceneTime);
            }

            (int r, double t) = (app.Restarts, app.SceneTime);
            app.SelectScene(scenes.FindIndex(s => s.Files.SequenceEqual(["playground.json"])), TextWriter.Null);
            for (int f = 0; f < 90; f++)
            {
                app.Frame(s_noEvents, 8 * DemoApp.Dt, TextWriter.Null);
            }

            return (r, t, longest, app.Restarts, app.SceneTime);
        });

        TestContext.Out.WriteLine($"figure 1: {figureRestarts} restarts, longest run {figureLongest:F2} s, now {figureTime:F2} s; playground: {playgroundRestarts} restarts, {playgroundTime:F2} s");
        Assert.That(figureRestarts, Is.EqualTo(1));
        Assert.That(figureLongest, Is.InRange(9.0, 10.5), "it ran until 1.5 s after the ball came to rest");
        Assert.That(figureTime, Is.EqualTo(12.0 - figureLongest).Within(8 * DemoApp.Dt + 1e-6), "and then started again from t = 0");
        Assert.That(playgroundRestarts, Is.Zero);
        Assert.That(playgroundTime, Is.EqualTo(12.0).Within(1e-3), "the playground keeps running");
    }
}
