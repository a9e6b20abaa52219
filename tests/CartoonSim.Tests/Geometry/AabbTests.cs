using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using CartoonSim.Tests.Collision;
using NUnit.Framework;

namespace CartoonSim.Tests.Geometry;

[TestFixture]
public sealed class AabbTests
{
    [Test]
    public void OfMapped_EqualsBoundsOfTransformedCorners_WhenBoxIsDeformed()
    {
        var rng = new Random(1);
        for (int trial = 0; trial < 200; ++trial)
        {
            var h = new Vector3(0.1f + rng.NextSingle(), 0.1f + rng.NextSingle(), 0.1f + rng.NextSingle());
            var shape = ShapeDef.Box(h);
            Affine pose = RandomGeometry.Deformation(rng, RandomGeometry.InBall(rng, 10f));
            Vector3 min = new(float.MaxValue), max = new(float.MinValue);
            for (int i = 0; i < 8; ++i)
            {
                Vector3 c = pose.Transform(new Vector3((i & 1) != 0 ? h.X : -h.X, (i & 2) != 0 ? h.Y : -h.Y, (i & 4) != 0 ? h.Z : -h.Z));
                min = Vector3.Min(min, c);
                max = Vector3.Max(max, c);
            }

            Aabb box = Aabb.OfMapped(shape, pose);
            Aabb viaConvex = Aabb.Of(new MappedShape(shape, pose));
            Assert.That(Vector3.Distance(box.Min, min), Is.LessThan(1e-5f));
            Assert.That(Vector3.Distance(box.Max, max), Is.LessThan(1e-5f));
            Assert.That(Vector3.Distance(viaConvex.Min, min), Is.LessThan(1e-5f));
            Assert.That(Vector3.Distance(viaConvex.Max, max), Is.LessThan(1e-5f));
        }
    }

    [Test]
    public void OfMapped_IsEllipsoidExtent_WhenSphereIsStretched()
    {
        // Sphere r stretched by s along world x: extent along x is r s, along y and z r / sqrt s.
        float r = 0.5f, s = 2f;
        var pose = Affine.FromRotationScale(Quaternion.Identity, new Vector3(s, 1f / MathF.Sqrt(s), 1f / MathF.Sqrt(s)), new Vector3(1, 2, 3));

        Aabb box = Aabb.OfMapped(ShapeDef.Sphere(r), pose);

        Assert.That(box.Max.X - 1f, Is.EqualTo(r * s).Within(1e-6f));
        Assert.That(box.Max.Y - 2f, Is.EqualTo(r / MathF.Sqrt(s)).Within(1e-6f));
        Assert.That(3f - box.Min.Z, Is.EqualTo(r / MathF.Sqrt(s)).Within(1e-6f));
    }

    [Test]
    public void SetOperations_BehaveAsOnIntervals_WhenBoxesTouchOverlapOrNest()
    {
        var a = new Aabb(Vector3.Zero, Vector3.One);
        var touching = new Aabb(new Vector3(1, 0, 0), new Vector3(2, 1, 1));
        var apart = new Aabb(new Vector3(1.01f, 0, 0), new Vector3(2, 1, 1));
        var inner = new Aabb(new Vector3(0.25f), new Vector3(0.75f));

        Assert.That(a.Overlaps(touching), Is.True);
        Assert.That(a.Overlaps(apart), Is.False);
        Assert.That(a.Contains(inner), Is.True);
        Assert.That(inner.Contains(a), Is.False);
        Aabb u = Aabb.Union(a, apart);
        Assert.That(u.Min, Is.EqualTo(Vector3.Zero));
        Assert.That(u.Max, Is.EqualTo(new Vector3(2, 1, 1)));
        Assert.That(a.Expand(0.5f).Contains(new Aabb(new Vector3(-0.5f), new Vector3(1.5f))), Is.True);
        Assert.That(a.SurfaceArea, Is.EqualTo(6f));
        Assert.That(new Aabb(Vector3.Zero, new Vector3(1, 2, 3)).Perimeter, Is.EqualTo(6f));
        Assert.That(new Aabb(Vector3.One, Vector3.Zero).IsValid, Is.False);
    }
}
