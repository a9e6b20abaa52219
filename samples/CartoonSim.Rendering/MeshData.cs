using System;
using System.Collections.Generic;
using System.Numerics;

namespace CartoonSim.Rendering;

/// <summary>
/// CPU-side triangle mesh: per-vertex position and shading normal, counter-clockwise triangles (seen from
/// outside), plus a smooth "outline normal" per vertex (the average normal of all vertices sharing that
/// position) used to extrude the outline hull without gaps at hard edges.
/// </summary>
public sealed class MeshData
{
    public MeshData(Vector3[] positions, Vector3[] normals, uint[] indices)
    {
        ArgumentNullException.ThrowIfNull(positions);
        ArgumentNullException.ThrowIfNull(normals);
        ArgumentNullException.ThrowIfNull(indices);
        if (positions.Length != normals.Length)
        {
            throw new ArgumentException("positions and normals must have the same length");
        }

        if (indices.Length % 3 != 0)
        {
            throw new ArgumentException("index count must be a multiple of 3", nameof(indices));
        }

        foreach (uint i in indices)
        {
            if (i >= positions.Length)
            {
                throw new ArgumentException($"index {i} out of range (vertex count {positions.Length})", nameof(indices));
            }
        }

        Positions = positions;
        Normals = normals;
        Indices = indices;
        OutlineNormals = ComputeOutlineNormals(positions, normals);
    }

    public Vector3[] Positions { get; }

    public Vector3[] Normals { get; }

    public Vector3[] OutlineNormals { get; }

    public uint[] Indices { get; }

    public int VertexCount => Positions.Length;

    public int TriangleCount => Indices.Length / 3;

    /// <summary>Axis-aligned bounds of the positions.</summary>
    public (Vector3 Min, Vector3 Max) Bounds()
    {
        Vector3 min = new(float.PositiveInfinity), max = new(float.NegativeInfinity);
        foreach (Vector3 p in Positions)
        {
            min = Vector3.Min(min, p);
            max = Vector3.Max(max, p);
        }

        return (min, max);
    }

    private static Vector3[] ComputeOutlineNormals(Vector3[] positions, Vector3[] normals)
    {
        // Weld by quantised position and average the (unit) normals of coincident vertices.
        float scale = 0f;
        foreach (Vector3 p in positions)
        {
            scale = MathF.Max(scale, MathF.Max(MathF.Abs(p.X), MathF.Max(MathF.Abs(p.Y), MathF.Abs(p.Z))));
        }

        float q = scale > 0f ? 1e5f / scale : 1f;
        Dictionary<(long, long, long), Vector3> sums = new();
        (long, long, long) Key(Vector3 p) => ((long)MathF.Round(p.X * q), (long)MathF.Round(p.Y * q), (long)MathF.Round(p.Z * q));
        for (int i = 0; i < positions.Length; i++)
        {
            var k = Key(positions[i]);
            sums[k] = (sums.TryGetValue(k, out Vector3 s) ? s : Vector3.Zero) + SafeNormalize(normals[i]);
        }

        Vector3[] result = new Vector3[positions.Length];
        for (int i = 0; i < positions.Length; i++)
        {
            Vector3 s = sums[Key(positions[i])];
            result[i] = s.LengthSquared() > 1e-12f ? Vector3.Normalize(s) : SafeNormalize(normals[i]);
        }

        return result;
    }

    internal static Vector3 SafeNormalize(Vector3 v)
    {
        float l = v.Length();
        return l > 1e-20f ? v / l : Vector3.Zero;
    }
}
