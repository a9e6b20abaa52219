using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Rendering;
using NUnit.Framework;

namespace CartoonSim.Rendering.Tests;

public sealed class MeshFactoryTests
{
    private static readonly Vector3[] s_tetra = [new(1, 0, 0), new(-0.5f, 0.8f, 0), new(-0.5f, -0.4f, 0.7f), new(-0.5f, -0.4f, -0.7f)];

    public static IEnumerable<TestCaseData> ClosedMeshes()
    {
        yield return new TestCaseData(MeshFactory.UvSphere(1.5f), 4.0 / 3.0 * Math.PI * 1.5 * 1.5 * 1.5, 0.01).SetName("UvSphere");
        yield return new TestCaseData(MeshFactory.IcoSphere(0.7f, 3), 4.0 / 3.0 * Math.PI * 0.343, 0.01).SetName("IcoSphere");
        yield return new TestCaseData(MeshFactory.Box(new Vector3(1, 2, 3)), 48.0, 1e-5).SetName("Box");
        yield return new TestCaseData(MeshFactory.Cylinder(0.5f, 2f, 64), Math.PI * 0.25 * 4, 0.01).SetName("CylinderSmooth");
        yield return new TestCaseData(MeshFactory.Cylinder(1f, 1f, 4, smooth: false), 2.0 * 2.0, 1e-5).SetName("SquarePrism"); // square of diagonal 2 -> area 2, length 2
        yield return new TestCaseData(MeshFactory.ConvexHull(s_tetra, new[] { 0, 1, 2, 0, 2, 3, 0, 3, 1, 1, 3, 2 }), TetraVolume(), 1e-4).SetName("HullTetraCcw");
        yield return new TestCaseData(MeshFactory.ConvexHull(s_tetra, new[] { 0, 2, 1, 0, 3, 2, 0, 1, 3, 1, 2, 3 }), TetraVolume(), 1e-4).SetName("HullTetraFlippedInput");
    }

    [TestCaseSource(nameof(ClosedMeshes))]
    public void ClosedMeshIsOutwardCcwWithMatchingNormalsAndVolume(MeshData m, double expectedVolume, double relTol)
    {
        double volume = 0;
        for (int t = 0; t < m.TriangleCount; t++)
        {
            Vector3 a = m.Positions[m.Indices[3 * t]], b = m.Positions[m.Indices[(3 * t) + 1]], c = m.Positions[m.Indices[(3 * t) + 2]];
            Vector3 face = Vector3.Cross(b - a, c - a);
            Assert.That(face.Length(), Is.GreaterThan(1e-9f), $"degenerate triangle {t}");
            Vector3 fn = Vector3.Normalize(face);
            Assert.That(Vector3.Dot(fn, (a + b + c) / 3f), Is.GreaterThan(0f), $"triangle {t} faces inward (centred convex mesh)");
            for (int k = 0; k < 3; k++)
            {
                Vector3 vn = m.Normals[m.Indices[(3 * t) + k]];
                Assert.That(Vector3.Dot(vn, fn), Is.GreaterThan(0.3f), $"vertex normal disagrees with CCW face normal, triangle {t}");
                Assert.That(vn.Length(), Is.EqualTo(1f).Within(1e-4f));
            }

            volume += Vector3.Dot(a, Vector3.Cross(b, c)) / 6.0;
        }

        Assert.That(volume, Is.EqualTo(expectedVolume).Within(relTol * expectedVolume), "signed volume (closed, outward)");
        foreach (Vector3 on in m.OutlineNormals)
        {
            Assert.That(on.Length(), Is.EqualTo(1f).Within(1e-4f));
        }
    }

    [Test]
    public void CylinderAxisIsLocalX()
    {
        (Vector3 min, Vector3 max) = MeshFactory.Cylinder(0.5f, 2f, 32).Bounds();
        Assert.That(min.X, Is.EqualTo(-2f).Within(1e-5f));
        Assert.That(max.X, Is.EqualTo(2f).Within(1e-5f));
        Assert.That(max.Y, Is.EqualTo(0.5f).Within(1e-5f));
        Assert.That(max.Z, Is.EqualTo(0.5f).Within(1e-3f));
        Assert.That(min.Y, Is.EqualTo(-0.5f).Within(1e-5f));
    }

    [Test]
    public void SphereVerticesLieOnRadiusAndBoxOnHalfExtents()
    {
        foreach (Vector3 p in MeshFactory.UvSphere(2f).Positions)
        {
            Assert.That(p.Length(), Is.EqualTo(2f).Within(1e-4f));
        }

        foreach (Vector3 p in MeshFactory.IcoSphere(2f, 2).Positions)
        {
            Assert.That(p.Length(), Is.EqualTo(2f).Within(1e-4f));
        }

        (Vector3 min, Vector3 max) = MeshFactory.Box(new Vector3(1, 2, 3)).Bounds();
        Assert.That(max, Is.EqualTo(new Vector3(1, 2, 3)));
        Assert.That(min, Is.EqualTo(new Vector3(-1, -2, -3)));
    }

    [Test]
    public void BoxOutlineNormalsAreWeldedCornerDiagonals()
    {
        MeshData box = MeshFactory.Box(new Vector3(1, 1, 1));
        for (int i = 0; i < box.VertexCount; i++)
        {
            Vector3 expected = Vector3.Normalize(box.Positions[i]); // corner -> (±1,±1,±1)/sqrt3
            Assert.That(Vector3.Dot(box.OutlineNormals[i], expected), Is.GreaterThan(0.9999f));
        }
    }

    [Test]
    public void GroundAndWallQuadsFaceTheirNormal()
    {
        MeshData ground = MeshFactory.GroundPlane(5f, 0.5f);
        AssertQuadFaces(ground, Vector3.UnitY);
        Assert.That(ground.Bounds().Min.Y, Is.EqualTo(0.5f));
        MeshData wall = MeshFactory.Wall(new Vector3(0, 2, -5), Vector3.UnitZ, 4f, 2f);
        AssertQuadFaces(wall, Vector3.UnitZ);
        (Vector3 min, Vector3 max) = wall.Bounds();
        Assert.That(min.Y, Is.EqualTo(0f).Within(1e-5f));
        Assert.That(max.Y, Is.EqualTo(4f).Within(1e-5f));
        Assert.That(max.X - min.X, Is.EqualTo(8f).Within(1e-5f));
    }

    [Test]
    public void InvalidArgumentsThrow()
    {
        Assert.Throws<ArgumentOutOfRangeException>(() => MeshFactory.UvSphere(0f));
        Assert.Throws<ArgumentOutOfRangeException>(() => MeshFactory.Cylinder(1f, 1f, 2));
        Assert.Throws<ArgumentException>(() => MeshFactory.ConvexHull(s_tetra, new[] { 0, 1, 2 }));
        Assert.Throws<ArgumentException>(() => new MeshData([Vector3.Zero], [Vector3.UnitX], [0u, 0u, 1u]));
    }

    private static void AssertQuadFaces(MeshData m, Vector3 n)
    {
        Assert.That(m.TriangleCount, Is.EqualTo(2));
        for (int t = 0; t < 2; t++)
        {
            Vector3 a = m.Positions[m.Indices[3 * t]], b = m.Positions[m.Indices[(3 * t) + 1]], c = m.Positions[m.Indices[(3 * t) + 2]];
            Assert.That(Vector3.Dot(Vector3.Normalize(Vector3.Cross(b - a, c - a)), n), Is.GreaterThan(0.9999f));
        }
    }

    private static double TetraVolume()
    {
        Vector3 a = s_tetra[0], b = s_tetra[1], c = s_tetra[2], d = s_tetra[3];
        return Math.Abs(Vector3.Dot(b - a, Vector3.Cross(c - a, d - a))) / 6.0;
    }
}
