using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using CartoonSim.Tests.Collision;
using NUnit.Framework;

namespace CartoonSim.Tests.Geometry;

[TestFixture]
public sealed class ShapeSupportTests
{
    private static readonly Vector3[] AxisDirections =
    {
        Vector3.UnitX, -Vector3.UnitX, Vector3.UnitY, -Vector3.UnitY, Vector3.UnitZ, -Vector3.UnitZ,
        new(1, 1, 0), new(0, -1, 1), new(1, 0, -1),
    };

    private static IEnumerable<Vector3> Directions(int seed)
    {
        foreach (Vector3 d in AxisDirections) yield return d;
        var rng = new Random(seed);
        for (int i = 0; i < 500; ++i) yield return RandomGeometry.InBall(rng, 4f);
    }

    private static float Max(IReadOnlyList<Vector3> points, Vector3 d)
    {
        float best = float.MinValue;
        foreach (Vector3 p in points) best = MathF.Max(best, Vector3.Dot(p, d));
        return best;
    }

    private static List<Vector3> BoxCorners(Vector3 h)
    {
        var list = new List<Vector3>();
        for (int i = 0; i < 8; ++i) list.Add(new Vector3((i & 1) != 0 ? h.X : -h.X, (i & 2) != 0 ? h.Y : -h.Y, (i & 4) != 0 ? h.Z : -h.Z));
        return list;
    }

    private static List<Vector3> PrismVertices(float r, float hl, int n)
    {
        var list = new List<Vector3>();
        for (int k = 0; k < n; ++k)
        {
            double a = 2 * Math.PI * k / n;
            list.Add(new Vector3(hl, r * (float)Math.Cos(a), r * (float)Math.Sin(a)));
            list.Add(new Vector3(-hl, r * (float)Math.Cos(a), r * (float)Math.Sin(a)));
        }

        return list;
    }

    private static List<Vector3> CylinderRims(float r, float hl, int samples)
    {
        var list = new List<Vector3>();
        for (int k = 0; k < samples; ++k)
        {
            double a = 2 * Math.PI * k / samples;
            list.Add(new Vector3(hl, r * (float)Math.Cos(a), r * (float)Math.Sin(a)));
            list.Add(new Vector3(-hl, r * (float)Math.Cos(a), r * (float)Math.Sin(a)));
        }

        return list;
    }

    [Test]
    public void Box_MatchesCornerBruteForce_ForAxisAndRandomDirections()
    {
        var shape = ShapeDef.Box(new Vector3(0.5f, 1.5f, 0.25f));
        var corners = BoxCorners(shape.HalfExtents);
        foreach (Vector3 d in Directions(1))
        {
            Vector3 p = ShapeSupport.Support(shape, d);
            Assert.That(Vector3.Dot(p, d), Is.EqualTo(Max(corners, d)).Within(1e-6f), $"d = {d}");
            Assert.That(corners, Does.Contain(p));
        }
    }

    [Test]
    public void Prism_MatchesVertexBruteForce_ForAxisAndRandomDirections([Values(3, 4, 5, 8, 17, 256)] int sides)
    {
        var shape = ShapeDef.Cylinder(0.7f, 1.2f, sides);
        var vertices = PrismVertices(shape.Radius, shape.HalfLength, sides);
        foreach (Vector3 d in Directions(sides))
        {
            Vector3 p = ShapeSupport.Support(shape, d);
            Assert.That(Vector3.Dot(p, d), Is.EqualTo(Max(vertices, d)).Within(2e-6f * d.Length()), $"d = {d}");
            Assert.That(MathF.Abs(p.X), Is.EqualTo(shape.HalfLength));
            Assert.That(MathF.Sqrt(p.Y * p.Y + p.Z * p.Z), Is.EqualTo(shape.Radius).Within(1e-6f));
        }
    }

    [Test]
    public void Cylinder_IsOnShapeAndDominatesDenseRimSamples_ForAxisAndRandomDirections()
    {
        var shape = ShapeDef.Cylinder(0.4f, 0.9f);
        var rims = CylinderRims(shape.Radius, shape.HalfLength, 7200);
        foreach (Vector3 d in Directions(2))
        {
            Vector3 p = ShapeSupport.Support(shape, d);
            float sampled = Max(rims, d);
            float value = Vector3.Dot(p, d);
            // Sampled points are in the shape, so the support value is >= them; dense sampling bounds the gap.
            Assert.That(value, Is.GreaterThanOrEqualTo(sampled - 1e-6f * d.Length()), $"d = {d}");
            Assert.That(value, Is.LessThanOrEqualTo(sampled + shape.Radius * 1e-6f * d.Length() + 1e-6f), $"d = {d}");
            Assert.That(MathF.Abs(p.X), Is.EqualTo(shape.HalfLength));
            Assert.That(MathF.Sqrt(p.Y * p.Y + p.Z * p.Z), Is.LessThanOrEqualTo(shape.Radius * (1f + 1e-6f)));
        }
    }

    [Test]
    public void Sphere_IsOnSurfaceAndMatchesRadiusTimesLength_ForAxisAndRandomDirections()
    {
        var shape = ShapeDef.Sphere(0.3f);
        foreach (Vector3 d in Directions(3))
        {
            Vector3 p = ShapeSupport.Support(shape, d);
            Assert.That(p.Length(), Is.EqualTo(0.3f).Within(1e-6f));
            Assert.That(Vector3.Dot(p, d), Is.EqualTo(0.3f * d.Length()).Within(1e-6f * d.Length()));
        }
    }

    [Test]
    public void Hull_MatchesVertexBruteForce_ForAxisAndRandomDirections()
    {
        var rng = new Random(4);
        var shape = ShapeDef.FromHull(RandomGeometry.Hull(rng, 30, 1f));
        var vertices = new List<Vector3>(shape.Hull!.Vertices.ToArray());
        foreach (Vector3 d in Directions(4))
        {
            Vector3 p = ShapeSupport.Support(shape, d);
            Assert.That(Vector3.Dot(p, d), Is.EqualTo(Max(vertices, d)).Within(1e-6f * d.Length()));
            Assert.That(vertices, Does.Contain(p));
        }
    }

    private static IEnumerable<TestCaseData> AllKinds()
    {
        yield return new TestCaseData(ShapeDef.Sphere(0.5f)).SetArgDisplayNames("sphere");
        yield return new TestCaseData(ShapeDef.Box(new Vector3(1, 2, 3))).SetArgDisplayNames("box");
        yield return new TestCaseData(ShapeDef.Cylinder(0.5f, 1f)).SetArgDisplayNames("cylinder");
        yield return new TestCaseData(ShapeDef.Cylinder(0.5f, 1f, 6)).SetArgDisplayNames("prism");
        yield return new TestCaseData(ShapeDef.FromHull(RandomGeometry.Box(new Vector3(1, 0.5f, 0.25f)))).SetArgDisplayNames("hull");
    }

    [TestCaseSource(nameof(AllKinds))]
    public void Support_ReturnsFinitePointInsideBoundingRadius_WhenDirectionIsZeroOrTiny(ShapeDef shape)
    {
        foreach (Vector3 d in new[] { Vector3.Zero, new Vector3(1e-30f, 0, 0), new Vector3(0, -1e-25f, 1e-25f), -Vector3.Zero })
        {
            Vector3 p = ShapeSupport.Support(shape, d);
            Assert.That(float.IsFinite(p.X) && float.IsFinite(p.Y) && float.IsFinite(p.Z), Is.True, $"d = {d}");
            Assert.That(p.Length(), Is.LessThanOrEqualTo(ShapeSupport.BoundingRadius(shape) * (1f + 1e-6f)));
        }
    }

    [TestCaseSource(nameof(AllKinds))]
    public void BoundingRadius_BoundsEverySupportPoint(ShapeDef shape)
    {
        var rng = new Random(5);
        float radius = ShapeSupport.BoundingRadius(shape);
        float largest = 0f;
        for (int i = 0; i < 2000; ++i)
        {
            largest = MathF.Max(largest, ShapeSupport.Support(shape, RandomGeometry.UnitVector(rng)).Length());
        }

        Assert.That(largest, Is.LessThanOrEqualTo(radius * (1f + 1e-6f)));
        Assert.That(largest, Is.GreaterThan(0.97f * radius), "bound is not tight");
    }

    [TestCaseSource(nameof(AllKinds))]
    public void PrincipalExtent_EqualsSupportWidthAlongLocalX(ShapeDef shape)
    {
        float width = ShapeSupport.Support(shape, Vector3.UnitX).X - ShapeSupport.Support(shape, -Vector3.UnitX).X;

        Assert.That(ShapeSupport.PrincipalExtent(shape), Is.EqualTo(width).Within(1e-6f));
    }

    [Test]
    public void PrincipalExtent_MatchesPaperLength_ForEachKind()
    {
        Assert.That(ShapeSupport.PrincipalExtent(ShapeDef.Sphere(0.5f)), Is.EqualTo(1f));
        Assert.That(ShapeSupport.PrincipalExtent(ShapeDef.Box(new Vector3(0.2f, 1, 1))), Is.EqualTo(0.4f));
        Assert.That(ShapeSupport.PrincipalExtent(ShapeDef.Cylinder(3f, 0.75f, 5)), Is.EqualTo(1.5f));
        var hull = ConvexHull.Build(new[] { new Vector3(-1, 0, 0), new Vector3(2, 0, 0), new Vector3(0, 1, 0), new Vector3(0, 0, 1) });
        Assert.That(ShapeSupport.PrincipalExtent(ShapeDef.FromHull(hull)), Is.EqualTo(3f));
    }
    [TestCase(1e-7f)]
    [TestCase(-1e-7f)]
    public void SupportPatch_GivesTheCapEdgesMiddle_WhenAPrismsEdgeFacesTheDirectionWithinRoundOff(float noise)
    {
        // A triangular prism (r = 1, half length 0.5) has cap vertices at (y, z) = (1, 0), (-0.5, +0.866), (-0.5, -0.866):
        // seen along (1, -1, noise) its lowest feature is the +x cap's edge y = -0.5, and the noise picks either end
        // (z = +-0.866). The patch is the edge's middle, (0.5, -0.5, 0), whichever the noise (steady soak world 7J9v9IUaEY_2).
        Vector3 p = ShapeSupport.SupportPatch(ShapeDef.Cylinder(1f, 0.5f, 3), new Vector3(1f, -1f, noise));
        Assert.That(Vector3.Distance(p, new Vector3(0.5f, -0.5f, 0f)), Is.LessThan(1e-6f), p.ToString());
    }

    [Test]
    public void SupportPatch_GivesTheSideFacesCentre_WhenAPrismsSideFacesTheDirectionWithinRoundOff()
    {
        // Across the axis as well (x within round-off of 0): the side face y = -0.5 seen head-on; its centre.
        Vector3 p = ShapeSupport.SupportPatch(ShapeDef.Cylinder(1f, 0.5f, 3), new Vector3(1e-8f, -1f, 1e-7f));
        Assert.That(Vector3.Distance(p, new Vector3(0f, -0.5f, 0f)), Is.LessThan(1e-6f), p.ToString());
    }

    [Test]
    public void SupportPatch_IsTheSupportPoint_WhenTheShapeIsASphere()
    {
        // A sphere has no face or edge to take the middle of: (3, 0, 4) x 0.5 / 5 = (0.3, 0, 0.4) to the bit, and a zero
        // or vanishing direction (squared length under 1e-30) gives the point on local x, as the support does.
        var shape = ShapeDef.Sphere(0.5f);
        Assert.That(ShapeSupport.SupportPatch(shape, new Vector3(3f, 0f, 4f)), Is.EqualTo(new Vector3(3f, 0f, 4f) * (0.5f / 5f)));
        Assert.That(ShapeSupport.SupportPatch(shape, Vector3.Zero), Is.EqualTo(new Vector3(0.5f, 0f, 0f)));
        Assert.That(ShapeSupport.SupportPatch(shape, new Vector3(0f, -1e-16f, 0f)), Is.EqualTo(new Vector3(0.5f, 0f, 0f)));
        foreach (Vector3 d in Directions(7))
        {
            Vector3 p = ShapeSupport.SupportPatch(shape, d);
            Assert.That(p, Is.EqualTo(ShapeSupport.Support(shape, d)), $"d = {d}");
            Assert.That(p.Length(), Is.EqualTo(0.5f).Within(1e-6f), $"d = {d}");
        }
    }

    [Test]
    public void SupportPatch_GivesTheVertex_WhenAPrismsEdgeIsClearlyTiltedFromTheDirection()
    {
        // (1, -1, 0.1): the vertex (-0.5, +0.866) leads the other end of the edge by 0.173 along it, far above round-off.
        Vector3 p = ShapeSupport.SupportPatch(ShapeDef.Cylinder(1f, 0.5f, 3), new Vector3(1f, -1f, 0.1f));
        Assert.That(Vector3.Distance(p, new Vector3(0.5f, -0.5f, 0.8660254f)), Is.LessThan(1e-6f), p.ToString());
    }
}
