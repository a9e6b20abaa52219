using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Tests.Collision;
using NUnit.Framework;

namespace CartoonSim.Tests.Geometry;

[TestFixture]
public sealed class ConvexHullTests
{
    private static Vector3[] CubeWithInterior(Random rng, int interior)
    {
        var points = new List<Vector3>();
        for (int i = 0; i < 8; ++i)
        {
            points.Add(new Vector3((i & 1) != 0 ? 1 : -1, (i & 2) != 0 ? 1 : -1, (i & 4) != 0 ? 1 : -1));
        }

        for (int i = 0; i < interior; ++i)
        {
            points.Add(new Vector3(rng.NextSingle() * 1.8f - 0.9f, rng.NextSingle() * 1.8f - 0.9f, rng.NextSingle() * 1.8f - 0.9f));
        }

        // Points on faces and edges must not become vertices either.
        points.Add(new Vector3(1, 0.3f, -0.2f));
        points.Add(new Vector3(0.5f, 1, 1));
        return points.OrderBy(_ => rng.Next()).ToArray();
    }

    [Test]
    public void Build_KeepsOnlyCorners_WhenCubeHasInteriorAndFacePoints()
    {
        var hull = ConvexHull.Build(CubeWithInterior(new Random(1), 50));

        Assert.That(hull.Vertices.Length, Is.EqualTo(8));
        Assert.That(hull.TriangleIndices.Length, Is.EqualTo(36));
        foreach (Vector3 v in hull.Vertices)
        {
            Assert.That(MathF.Abs(v.X) == 1f && MathF.Abs(v.Y) == 1f && MathF.Abs(v.Z) == 1f, Is.True, $"{v} is not a corner");
        }
    }

    [Test]
    public void Build_MergesCoplanarTrianglesIntoSixUnitPlanes_WhenInputIsCube()
    {
        var hull = ConvexHull.Build(CubeWithInterior(new Random(2), 10));
        Plane[] planes = hull.FacePlanes.ToArray();

        Assert.That(planes, Has.Length.EqualTo(6));
        var expected = new[] { Vector3.UnitX, -Vector3.UnitX, Vector3.UnitY, -Vector3.UnitY, Vector3.UnitZ, -Vector3.UnitZ };
        foreach (Vector3 n in expected)
        {
            Assert.That(planes.Count(p => Vector3.Distance(p.Normal, n) < 1e-6f && MathF.Abs(p.D + 1f) < 1e-6f), Is.EqualTo(1), $"plane {n}·x = 1");
        }
    }

    [Test]
    public void TriangleIndices_AreCounterClockwiseFromOutside_WhenHullIsRandom()
    {
        var rng = new Random(3);
        for (int trial = 0; trial < 50; ++trial)
        {
            var hull = RandomGeometry.Hull(rng, 40, 1f);
            ReadOnlySpan<Vector3> v = hull.Vertices;
            ReadOnlySpan<int> t = hull.TriangleIndices;
            Vector3 centroid = hull.Centroid;
            for (int i = 0; i < t.Length; i += 3)
            {
                Vector3 n = Vector3.Cross(v[t[i + 1]] - v[t[i]], v[t[i + 2]] - v[t[i]]);
                Assert.That(Vector3.Dot(n, v[t[i]] - centroid), Is.GreaterThan(0f), $"trial {trial} triangle {i / 3}");
            }
        }
    }

    [Test]
    public void Build_ContainsEveryInputPointAndUsesOnlyInputPoints_WhenCloudIsRandom()
    {
        var rng = new Random(4);
        for (int trial = 0; trial < 200; ++trial)
        {
            int count = 4 + rng.Next(200);
            float scale = MathF.Pow(10f, rng.NextSingle() * 4f - 2f);
            var offset = RandomGeometry.InBall(rng, 3f * scale);
            var points = new Vector3[count];
            for (int i = 0; i < count; ++i)
            {
                // Mix of ball, flat-ish and box-like clouds.
                Vector3 p = RandomGeometry.InBall(rng, scale);
                if (trial % 3 == 1) p.Z *= 0.05f;
                if (trial % 3 == 2) p = new Vector3(MathF.Round(p.X * 3f / scale), MathF.Round(p.Y * 3f / scale), MathF.Round(p.Z * 3f / scale)) * scale;
                points[i] = p + offset;
            }

            if (trial % 3 == 2 && points.Distinct().Count() < 8)
            {
                continue; // a grid draw can collapse; the rejection tests cover that
            }

            ConvexHull hull;
            try
            {
                hull = ConvexHull.Build(points);
            }
            catch (ArgumentException) when (trial % 3 == 2)
            {
                continue; // a coarse grid draw can be flat
            }

            var input = new HashSet<Vector3>(points);
            foreach (Vector3 v in hull.Vertices)
            {
                Assert.That(input.Contains(v), Is.True, $"trial {trial}: {v} is not an input point");
            }

            float size = 0f;
            foreach (Vector3 p in points) size = MathF.Max(size, Vector3.Distance(p, points[0]));
            foreach (Plane plane in hull.FacePlanes)
            {
                Assert.That(plane.Normal.Length(), Is.EqualTo(1f).Within(1e-5f));
                foreach (Vector3 p in points)
                {
                    Assert.That(Vector3.Dot(plane.Normal, p) + plane.D, Is.LessThanOrEqualTo(1e-4f * size), $"trial {trial}");
                }
            }

            // Every triangle lies on one of the face planes.
            ReadOnlySpan<int> t = hull.TriangleIndices;
            Plane[] planes = hull.FacePlanes.ToArray();
            for (int i = 0; i < t.Length; i += 3)
            {
                Vector3 a = hull.Vertices[t[i]], b = hull.Vertices[t[i + 1]], c = hull.Vertices[t[i + 2]];
                bool onPlane = planes.Any(pl =>
                    MathF.Abs(Vector3.Dot(pl.Normal, a) + pl.D) <= 1e-4f * size &&
                    MathF.Abs(Vector3.Dot(pl.Normal, b) + pl.D) <= 1e-4f * size &&
                    MathF.Abs(Vector3.Dot(pl.Normal, c) + pl.D) <= 1e-4f * size);
                Assert.That(onPlane, Is.True, $"trial {trial}: triangle {i / 3} on no face plane");
            }
        }
    }

    [Test]
    public void Build_IsClosedTwoManifold_WhenCloudIsRandom()
    {
        var rng = new Random(5);
        for (int trial = 0; trial < 50; ++trial)
        {
            var hull = RandomGeometry.Hull(rng, 100, 1f);
            var directed = new HashSet<(int, int)>();
            ReadOnlySpan<int> t = hull.TriangleIndices;
            for (int i = 0; i < t.Length; i += 3)
            {
                for (int k = 0; k < 3; ++k)
                {
                    Assert.That(directed.Add((t[i + k], t[i + (k + 1) % 3])), Is.True, "directed edge used twice");
                }
            }

            foreach ((int u, int v) in directed)
            {
                Assert.That(directed.Contains((v, u)), Is.True, "edge without twin");
            }

            // Euler: V - E + F = 2 for a triangulated sphere.
            Assert.That(hull.Vertices.Length - directed.Count / 2 + t.Length / 3, Is.EqualTo(2));
        }
    }

    [Test]
    public void BoundingRadius_IsLargestVertexNorm_WhenHullIsOffsetFromOrigin()
    {
        var points = new[] { new Vector3(1, 0, 0), new Vector3(3, 0, 0), new Vector3(1, 2, 0), new Vector3(1, 0, 2) };
        var hull = ConvexHull.Build(points);

        Assert.That(hull.BoundingRadius, Is.EqualTo(3f));
    }

    [Test]
    public void Support_MatchesBruteForce_WhenHullHasManyVertices()
    {
        var rng = new Random(6);
        var points = new Vector3[500];
        for (int i = 0; i < points.Length; ++i) points[i] = RandomGeometry.UnitVector(rng) * (0.9f + 0.1f * rng.NextSingle());
        var hull = ConvexHull.Build(points);
        Assert.That(hull.Vertices.Length, Is.GreaterThan(32), "hill climbing path not exercised");

        for (int trial = 0; trial < 2000; ++trial)
        {
            Vector3 d = trial < 6 ? new[] { Vector3.UnitX, -Vector3.UnitX, Vector3.UnitY, -Vector3.UnitY, Vector3.UnitZ, -Vector3.UnitZ }[trial] : RandomGeometry.InBall(rng, 3f);
            float best = float.MinValue;
            foreach (Vector3 v in hull.Vertices) best = MathF.Max(best, Vector3.Dot(v, d));
            Assert.That(Vector3.Dot(hull.Support(d), d), Is.EqualTo(best).Within(1e-6f * d.Length()));
        }

        Assert.That(hull.Vertices.ToArray(), Does.Contain(hull.Support(Vector3.Zero)));
    }

    private static IEnumerable<TestCaseData> RejectedClouds()
    {
        yield return new TestCaseData((object)new[] { Vector3.Zero, Vector3.UnitX, Vector3.UnitY }).SetName("Build_Throws_WhenThreePoints");
        yield return new TestCaseData((object)new[] { Vector3.Zero, Vector3.UnitX, Vector3.UnitY, new Vector3(0, 0, float.NaN) }).SetName("Build_Throws_WhenCoordinateIsNaN");
        yield return new TestCaseData((object)new[] { Vector3.Zero, Vector3.UnitX, Vector3.UnitY, new Vector3(0, float.PositiveInfinity, 1) }).SetName("Build_Throws_WhenCoordinateIsInfinite");
        var grid = new List<Vector3>();
        for (int i = 0; i < 5; ++i) for (int j = 0; j < 5; ++j) grid.Add(new Vector3(i, j, 2f));
        yield return new TestCaseData((object)grid.ToArray()).SetName("Build_Throws_WhenSquareGridIsCoplanar");
        var tilted = grid.Select(p => Vector3.Transform(p, Quaternion.CreateFromYawPitchRoll(0.3f, 0.7f, 0.1f))).ToList();
        tilted.Add(tilted[7] + new Vector3(0, 0, 1e-6f)); // far under the 1e-5 relative thickness threshold
        yield return new TestCaseData((object)tilted.ToArray()).SetName("Build_Throws_WhenTiltedGridIsNearlyCoplanar");
        yield return new TestCaseData((object)Enumerable.Range(0, 10).Select(i => new Vector3(i, 2 * i, -i)).ToArray()).SetName("Build_Throws_WhenPointsAreColinear");
        yield return new TestCaseData((object)Enumerable.Repeat(new Vector3(1, 2, 3), 6).ToArray()).SetName("Build_Throws_WhenPointsAreDuplicatesOnly");
    }

    [TestCaseSource(nameof(RejectedClouds))]
    public void Build_ThrowsArgumentExceptionNamingPoints(Vector3[] points)
    {
        var ex = Assert.Throws<ArgumentException>(() => ConvexHull.Build(points));
        Assert.That(ex!.ParamName, Is.EqualTo("points"));
        Assert.That(ex.Message, Does.Contain("point"));
    }

    [Test]
    public void Build_Accepts_WhenCloudIsThinButAboveThreshold()
    {
        var points = new[] { Vector3.Zero, Vector3.UnitX, Vector3.UnitY, new Vector3(1, 1, 0), new Vector3(0.5f, 0.5f, 1e-3f) };

        var hull = ConvexHull.Build(points);

        Assert.That(hull.Vertices.Length, Is.EqualTo(5));
    }
}
