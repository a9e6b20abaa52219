using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using CartoonSim.Rendering;
using NUnit.Framework;

namespace CartoonSim.Rendering.Tests;

[NonParallelizable]
public sealed class StrobeTests
{
    private static readonly Vector3 s_bg = new(0.9f, 0.9f, 0.9f);

    [TestCase(StrobeFade.Alpha)]
    [TestCase(StrobeFade.Lighten)]
    public void FiveSeparatedPosesGiveFiveComponentsFadingWithAge(StrobeFade fade)
    {
        Image img = RenderStrobe(fade, spacing: 1.55f, count: 5);
        GlThread.Save(img, $"strobe5_{fade}");
        List<int> comps = Pixels.Components(img, Pixels.Bg(s_bg));
        TestContext.Out.WriteLine("component sizes: " + string.Join(",", comps));
        Assert.That(comps, Has.Count.EqualTo(5));

        // Oldest (left) to newest (right): contrast against the background grows.
        double[] contrast = new double[5];
        for (int i = 0; i < 5; i++)
        {
            float x = -3.1f + (i * 1.55f);
            int px = (int)((GlThread.Size / 2.0) + (x * GlThread.Size / 8.0));
            var p = img[px, GlThread.Size / 2];
            contrast[i] = Math.Abs(p.R - 230) + Math.Abs(p.G - 230) + Math.Abs(p.B - 230);
        }

        TestContext.Out.WriteLine("centre contrast oldest->newest: " + string.Join(",", contrast.Select(c => c.ToString("F0", System.Globalization.CultureInfo.InvariantCulture))));
        for (int i = 1; i < 5; i++)
        {
            Assert.That(contrast[i], Is.GreaterThan(contrast[i - 1]));
        }
    }

    [Test]
    public void OverlappingPosesMergeIntoOneComponent()
    {
        // Control for the counter above: it can report fewer than 5.
        Image img = RenderStrobe(StrobeFade.Alpha, spacing: 0.5f, count: 5);
        GlThread.Save(img, "strobe5_overlapping");
        Assert.That(Pixels.Components(img, Pixels.Bg(s_bg)), Has.Count.EqualTo(1));
    }

    [Test]
    public void CapacityDropsOldestSnapshots()
    {
        Strobe s = new(3) { OldestOpacity = 0.2f };
        for (int i = 0; i < 5; i++)
        {
            s.Record(null!, Matrix4x4.CreateTranslation(i, 0, 0), Vector3.One);
        }

        Assert.That(s.Count, Is.EqualTo(3));
        Assert.That(s.Snapshots[0][0].World.Translation.X, Is.EqualTo(2f));
        Assert.That(s.OpacityOf(0), Is.EqualTo(0.2f).Within(1e-6f));
        Assert.That(s.OpacityOf(2), Is.EqualTo(1f).Within(1e-6f));
    }

    private static Image RenderStrobe(StrobeFade fade, float spacing, int count) => GlThread.Run(h =>
    {
        Camera cam = Camera.Ortho(new Vector3(0, 0, 10), Vector3.Zero, 8f);
        using ToonRenderer toon = new(h.GL);
        using Mesh sphere = toon.CreateMesh(MeshFactory.UvSphere(0.6f));
        Strobe strobe = new(count) { Fade = fade, FadeColour = s_bg, OldestOpacity = 0.25f };
        float x0 = -spacing * (count - 1) / 2f;
        for (int i = 0; i < count; i++)
        {
            // Squash/stretch along local X, tilted, as a body in flight would be.
            strobe.Record(sphere, Transforms.StretchPose(1f + (0.1f * i), Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 0.3f * i), new Vector3(x0 + (i * spacing), 0, 0)), new Vector3(0.9f, 0.15f, 0.1f));
        }

        toon.BeginFrame(cam, s_bg);
        strobe.Draw(toon);
        toon.EndFrame();
        return h.Capture();
    });
}
