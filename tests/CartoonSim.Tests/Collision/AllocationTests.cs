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
    public void GjkAndEpa_AllocateNothing_WhenCalledRepeatedly()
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
}
