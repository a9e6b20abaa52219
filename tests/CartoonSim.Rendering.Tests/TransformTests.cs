using System;
using System.Numerics;
using CartoonSim.Rendering;
using NUnit.Framework;

namespace CartoonSim.Rendering.Tests;

public sealed class TransformTests
{
    [Test]
    public void NormalMatrixKeepsNormalsPerpendicularUnderNonUniformScale()
    {
        Matrix4x4 world = Transforms.StretchPose(2f, Quaternion.CreateFromYawPitchRoll(0.3f, 0.7f, -0.2f), new Vector3(1, 2, 3));
        Matrix4x4 nm = Transforms.NormalMatrix(world);
        Random rng = new(1);
        for (int i = 0; i < 100; i++)
        {
            Vector3 n = Vector3.Normalize(new Vector3((float)rng.NextDouble() - 0.5f, (float)rng.NextDouble() - 0.5f, (float)rng.NextDouble() - 0.5f));
            Vector3 t = Vector3.Normalize(Vector3.Cross(n, new Vector3(0.3f, 0.9f, -0.1f)));
            Vector3 tw = Vector3.TransformNormal(t, world);
            Vector3 nw = Vector3.TransformNormal(n, nm);
            Assert.That(Vector3.Dot(Vector3.Normalize(tw), Vector3.Normalize(nw)), Is.EqualTo(0f).Within(1e-5f));

            // The naive choice (world itself) must NOT be perpendicular in general: the check above can fail.
            Vector3 naive = Vector3.TransformNormal(n, world);
            if (i == 0)
            {
                Assert.That(MathF.Abs(Vector3.Dot(Vector3.Normalize(tw), Vector3.Normalize(naive))), Is.GreaterThan(1e-3f));
            }
        }
    }

    [Test]
    public void StretchPoseIsRowVectorScaleRotateTranslate()
    {
        // Local X stretched by 2, rotated +90 deg about Z (local X -> world +Y), then moved.
        Matrix4x4 w = Transforms.StretchPose(2f, Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2), new Vector3(5, 0, 0));
        Vector3 p = Vector3.Transform(Vector3.UnitX, w);
        Assert.That(Vector3.Distance(p, new Vector3(5, 2, 0)), Is.LessThan(1e-5f));
        Vector3 q = Vector3.Transform(Vector3.UnitY, w);
        Assert.That(Vector3.Distance(q, new Vector3(5 - (1f / MathF.Sqrt(2f)), 0, 0)), Is.LessThan(1e-5f));
        Assert.That(w.GetDeterminant(), Is.EqualTo(1f).Within(1e-5f), "volume preserving");
    }

    [Test]
    public void CameraProjectsTargetToImageCentreAndUsesGlDepth()
    {
        Camera cam = Camera.Perspective(new Vector3(0, 0, 10), Vector3.Zero, 60f);
        (Vector2 px, float w) = cam.WorldToPixel(Vector3.Zero, 200, 100);
        Assert.That(px.X, Is.EqualTo(100f).Within(1e-3f));
        Assert.That(px.Y, Is.EqualTo(50f).Within(1e-3f));
        Assert.That(w, Is.EqualTo(10f).Within(1e-4f));
        Matrix4x4 vp = cam.ViewProjection(2f);
        Vector4 near = Vector4.Transform(new Vector4(0, 0, 10 - cam.Near, 1), vp);
        Vector4 far = Vector4.Transform(new Vector4(0, 0, 10 - cam.Far, 1), vp);
        Assert.That(near.Z / near.W, Is.EqualTo(-1f).Within(1e-3f), "GL near plane at NDC z = -1");
        Assert.That(far.Z / far.W, Is.EqualTo(1f).Within(1e-3f));
        (Vector2 up, _) = cam.WorldToPixel(new Vector3(0, 1, 0), 200, 100);
        Assert.That(up.Y, Is.LessThan(50f), "world +Y is up in the image");
    }
}
