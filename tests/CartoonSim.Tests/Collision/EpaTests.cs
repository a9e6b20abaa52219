using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Collision;

[TestFixture]
public sealed class EpaTests
{
    private static Affine At(Vector3 t) => Affine.FromRotationScale(Quaternion.Identity, Vector3.One, t);

    private static PenetrationResult Penetrate(in MappedShape a, in MappedShape b)
    {
        Simplex simplex = default;
        DistanceResult d = Gjk.Distance(a, b, ref simplex);
        Assert.That(d.Overlap, Is.True, "GJK must report the overlap first");
        return Epa.Penetration(a, b, simplex);
    }

    [Test]
    public void Penetration_IsRadiusSumMinusDistance_WhenSpheresOverlap()
    {
        var a = new MappedShape(ShapeDef.Sphere(1f), At(new Vector3(1.5f, 0.2f, -0.1f)));
        var b = new MappedShape(ShapeDef.Sphere(0.8f), At(Vector3.Zero));
        float centres = a.Pose.T.Length();

        PenetrationResult p = Penetrate(a, b);

        Assert.That(p.Depth, Is.EqualTo(1.8f - centres).Within(2e-3f)); // polytope approximation of a sphere
        Assert.That(Vector3.Distance(p.Normal, Vector3.Normalize(a.Pose.T)), Is.LessThan(0.05f));
    }

    [Test]
    public void Penetration_IsSmallestAxisOverlap_WhenAxisAlignedBoxesOverlap()
    {
        var a = new MappedShape(ShapeDef.Box(new Vector3(1f, 1f, 1f)), At(new Vector3(1.9f, 0.3f, 0.1f)));
        var b = new MappedShape(ShapeDef.Box(new Vector3(1f, 2f, 1f)), At(Vector3.Zero));

        PenetrationResult p = Penetrate(a, b);

        Assert.That(p.Converged, Is.True);
        Assert.That(p.Depth, Is.EqualTo(0.1f).Within(1e-5f));
        Assert.That(Vector3.Distance(p.Normal, Vector3.UnitX), Is.LessThan(1e-4f));
        Assert.That(Vector3.Distance(p.PointB, p.PointA + p.Depth * p.Normal), Is.LessThan(1e-4f));
    }

    [Test]
    public void Penetration_MatchesSatDepthAndSeparates_OnRandomOverlappingHulls()
    {
        var rng = new Random(31);
        int tested = 0;
        for (int trial = 0; trial < 400 && tested < 200; ++trial)
        {
            ConvexHull ha = RandomGeometry.Hull(rng, 6 + rng.Next(20), 0.5f + rng.NextSingle());
            ConvexHull hb = RandomGeometry.Hull(rng, 6 + rng.Next(20), 0.5f + rng.NextSingle());
            Affine pa = RandomGeometry.Deformation(rng, RandomGeometry.InBall(rng, 1f));
            Affine pb = RandomGeometry.Deformation(rng, RandomGeometry.InBall(rng, 1f));
            var wa = new WorldPolytope(ha, pa);
            var wb = new WorldPolytope(hb, pb);
            if (ReferenceGeometry.Separated(wa, wb)) continue;
            var a = new MappedShape(ShapeDef.FromHull(ha), pa);
            var b = new MappedShape(ShapeDef.FromHull(hb), pb);
            Simplex simplex = default;
            DistanceResult d = Gjk.Distance(a, b, ref simplex);
            Assert.That(d.Overlap, Is.True, $"trial {trial}");
            ++tested;

            PenetrationResult p = Epa.Penetration(a, b, simplex);
            double exact = ReferenceGeometry.PenetrationDepth(wa, wb);
            Assert.That(p.Converged, Is.True, $"trial {trial}");
            Assert.That(p.Depth, Is.EqualTo(exact).Within(1e-4 * (1 + exact)), $"trial {trial}");
            Assert.That(p.Normal.Length(), Is.EqualTo(1f).Within(1e-4f));

            // Moving A by depth (plus a hair) along the normal separates; by a bit less it still overlaps.
            var moved = a;
            moved.Pose.T += p.Normal * (p.Depth + 1e-3f);
            Assert.That(ReferenceGeometry.Separated(new WorldPolytope(ha, moved.Pose), wb), Is.True, $"trial {trial}");
            DistanceResult after = Gjk.Distance(moved, b);
            Assert.That(after.Distance, Is.EqualTo(1e-3f).Within(2e-4f), $"trial {trial}");
        }

        Assert.That(tested, Is.GreaterThanOrEqualTo(150));
    }

    [Test]
    public void Penetration_IsNearZero_WhenShapesJustTouch()
    {
        var a = new MappedShape(ShapeDef.Box(Vector3.One), At(new Vector3(2f, 0.5f, 0.25f)));
        var b = new MappedShape(ShapeDef.Box(Vector3.One), At(Vector3.Zero));

        PenetrationResult p = Penetrate(a, b);

        Assert.That(p.Depth, Is.LessThan(1e-5f));
        Assert.That(float.IsFinite(p.Normal.X) && float.IsFinite(p.Normal.Y) && float.IsFinite(p.Normal.Z), Is.True);
    }
}
