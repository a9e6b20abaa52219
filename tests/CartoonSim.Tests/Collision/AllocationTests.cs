using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Collision;

[TestFixture]
public sealed class AllocationTests
{
    private struct Count : ITreeQueryCallback
    {
        public int Found;
        public bool QueryCallback(int proxyId, int userData)
        {
            ++Found;
            return true;
        }
    }

    private static long Measure(Action body)
    {
        body(); // warm-up: JIT and tiering
        body();
        long before = GC.GetAllocatedBytesForCurrentThread();
        body();
        return GC.GetAllocatedBytesForCurrentThread() - before;
    }

    [Test]
    public void GjkEpaAndPlaneDistance_AllocateNothing_WhenCalledRepeatedly()
    {
        var rng = new Random(1);
        var hull = ShapeDef.FromHull(RandomGeometry.Hull(rng, 40, 1f));
        var a = new MappedShape(hull, RandomGeometry.Deformation(rng, Vector3.Zero));
        var b = new MappedShape(ShapeDef.Box(new Vector3(0.5f)), RandomGeometry.Deformation(rng, new Vector3(3f, 0, 0)));
        var c = new MappedShape(ShapeDef.Cylinder(0.5f, 1f, 12), RandomGeometry.Deformation(rng, new Vector3(0.3f, 0, 0)));
        float sink = 0f;

        long bytes = Measure(() =>
        {
            for (int i = 0; i < 2000; ++i)
            {
                sink += Gjk.Distance(a, b).Distance;
                Simplex simplex = default;
                if (Gjk.Distance(a, c, ref simplex).Overlap) sink += Epa.Penetration(a, c, simplex).Depth;
                sink += PlaneDistance.Signed(a, new HalfSpace(Vector3.UnitY, -2f), out _);
            }
        });

        Assert.That(bytes, Is.Zero);
        Assert.That(sink, Is.GreaterThan(0f));
    }

    [Test]
    public void TreeQuery_AllocatesNothing_WhenCalledRepeatedly()
    {
        var rng = new Random(2);
        var tree = new DynamicTree();
        for (int i = 0; i < 500; ++i)
        {
            Vector3 p = RandomGeometry.InBall(rng, 50f);
            tree.CreateProxy(new Aabb(p, p + Vector3.One), i);
        }

        int found = 0;
        long bytes = Measure(() =>
        {
            for (int i = 0; i < 2000; ++i)
            {
                var count = new Count();
                var box = new Aabb(new Vector3(-10f + i % 20), new Vector3(10f + i % 20));
                tree.Query(box, ref count);
                found += count.Found;
            }
        });

        Assert.That(bytes, Is.Zero);
        Assert.That(found, Is.GreaterThan(0));
    }

    [Test]
    public void TimeOfImpact_AllocatesNothing_WhenCalledRepeatedly()
    {
        var shape = ShapeDef.FromHull(RandomGeometry.Box(new Vector3(0.2f, 0.1f, 0.1f)));
        var wall = TimeOfImpactCollider.FromShape(ShapeDef.Box(new Vector3(0.005f, 1f, 1f)), Affine.FromRotationScale(Quaternion.Identity, Vector3.One, new Vector3(5f, 0, 0)));
        var overlapping = TimeOfImpactCollider.FromShape(ShapeDef.Sphere(0.5f), Affine.Identity);
        var floor = TimeOfImpactCollider.FromPlane(new HalfSpace(Vector3.UnitY, -1f));
        int hits = 0;

        long bytes = Measure(() =>
        {
            for (int i = 0; i < 500; ++i)
            {
                var fast = new TumblingTrajectory { V0 = new Vector3(1000f, 0, 0), G = new Vector3(0, -9.81f, 0), Omega = 10f, BodyRadius = 0.25f };
                if (TimeOfImpact.Solve(shape, ref fast, wall, 0f, 1f / 60f).Hit) ++hits;
                if (TimeOfImpact.Solve(shape, ref fast, floor, 0f, 1f).Hit) ++hits;
                if (TimeOfImpact.Solve(shape, ref fast, overlapping, 0f, 1f).Hit) ++hits;
            }
        });

        Assert.That(bytes, Is.Zero);
        Assert.That(hits, Is.EqualTo(3 * 500 * 3));
    }
}
