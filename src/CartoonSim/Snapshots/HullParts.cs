using System;
using System.Numerics;

namespace CartoonSim.Snapshots;

/// <summary>The arrays a <see cref="Geometry.ConvexHull"/> is made of, as read from a snapshot.</summary>
internal readonly ref struct HullParts
{
    public HullParts(ReadOnlySpan<Vector3> vertices, ReadOnlySpan<int> triangles, ReadOnlySpan<Plane> planes, ReadOnlySpan<int> adjacencyStarts, ReadOnlySpan<int> adjacency)
    {
        Vertices = vertices;
        Triangles = triangles;
        Planes = planes;
        AdjacencyStarts = adjacencyStarts;
        Adjacency = adjacency;
    }

    public ReadOnlySpan<Vector3> Vertices { get; }

    public ReadOnlySpan<int> Triangles { get; }

    public ReadOnlySpan<Plane> Planes { get; }

    /// <summary>Vertex count + 1 offsets into <see cref="Adjacency"/> (CSR).</summary>
    public ReadOnlySpan<int> AdjacencyStarts { get; }

    public ReadOnlySpan<int> Adjacency { get; }

    /// <summary>True when every index is in range and the adjacency offsets run from 0 to its length without going back.</summary>
    public bool IsConsistent()
    {
        int n = Vertices.Length;
        foreach (int t in Triangles)
        {
            if ((uint)t >= (uint)n)
            {
                return false;
            }
        }

        foreach (int a in Adjacency)
        {
            if ((uint)a >= (uint)n)
            {
                return false;
            }
        }

        if (AdjacencyStarts.Length != n + 1 || AdjacencyStarts[0] != 0 || AdjacencyStarts[n] != Adjacency.Length)
        {
            return false;
        }

        for (int v = 0; v < n; v++)
        {
            if (AdjacencyStarts[v + 1] < AdjacencyStarts[v])
            {
                return false;
            }
        }

        return true;
    }
}
