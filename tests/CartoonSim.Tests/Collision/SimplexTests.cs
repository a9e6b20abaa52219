using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using NUnit.Framework;

namespace CartoonSim.Tests.Collision;

/// <summary>
/// <see cref="Simplex.SolveCloser"/>, GJK's step without a copy of the simplex: a new vertex is kept only when it brings
/// the closest point strictly nearer the origin; otherwise the simplex is what it was before the vertex was added.
/// Hand-worked simplices of points of A - B (B at the origin, so each vertex's W is its A).
/// </summary>
[TestFixture]
public sealed class SimplexTests
{
    private static Simplex Of(params Vector3[] points)
    {
        Simplex s = default;
        foreach (Vector3 p in points)
        {
            s.Add(p, Vector3.Zero);
        }

        return s;
    }

    [Test]
    public void SolveCloser_KeepsTheSegmentAndItsWeights_WhenItsClosestPointIsNearer()
    {
        // From (1, 1, 0) (squared distance 2) to (1, -1, 0): the segment's closest point is its middle, (1, 0, 0).
        Simplex s = Of(new Vector3(1f, 1f, 0f), new Vector3(1f, -1f, 0f));
        Assert.That(s.SolveCloser(2.0, out Double3 closest, out bool inside), Is.True);
        Assert.That(inside, Is.False);
        Assert.That(closest, Is.EqualTo(new Double3(1.0, 0.0, 0.0)));
        Assert.That(s.Count, Is.EqualTo(2));
        Assert.That(s.Vertices[0].Weight, Is.EqualTo(0.5));
        Assert.That(s.Vertices[1].Weight, Is.EqualTo(0.5));
    }

    [Test]
    public void SolveCloser_DropsTheNewVertexAndKeepsTheOldWeights_WhenTheClosestPointIsNoNearer()
    {
        // From (1, 0, 0) (squared distance 1) to (2, 1, 0): the closest point stays the old vertex, no strict decrease.
        Simplex s = Of(new Vector3(1f, 0f, 0f));
        s.Vertices[0].Weight = 0.25;
        s.Add(new Vector3(2f, 1f, 0f), Vector3.Zero);
        Assert.That(s.SolveCloser(1.0, out Double3 closest, out bool inside), Is.False);
        Assert.That(inside, Is.False);
        Assert.That(closest, Is.EqualTo(new Double3(1.0, 0.0, 0.0)));
        Assert.That(s.Count, Is.EqualTo(1));
        Assert.That(s.Vertices[0].Wd, Is.EqualTo(new Double3(1.0, 0.0, 0.0)));
        Assert.That(s.Vertices[0].Weight, Is.EqualTo(0.25));
    }

    [Test]
    public void SolveCloser_KeepsTheTriangleWhole_WhenItsFaceIsNoNearer()
    {
        // A triangle in the plane z = 1 over the origin, its face's closest point (0, 0, 1); bound 0.5 (squared): no decrease.
        Simplex s = Of(new Vector3(-1f, -1f, 1f), new Vector3(1f, -1f, 1f));
        s.Vertices[0].Weight = 0.5;
        s.Vertices[1].Weight = 0.5;
        s.Add(new Vector3(0f, 2f, 1f), Vector3.Zero);
        Assert.That(s.SolveCloser(0.5, out Double3 closest, out _), Is.False);
        Assert.That((closest - new Double3(0.0, 0.0, 1.0)).Length(), Is.LessThan(1e-15));
        Assert.That(s.Count, Is.EqualTo(2));
        Assert.That(s.Vertices[1].Wd, Is.EqualTo(new Double3(1.0, -1.0, 1.0)));
        Assert.That(s.Vertices[1].Weight, Is.EqualTo(0.5));
    }

    [Test]
    public void SolveCloser_KeepsAllFourVertices_WhenTheTetrahedronHoldsTheOrigin()
    {
        Simplex s = Of(new Vector3(1f, 1f, 1f), new Vector3(1f, -1f, -1f), new Vector3(-1f, 1f, -1f), new Vector3(-1f, -1f, 1f));
        Assert.That(s.SolveCloser(3.0, out _, out bool inside), Is.False);
        Assert.That(inside, Is.True);
        Assert.That(s.Count, Is.EqualTo(4));
    }
}
