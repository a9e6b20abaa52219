using System;
using System.Numerics;
using System.Runtime.InteropServices;
using CartoonSim.Snapshots;

namespace CartoonSim.Geometry;

/// <summary>What a snapshot needs of a hull: its private arrays out, and a hull rebuilt from them bit for bit.</summary>
public sealed partial class ConvexHull
{
    /// <summary>Offsets of each vertex's neighbours in <see cref="Adjacency"/> (vertex count + 1).</summary>
    internal ReadOnlySpan<int> AdjacencyStarts => _adjacencyStart;

    /// <summary>Vertex neighbours (CSR).</summary>
    internal ReadOnlySpan<int> Adjacency => _adjacency;

    /// <summary>A hull made of exactly <paramref name="parts"/> (copied); its derived values are computed as at build.</summary>
    internal static ConvexHull FromParts(in HullParts parts) =>
        new(parts.Vertices.ToArray(), parts.Triangles.ToArray(), parts.Planes.ToArray(), parts.AdjacencyStarts.ToArray(), parts.Adjacency.ToArray());

    /// <summary>True when this hull's arrays are bitwise equal to <paramref name="parts"/>.</summary>
    internal bool HasParts(in HullParts parts) =>
        MemoryMarshal.AsBytes(_vertices.AsSpan()).SequenceEqual(MemoryMarshal.AsBytes(parts.Vertices)) &&
        _triangles.AsSpan().SequenceEqual(parts.Triangles) &&
        MemoryMarshal.AsBytes(_planes.AsSpan()).SequenceEqual(MemoryMarshal.AsBytes(parts.Planes)) &&
        _adjacencyStart.AsSpan().SequenceEqual(parts.AdjacencyStarts) &&
        _adjacency.AsSpan().SequenceEqual(parts.Adjacency);
}
