using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.MonoGame;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Engines.Tests;

/// <summary>The MonoGame meshes built from the core's shapes, checked as geometry (no graphics device needed).</summary>
public class RestShapeMeshTests
{
    private static readonly Vector3[] Octahedron = [new(0.6f, 0f, 0f), new(-0.6f, 0f, 0f), new(0f, 0.45f, 0f), new(0f, -0.45f, 0f), new(0f, 0f, 0.3f), new(0f, 0f, -0.3f)];

    public static IEnumerable<TestCaseData> Shapes()
    {
        yield return new TestCaseData(ShapeDef.Sphere(0.7f)).SetArgDisplayNames("sphere");
        yield return new TestCaseData(ShapeDef.Box(new Vector3(0.5f, 0.2f, 0.3f))).SetArgDisplayNames("box");
        yield return new TestCaseData(ShapeDef.Cylinder(0.4f, 0.9f)).SetArgDisplayNames("cylinder");
        yield return new TestCaseData(ShapeDef.Cylinder(0.4f, 0.9f, sides: 5)).SetArgDisplayNames("prism");
        yield return new TestCaseData(ShapeDef.ConvexHull(Octahedron)).SetArgDisplayNames("hull");
    }

    [TestCaseSource(nameof(Shapes))]
    public void Build_PutsEveryVertexOnTheShapesSurface_ForEachShapeKind(ShapeDef shape)
    {
        RestShapeMesh mesh = RestShapeMesh.Build(shape, segments: 24);
        foreach (var v in mesh.Vertices)
        {
            Vector3 p = v.Position.ToNumerics();
            Assert.That(SurfaceDistance(shape, p), Is.LessThan(1e-5f), $"{p} is off the surface");
        }
    }

    [TestCaseSource(nameof(Shapes))]
    public void Build_EmitsClockwiseTrianglesWithUnitOutwardNormals_SeenFromOutside(ShapeDef shape)
    {
        RestShapeMesh mesh = RestShapeMesh.Build(shape, segments: 24);
        Assert.That(mesh.TriangleCount, Is.GreaterThanOrEqualTo(4));
        for (int t = 0; t < mesh.Indices.Length; t += 3)
        {
            Vector3 a = P(mesh, t), b = P(mesh, t + 1), c = P(mesh, t + 2);
            Vector3 geometric = Vector3.Cross(b - a, c - a);
            Vector3 centroid = (a + b + c) / 3f;
            for (int k = 0; k < 3; k++)
            {
                Vector3 n = mesh.Vertices[mesh.Indices[t + k]].Normal.ToNumerics();
                Assert.That(n.Length(), Is.EqualTo(1f).Within(1e-5f), "unit normal");
                Assert.That(Vector3.Dot(n, geometric), Is.LessThan(0f), $"triangle {t / 3} is not clockwise from outside");
            }

            // Outward: the face faces away from the shape's centre (every shape here is convex around the origin).
            Assert.That(Vector3.Dot(Vector3.Normalize(-geometric), centroid), Is.GreaterThan(0f), $"triangle {t / 3} faces inward");
        }
    }

    [TestCase(3)]
    [TestCase(6)]
    [TestCase(40)]
    public void Build_EnclosesTheExactPrismVolume_ForRoundAndPolygonalCylinders(int sides)
    {
        float r = 0.4f, h = 0.9f;
        float exact = 0.5f * sides * r * r * MathF.Sin(2f * MathF.PI / sides) * 2f * h;
        Assert.That(Volume(RestShapeMesh.Build(ShapeDef.Cylinder(r, h, sides))), Is.EqualTo(exact).Within(1e-5f), "prism");
        Assert.That(Volume(RestShapeMesh.Build(ShapeDef.Cylinder(r, h), segments: sides)), Is.EqualTo(exact).Within(1e-5f), "round, tessellated with as many sides");
    }

    [Test]
    public void Build_EnclosesTheExactVolume_ForBoxesAndHulls()
    {
        Assert.That(Volume(RestShapeMesh.Build(ShapeDef.Box(new Vector3(0.5f, 0.2f, 0.3f)))), Is.EqualTo(8f * 0.5f * 0.2f * 0.3f).Within(1e-6f), "box");
        Assert.That(Volume(RestShapeMesh.Build(ShapeDef.ConvexHull(Octahedron))), Is.EqualTo(4f / 3f * 0.6f * 0.45f * 0.3f).Within(1e-6f), "octahedron");
    }

    [Test]
    public void Build_ApproachesTheSphereVolumeFromBelow_AsSegmentsGrow()
    {
        float exact = 4f / 3f * MathF.PI * 0.7f * 0.7f * 0.7f;
        float coarse = Volume(RestShapeMesh.Build(ShapeDef.Sphere(0.7f), segments: 8));
        float fine = Volume(RestShapeMesh.Build(ShapeDef.Sphere(0.7f), segments: 64));
        Assert.That(coarse, Is.LessThan(fine));
        Assert.That(fine, Is.LessThan(exact));
        Assert.That(fine, Is.GreaterThan(exact * 0.995f));
    }

    [Test]
    public void Build_PutsTheSpherePolesOnThePrincipalAxis_SoTheStretchAxisIsSymmetric()
    {
        RestShapeMesh mesh = RestShapeMesh.Build(ShapeDef.Sphere(1f), segments: 16);
        float maxX = float.MinValue;
        foreach (var v in mesh.Vertices)
        {
            maxX = MathF.Max(maxX, v.Position.X);
        }

        Assert.That(maxX, Is.EqualTo(1f).Within(1e-6f));
    }

    [TestCase(2)]
    [TestCase(129)]
    public void Build_Throws_WhenSegmentsAreOutOfRange(int segments)
    {
        var e = Assert.Throws<ArgumentOutOfRangeException>(() => RestShapeMesh.Build(ShapeDef.UnitSphere, segments));
        Assert.That(e!.ParamName, Is.EqualTo("segments"));
    }

    [Test]
    public void Build_Throws_WhenTheShapeIsTheDefaultValue()
    {
        var e = Assert.Throws<ArgumentException>(() => RestShapeMesh.Build(default));
        Assert.That(e!.ParamName, Is.EqualTo("shape"));
    }

    private static Vector3 P(RestShapeMesh mesh, int i) => mesh.Vertices[mesh.Indices[i]].Position.ToNumerics();

    /// <summary>Enclosed volume; triangles are clockwise from outside, so the divergence-theorem sum is negated.</summary>
    private static float Volume(RestShapeMesh mesh)
    {
        double sum = 0;
        for (int t = 0; t < mesh.Indices.Length; t += 3)
        {
            sum += Vector3.Dot(P(mesh, t), Vector3.Cross(P(mesh, t + 1), P(mesh, t + 2)));
        }

        return (float)(-sum / 6.0);
    }

    private static float SurfaceDistance(ShapeDef shape, Vector3 p)
    {
        switch (shape.Kind)
        {
            case ShapeKind.Sphere:
                return MathF.Abs(p.Length() - shape.Radius);
            case ShapeKind.Box:
            {
                Vector3 q = Vector3.Abs(p) - shape.HalfExtents;
                return MathF.Abs(MathF.Max(q.X, MathF.Max(q.Y, q.Z)));
            }

            case ShapeKind.Cylinder:
            {
                float radial = MathF.Sqrt((p.Y * p.Y) + (p.Z * p.Z));
                float side = MathF.Abs(radial - shape.Radius) + MathF.Max(0f, MathF.Abs(p.X) - shape.HalfLength);
                float cap = MathF.Abs(MathF.Abs(p.X) - shape.HalfLength) + MathF.Max(0f, radial - shape.Radius);
                // (A prism's vertices are its corners, on the circle, and its cap centres.)
                return MathF.Min(side, cap);
            }

            default:
            {
                float best = float.MaxValue;
                foreach (Plane plane in shape.Hull!.FacePlanes)
                {
                    best = MathF.Min(best, MathF.Abs(Vector3.Dot(plane.Normal, p) + plane.D));
                }

                return best;
            }
        }
    }
}
