using System;
using System.Numerics;

namespace CartoonSim.Geometry;

/// <summary>An immutable convex polytope computed from a point cloud (scaffold: the collision work replaces the body).</summary>
public sealed class ConvexHull
{
    private ConvexHull() { }

    /// <summary>Computes the convex hull of <paramref name="points"/>.</summary>
    public static ConvexHull Build(ReadOnlySpan<Vector3> points) => throw new NotImplementedException();
}
