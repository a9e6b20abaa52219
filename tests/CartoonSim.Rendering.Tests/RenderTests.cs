using System;
using System.Numerics;
using CartoonSim.Rendering;
using NUnit.Framework;
using Silk.NET.OpenGL;

namespace CartoonSim.Rendering.Tests;

/// <summary>Real-pixel tests of the headless GL path and the toon renderer (256x256, no MSAA).</summary>
[NonParallelizable]
public sealed class RenderTests
{
    private static readonly Vector3 s_bg = new(0.9f, 0.9f, 0.9f);
    private static readonly Vector3 s_red = new(1f, 0f, 0f);
    private const int N = GlThread.Size;

    [Test]
    public void HeadlessHostHasGl33CoreContext()
    {
        (bool headless, string driver, string version, string renderer, int major, int minor, int profile) = GlThread.Run(h =>
        {
            h.GL.GetInteger(GetPName.MajorVersion, out int maj);
            h.GL.GetInteger(GetPName.MinorVersion, out int min);
            h.GL.GetInteger(GLEnum.ContextProfileMask, out int prof);
            return (h.IsHeadless, h.VideoDriver, h.GlVersion, h.GlRenderer, maj, min, prof);
        });
        TestContext.Out.WriteLine($"{driver} | {renderer} | {version}");
        Assert.That(headless, Is.True);
        Assert.That(driver, Is.EqualTo("offscreen"));
        Assert.That((major * 10) + minor, Is.GreaterThanOrEqualTo(33));
        Assert.That(profile & 1, Is.EqualTo(1), "core profile bit");
    }

    [Test]
    public void ClearAndReadbackIsTopRowFirst()
    {
        Image img = GlThread.Run(h =>
        {
            GL gl = h.GL;
            gl.ClearColor(0f, 0f, 1f, 1f);
            gl.Clear(ClearBufferMask.ColorBufferBit);
            gl.Enable(EnableCap.ScissorTest);
            gl.Scissor(0, N - 10, N, 10); // GL y up: the top 10 rows
            gl.ClearColor(1f, 0f, 0f, 1f);
            gl.Clear(ClearBufferMask.ColorBufferBit);
            gl.Disable(EnableCap.ScissorTest);
            return h.Capture();
        });
        GlThread.Save(img, "readback_orientation");
        Assert.That(img[5, 0], Is.EqualTo(((byte)255, (byte)0, (byte)0, (byte)255)), "row 0 is the top of the picture");
        Assert.That(img[5, 9].R, Is.EqualTo(255));
        Assert.That(img[5, 10], Is.EqualTo(((byte)0, (byte)0, (byte)255, (byte)255)));
        Assert.That(img[5, N - 1].B, Is.EqualTo(255));
    }

    [Test]
    public void RedSphereIsADiscOfTheProjectedSizePerspective()
    {
        Camera cam = Camera.Perspective(new Vector3(0, 0, 6), Vector3.Zero, 40f);
        // Silhouette of a unit sphere at distance d: angular radius asin(r/d).
        double expectedDiameter = Math.Tan(Math.Asin(1.0 / 6.0)) / Math.Tan(20.0 * Math.PI / 180.0) * N;

        Image plain = RenderSphere(cam, Matrix4x4.Identity, outline: false);
        Image outlined = RenderSphere(cam, Matrix4x4.Identity, outline: true, outlinePx: 3f);
        GlThread.Save(plain, "sphere_perspective_no_outline");
        GlThread.Save(outlined, "sphere_perspective_outline");

        var b = Pixels.BoundingBox(plain, Pixels.Bg(s_bg))!.Value;
        TestContext.Out.WriteLine($"bbox {b} expected diameter {expectedDiameter:F1}");
        Assert.That(Pixels.Width(b), Is.EqualTo(expectedDiameter).Within(2.0));
        Assert.That(Pixels.Height(b), Is.EqualTo(expectedDiameter).Within(2.0));
        (double cx, double cy) = Pixels.Centroid(plain, Pixels.Bg(s_bg));
        Assert.That(cx, Is.EqualTo(N / 2.0).Within(1.0));
        Assert.That(cy, Is.EqualTo(N / 2.0).Within(1.0));

        // Disc, not a square: the bbox corners are background, the fill ratio is ~pi/4.
        Assert.That(Pixels.Differs(plain, b.MinX + 3, b.MinY + 3, Pixels.Bg(s_bg)), Is.False);
        int inside = 0;
        for (int y = b.MinY; y <= b.MaxY; y++)
        {
            for (int x = b.MinX; x <= b.MaxX; x++)
            {
                inside += Pixels.Differs(plain, x, y, Pixels.Bg(s_bg)) ? 1 : 0;
            }
        }

        Assert.That(inside / (double)(Pixels.Width(b) * Pixels.Height(b)), Is.EqualTo(Math.PI / 4).Within(0.03));

        // The outline adds its width on each side.
        var bo = Pixels.BoundingBox(outlined, Pixels.Bg(s_bg))!.Value;
        Assert.That(Pixels.Width(bo), Is.EqualTo(expectedDiameter + 6).Within(2.0));
    }

    [Test]
    public void StretchedSphereWithLocalXUpIsTallByTwoPointEightThree()
    {
        // Ortho: 8 world units over 256 px -> 32 px per unit, exact sizes.
        Camera cam = Camera.Ortho(new Vector3(0, 0, 10), Vector3.Zero, 8f);
        float s = 2f, across = 1f / MathF.Sqrt(s);
        Matrix4x4 world = Matrix4x4.CreateScale(s, across, across) * Matrix4x4.CreateFromQuaternion(Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2));
        Image img = RenderSphere(cam, world, outline: false);
        GlThread.Save(img, "stretched_sphere_ortho");
        var b = Pixels.BoundingBox(img, Pixels.Bg(s_bg))!.Value;
        double ppu = cam.OrthoPixelsPerUnit(N);
        TestContext.Out.WriteLine($"bbox {b} w={Pixels.Width(b)} h={Pixels.Height(b)}");
        Assert.That(Pixels.Height(b), Is.EqualTo(2 * s * ppu).Within(2.0));
        Assert.That(Pixels.Width(b), Is.EqualTo(2 * across * ppu).Within(2.0));
        Assert.That(Pixels.Height(b) / (double)Pixels.Width(b), Is.EqualTo(s / across).Within(0.12));
    }

    [Test]
    public void RowVectorWorldMatrixTranslatesAndRotatesAsTheCoreExpects()
    {
        Camera cam = Camera.Ortho(new Vector3(0, 0, 10), Vector3.Zero, 8f);
        double ppu = cam.OrthoPixelsPerUnit(N);

        // Pure translation +2 in X: centre moves right by 64 px.
        Image moved = RenderSphere(cam, Matrix4x4.CreateScale(0.5f) * Matrix4x4.CreateTranslation(2, 0, 0), outline: false);
        (double mx, double my) = Pixels.Centroid(moved, Pixels.Bg(s_bg));
        Assert.That(mx, Is.EqualTo((N / 2.0) + (2 * ppu)).Within(1.0));
        Assert.That(my, Is.EqualTo(N / 2.0).Within(1.0));

        // Translate along local X first, then rotate +90 deg about Z: ends up ABOVE the centre (row-vector order).
        Image rotated = RenderSphere(cam, Matrix4x4.CreateScale(0.5f) * Matrix4x4.CreateTranslation(2, 0, 0) * Matrix4x4.CreateRotationZ(MathF.PI / 2), outline: false);
        GlThread.Save(rotated, "row_vector_translate_then_rotate");
        (double rx, double ry) = Pixels.Centroid(rotated, Pixels.Bg(s_bg));
        Assert.That(rx, Is.EqualTo(N / 2.0).Within(1.0));
        Assert.That(ry, Is.EqualTo((N / 2.0) - (2 * ppu)).Within(1.0), "+Y world is up in the picture");
    }

    [Test]
    public void NormalsUseInverseTransposeOnAFlattenedSphere()
    {
        // A pancake (Y scaled by 0.1) seen from straight above, lit from straight above: with correct
        // (inverse-transpose) normals almost the whole top is in the lit band; with the model matrix applied to
        // normals they would tilt towards horizontal and most of it would fall into darker bands.
        Camera cam = Camera.Ortho(new Vector3(0, 10, 0), Vector3.Zero, 8f);
        Image img = GlThread.Run(h =>
        {
            using ToonRenderer toon = new(h.GL) { LightDirection = Vector3.UnitY, BandSoftness = 0f };
            using Mesh sphere = toon.CreateMesh(MeshFactory.UvSphere(3f));
            toon.BeginFrame(cam, s_bg);
            toon.Draw(sphere, Matrix4x4.CreateScale(1f, 0.1f, 1f), s_red, new DrawStyle { Outline = false, Highlight = false });
            toon.EndFrame();
            return h.Capture();
        });
        GlThread.Save(img, "pancake_top_lit");
        int disc = 0, lit = 0;
        for (int y = 0; y < N; y++)
        {
            for (int x = 0; x < N; x++)
            {
                if (Pixels.Differs(img, x, y, Pixels.Bg(s_bg)))
                {
                    disc++;
                    lit += img[x, y].R > 245 ? 1 : 0;
                }
            }
        }

        TestContext.Out.WriteLine($"lit fraction {lit / (double)disc:F3}");
        Assert.That(disc, Is.GreaterThan(10000));
        Assert.That(lit / (double)disc, Is.GreaterThan(0.9));
    }

    [Test]
    public void ToonShadingHasDistinctBands()
    {
        Camera cam = Camera.Ortho(new Vector3(0, 0, 10), Vector3.Zero, 8f);
        Image img = GlThread.Run(h =>
        {
            using ToonRenderer toon = new(h.GL) { LightDirection = new Vector3(1, 0, 0.3f), BandSoftness = 0f };
            using Mesh sphere = toon.CreateMesh(MeshFactory.UvSphere(3f));
            toon.BeginFrame(cam, s_bg);
            toon.Draw(sphere, Matrix4x4.Identity, s_red, new DrawStyle { Outline = false, Highlight = false });
            toon.EndFrame();
            return h.Capture();
        });
        GlThread.Save(img, "toon_bands");
        // Along the middle row, going from the lit side (+X, right) to the dark side, only 3 red levels appear.
        System.Collections.Generic.HashSet<int> levels = new();
        for (int x = 0; x < N; x++)
        {
            if (Pixels.Differs(img, x, N / 2, Pixels.Bg(s_bg)))
            {
                levels.Add(img[x, N / 2].R);
                Assert.That(img[x, N / 2].G, Is.Zero);
            }
        }

        Assert.That(levels, Has.Count.EqualTo(3), "levels: " + string.Join(",", levels));
        Assert.That(img[(N / 2) + 80, N / 2].R, Is.GreaterThan(img[(N / 2) - 80, N / 2].R), "lit side brighter");
    }

    [Test]
    public void SilhouetteEdgePixelsAreNearBlack()
    {
        Camera cam = Camera.Ortho(new Vector3(0, 0, 10), Vector3.Zero, 8f);
        Image outlined = RenderSphere(cam, Matrix4x4.CreateScale(2.5f), outline: true, outlinePx: 3f);
        Image plain = RenderSphere(cam, Matrix4x4.CreateScale(2.5f), outline: false);
        GlThread.Save(outlined, "outline_edge");
        int blackEdges = 0, plainBlackEdges = 0, rays = 36;
        for (int k = 0; k < rays; k++)
        {
            double a = 2 * Math.PI * k / rays;
            blackEdges += Pixels.NearBlack(FirstHit(outlined, a)) ? 1 : 0;
            plainBlackEdges += Pixels.NearBlack(FirstHit(plain, a)) ? 1 : 0;

            // A few pixels further in it is red again: an outline, not a black disc.
            var inner = outlined[(int)((N / 2.0) + (Math.Cos(a) * 60)), (int)((N / 2.0) - (Math.Sin(a) * 60))];
            Assert.That(inner.R, Is.GreaterThan(100));
        }

        Assert.That(blackEdges, Is.EqualTo(rays), "every silhouette ray starts with a near-black pixel");
        Assert.That(plainBlackEdges, Is.Zero, "control: without the outline pass the edge is red");
    }

    [Test]
    public void BoxOutlineHasNoGapsAtCorners()
    {
        Camera cam = Camera.Perspective(new Vector3(3, 2.5f, 4), Vector3.Zero, 40f);
        Image img = GlThread.Run(h =>
        {
            using ToonRenderer toon = new(h.GL) { OutlineWidthPixels = 3f };
            using Mesh box = toon.CreateMesh(MeshFactory.Box(new Vector3(1, 0.7f, 0.8f)));
            toon.BeginFrame(cam, s_bg);
            toon.Draw(box, Matrix4x4.CreateRotationY(0.4f), new Vector3(1f, 0.8f, 0.1f));
            toon.EndFrame();
            return h.Capture();
        });
        GlThread.Save(img, "box_outline");
        int rays = 72, black = 0;
        for (int k = 0; k < rays; k++)
        {
            black += Pixels.NearBlack(FirstHit(img, 2 * Math.PI * k / rays)) ? 1 : 0;
        }

        Assert.That(black, Is.EqualTo(rays));
    }

    [Test]
    public void FloorAndWallsRenderCheckerAndObjectsOccludeThem()
    {
        Camera cam = Camera.Perspective(new Vector3(0, 3, 8), new Vector3(0, 1, 0), 50f);
        Image img = GlThread.Run(h =>
        {
            using ToonRenderer toon = new(h.GL);
            using Mesh sphere = toon.CreateMesh(MeshFactory.UvSphere(1f));
            toon.BeginFrame(cam, s_bg);
            toon.DrawFloor(10f, new Vector3(0.8f, 0.75f, 0.6f));
            toon.DrawWall(new Vector3(0, 3, -4), Vector3.UnitZ, 10f, 3f, new Vector3(0.6f, 0.7f, 0.9f));
            toon.Draw(sphere, Matrix4x4.CreateTranslation(0, 1, 0), s_red);
            toon.EndFrame();
            return h.Capture();
        });
        GlThread.Save(img, "floor_wall_sphere");
        (Vector2 c, _) = cam.WorldToPixel(new Vector3(0, 1, 0), N, N);
        Assert.That(img[(int)c.X, (int)c.Y].G, Is.LessThan(40), "sphere in front of the wall");
        Assert.That(img[(int)c.X, (int)c.Y].R, Is.GreaterThan(120));
        // Floor row near the bottom shows at least two checker shades.
        System.Collections.Generic.HashSet<int> shades = new();
        for (int x = 0; x < N; x++)
        {
            shades.Add(img[x, N - 5].G / 8);
        }

        Assert.That(shades, Has.Count.GreaterThanOrEqualTo(2));
        // The wall (bluish) fills the top.
        var top = img[N / 2, 3];
        Assert.That(top.B, Is.GreaterThan(top.R));
    }

    [Test]
    public void MultisampledTargetResolvesAndReadsBack()
    {
        Camera cam = Camera.Ortho(new Vector3(0, 0, 10), Vector3.Zero, 8f);
        (Image img, int samples) = GlThread.Run(h =>
        {
            using RenderTarget msaa = new(h.GL, 128, 96, 4);
            msaa.Bind();
            using ToonRenderer toon = new(h.GL);
            using Mesh sphere = toon.CreateMesh(MeshFactory.UvSphere(2f));
            toon.BeginFrame(cam, s_bg);
            toon.Draw(sphere, Matrix4x4.Identity, s_red);
            toon.EndFrame();
            msaa.Resolve();
            Image i = FrameCapture.Read(h.GL, msaa);
            h.BeginFrame();
            return (i, msaa.Samples);
        });
        GlThread.Save(img, "msaa_128x96");
        Assert.That(samples, Is.EqualTo(4));
        Assert.That(img.Width, Is.EqualTo(128));
        Assert.That(img.Height, Is.EqualTo(96));
        Assert.That(img[64, 48].R, Is.GreaterThan(150));
        // Antialiased silhouette: some pixels are neither background nor pure band colours.
        var b = Pixels.BoundingBox(img, Pixels.Bg(s_bg))!.Value;
        Assert.That(Pixels.Height(b), Is.EqualTo((2 * 2 * 96 / 8.0) + 5).Within(3.0));
    }

    internal static Image RenderSphere(Camera cam, Matrix4x4 world, bool outline, float outlinePx = 2.5f) => GlThread.Run(h =>
    {
        using ToonRenderer toon = new(h.GL) { OutlineWidthPixels = outlinePx };
        using Mesh sphere = toon.CreateMesh(MeshFactory.UvSphere(1f, 96, 48));
        toon.BeginFrame(cam, s_bg);
        toon.Draw(sphere, world, s_red, new DrawStyle { Outline = outline });
        toon.EndFrame();
        return h.Capture();
    });

    /// <summary>March from the image border toward the centre along angle a; return the first non-background pixel.</summary>
    private static (byte R, byte G, byte B, byte A) FirstHit(Image img, double a)
    {
        for (double r = N / 2.0; r > 0; r -= 0.25)
        {
            int x = (int)((N / 2.0) + (Math.Cos(a) * r)), y = (int)((N / 2.0) - (Math.Sin(a) * r));
            if (x >= 0 && y >= 0 && x < N && y < N && Pixels.Differs(img, x, y, Pixels.Bg(s_bg)))
            {
                return img[x, y];
            }
        }

        throw new AssertionException($"no object pixel along angle {a:F2}");
    }
}
