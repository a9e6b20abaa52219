using System;
using System.Collections.Generic;
using System.Numerics;

namespace CartoonSim.Rendering;

/// <summary>
/// Builds <see cref="MeshData"/> in a body's LOCAL frame. Convention shared with the simulation core:
/// the principal (stretch) axis is local X, so cylinders run along X. All triangles are counter-clockwise
/// seen from outside; normals point outward. World is Y-up (ground plane y = 0, normal +Y).
/// </summary>
public static class MeshFactory
{
    /// <summary>UV sphere of radius <paramref name="radius"/>, poles on ±Y, smooth normals.</summary>
    public static MeshData UvSphere(float radius, int segments = 48, int rings = 24)
    {
        Positive(radius, nameof(radius));
        if (segments < 3 || rings < 2)
        {
            throw new ArgumentOutOfRangeException(nameof(segments), "need segments >= 3 and rings >= 2");
        }

        List<Vector3> pos = new();
        List<Vector3> nrm = new();
        List<uint> idx = new();
        for (int r = 0; r <= rings; r++)
        {
            float theta = MathF.PI * r / rings; // 0 at +Y
            float y = MathF.Cos(theta), s = MathF.Sin(theta);
            for (int k = 0; k <= segments; k++)
            {
                float phi = 2f * MathF.PI * k / segments;
                Vector3 n = new(s * MathF.Cos(phi), y, -s * MathF.Sin(phi));
                nrm.Add(n);
                pos.Add(n * radius);
            }
        }

        int row = segments + 1;
        for (int r = 0; r < rings; r++)
        {
            for (int k = 0; k < segments; k++)
            {
                uint a = (uint)((r * row) + k), b = (uint)(((r + 1) * row) + k), c = b + 1, d = a + 1;
                if (r != 0)
                {
                    idx.Add(a); idx.Add(b); idx.Add(d);
                }

                if (r != rings - 1)
                {
                    idx.Add(d); idx.Add(b); idx.Add(c);
                }
            }
        }

        return new MeshData(pos.ToArray(), nrm.ToArray(), idx.ToArray());
    }

    /// <summary>Icosphere: an icosahedron subdivided <paramref name="subdivisions"/> times, smooth normals.</summary>
    public static MeshData IcoSphere(float radius, int subdivisions = 3)
    {
        Positive(radius, nameof(radius));
        if (subdivisions is < 0 or > 7)
        {
            throw new ArgumentOutOfRangeException(nameof(subdivisions), "0..7");
        }

        float t = (1f + MathF.Sqrt(5f)) / 2f;
        List<Vector3> v = new()
        {
            new(-1, t, 0), new(1, t, 0), new(-1, -t, 0), new(1, -t, 0),
            new(0, -1, t), new(0, 1, t), new(0, -1, -t), new(0, 1, -t),
            new(t, 0, -1), new(t, 0, 1), new(-t, 0, -1), new(-t, 0, 1),
        };
        for (int i = 0; i < v.Count; i++)
        {
            v[i] = Vector3.Normalize(v[i]);
        }

        List<(int, int, int)> faces = new()
        {
            (0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11),
            (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
            (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9),
            (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1),
        };
        for (int s = 0; s < subdivisions; s++)
        {
            Dictionary<(int, int), int> mid = new();
            int Mid(int a, int b)
            {
                var key = a < b ? (a, b) : (b, a);
                if (!mid.TryGetValue(key, out int m))
                {
                    m = v.Count;
                    v.Add(Vector3.Normalize((v[a] + v[b]) * 0.5f));
                    mid[key] = m;
                }

                return m;
            }

            List<(int, int, int)> next = new(faces.Count * 4);
            foreach ((int a, int b, int c) in faces)
            {
                int ab = Mid(a, b), bc = Mid(b, c), ca = Mid(c, a);
                next.Add((a, ab, ca));
                next.Add((b, bc, ab));
                next.Add((c, ca, bc));
                next.Add((ab, bc, ca));
            }

            faces = next;
        }

        Vector3[] pos = new Vector3[v.Count];
        Vector3[] nrm = new Vector3[v.Count];
        for (int i = 0; i < v.Count; i++)
        {
            nrm[i] = v[i];
            pos[i] = v[i] * radius;
        }

        uint[] idx = new uint[faces.Count * 3];
        for (int i = 0; i < faces.Count; i++)
        {
            idx[3 * i] = (uint)faces[i].Item1;
            idx[(3 * i) + 1] = (uint)faces[i].Item2;
            idx[(3 * i) + 2] = (uint)faces[i].Item3;
        }

        return new MeshData(pos, nrm, idx);
    }

    /// <summary>Axis-aligned box centred at the origin with the given half extents, flat faces.</summary>
    public static MeshData Box(Vector3 halfExtents)
    {
        Positive(halfExtents.X, nameof(halfExtents));
        Positive(halfExtents.Y, nameof(halfExtents));
        Positive(halfExtents.Z, nameof(halfExtents));
        Builder b = new();
        Vector3 h = halfExtents;
        ReadOnlySpan<Vector3> axes = [Vector3.UnitX, Vector3.UnitY, Vector3.UnitZ];
        for (int a = 0; a < 3; a++)
        {
            for (int sign = -1; sign <= 1; sign += 2)
            {
                Vector3 n = axes[a] * sign;
                Vector3 u = axes[(a + 1) % 3], w = axes[(a + 2) % 3];
                Vector3 c = n * Component(h, a);
                Vector3 du = u * Component(h, (a + 1) % 3), dw = w * Component(h, (a + 2) % 3);
                b.Quad(c - du - dw, c + du - dw, c + du + dw, c - du + dw, n);
            }
        }

        return b.Build();
    }

    /// <summary>
    /// Cylinder whose axis is LOCAL X, from x = -halfLength to +halfLength, with flat end caps.
    /// smooth = true: analytic smooth side normals (a round cylinder tessellated with <paramref name="segments"/>);
    /// smooth = false: an n-sided prism with flat sides.
    /// </summary>
    public static MeshData Cylinder(float radius, float halfLength, int segments = 32, bool smooth = true)
    {
        Positive(radius, nameof(radius));
        Positive(halfLength, nameof(halfLength));
        if (segments < 3)
        {
            throw new ArgumentOutOfRangeException(nameof(segments), "need at least 3 segments");
        }

        Builder b = new();
        Vector3 Ring(float ang) => new(0f, MathF.Cos(ang), MathF.Sin(ang));
        for (int k = 0; k < segments; k++)
        {
            float a0 = 2f * MathF.PI * k / segments, a1 = 2f * MathF.PI * (k + 1) / segments;
            Vector3 r0 = Ring(a0), r1 = Ring(a1);
            Vector3 p00 = new Vector3(-halfLength, 0, 0) + (r0 * radius), p01 = new Vector3(halfLength, 0, 0) + (r0 * radius);
            Vector3 p10 = new Vector3(-halfLength, 0, 0) + (r1 * radius), p11 = new Vector3(halfLength, 0, 0) + (r1 * radius);
            if (smooth)
            {
                b.Tri(p00, r0, p10, r1, p11, r1);
                b.Tri(p00, r0, p11, r1, p01, r0);
            }
            else
            {
                Vector3 n = Vector3.Normalize(r0 + r1);
                b.Quad(p00, p10, p11, p01, n);
            }

            // Caps (fans around the axis).
            Vector3 cPlus = new(halfLength, 0, 0), cMinus = new(-halfLength, 0, 0);
            b.Tri(cPlus, Vector3.UnitX, p01, Vector3.UnitX, p11, Vector3.UnitX);
            b.Tri(cMinus, -Vector3.UnitX, p10, -Vector3.UnitX, p00, -Vector3.UnitX);
        }

        return b.Build();
    }

    /// <summary>
    /// Flat-shaded convex polyhedron from hull vertices and triangle indices (any winding: each face is
    /// oriented so its normal points away from the vertex centroid).
    /// </summary>
    public static MeshData ConvexHull(IReadOnlyList<Vector3> vertices, IReadOnlyList<int> triangles)
    {
        ArgumentNullException.ThrowIfNull(vertices);
        ArgumentNullException.ThrowIfNull(triangles);
        if (vertices.Count < 4 || triangles.Count < 12 || triangles.Count % 3 != 0)
        {
            throw new ArgumentException("a hull needs >= 4 vertices and >= 4 triangles (index count a multiple of 3)");
        }

        Vector3 centroid = Vector3.Zero;
        foreach (Vector3 p in vertices)
        {
            centroid += p;
        }

        centroid /= vertices.Count;
        Builder b = new();
        for (int i = 0; i < triangles.Count; i += 3)
        {
            Vector3 p0 = vertices[triangles[i]], p1 = vertices[triangles[i + 1]], p2 = vertices[triangles[i + 2]];
            Vector3 n = Vector3.Cross(p1 - p0, p2 - p0);
            if (n.LengthSquared() < 1e-24f)
            {
                continue; // degenerate
            }

            n = Vector3.Normalize(n);
            if (Vector3.Dot(n, ((p0 + p1 + p2) / 3f) - centroid) < 0f)
            {
                (p1, p2) = (p2, p1);
                n = -n;
            }

            b.Tri(p0, n, p1, n, p2, n);
        }

        return b.Build();
    }

    /// <summary>Overload taking unsigned indices.</summary>
    public static MeshData ConvexHull(IReadOnlyList<Vector3> vertices, IReadOnlyList<uint> triangles)
    {
        ArgumentNullException.ThrowIfNull(triangles);
        int[] t = new int[triangles.Count];
        for (int i = 0; i < t.Length; i++)
        {
            t[i] = checked((int)triangles[i]);
        }

        return ConvexHull(vertices, t);
    }

    /// <summary>Square ground quad in the XZ plane at height <paramref name="y"/>, facing +Y.</summary>
    public static MeshData GroundPlane(float halfSize, float y = 0f) =>
        Quad(new Vector3(0, y, 0), Vector3.UnitY, -Vector3.UnitZ, halfSize, halfSize);

    /// <summary>
    /// Wall quad centred at <paramref name="center"/>, facing <paramref name="inwardNormal"/> (towards the
    /// scene), vertical (its "up" is +Y unless the normal is vertical).
    /// </summary>
    public static MeshData Wall(Vector3 center, Vector3 inwardNormal, float halfWidth, float halfHeight)
    {
        Vector3 n = Vector3.Normalize(inwardNormal);
        Vector3 up = MathF.Abs(n.Y) > 0.99f ? -Vector3.UnitZ : Vector3.UnitY;
        return Quad(center, n, up, halfWidth, halfHeight);
    }

    /// <summary>Single two-triangle quad with the given centre, facing normal, in-plane up direction and half sizes.</summary>
    public static MeshData Quad(Vector3 center, Vector3 normal, Vector3 up, float halfWidth, float halfHeight)
    {
        Positive(halfWidth, nameof(halfWidth));
        Positive(halfHeight, nameof(halfHeight));
        Vector3 n = Vector3.Normalize(normal);
        Vector3 v = Vector3.Normalize(up - (Vector3.Dot(up, n) * n));
        Vector3 u = Vector3.Cross(v, n); // right-handed: u x v = n
        Vector3 du = u * halfWidth, dv = v * halfHeight;
        Builder b = new();
        b.Quad(center - du - dv, center + du - dv, center + du + dv, center - du + dv, n);
        return b.Build();
    }

    private static float Component(Vector3 v, int i) => i == 0 ? v.X : i == 1 ? v.Y : v.Z;

    private static void Positive(float x, string name)
    {
        if (!(x > 0f) || float.IsInfinity(x))
        {
            throw new ArgumentOutOfRangeException(name, x, "must be positive and finite");
        }
    }

    private sealed class Builder
    {
        private readonly List<Vector3> _p = new();
        private readonly List<Vector3> _n = new();
        private readonly List<uint> _i = new();

        public void Tri(Vector3 a, Vector3 na, Vector3 b, Vector3 nb, Vector3 c, Vector3 nc)
        {
            uint s = (uint)_p.Count;
            _p.Add(a); _n.Add(na);
            _p.Add(b); _n.Add(nb);
            _p.Add(c); _n.Add(nc);
            _i.Add(s); _i.Add(s + 1); _i.Add(s + 2);
        }

        /// <summary>Quad a,b,c,d counter-clockwise seen from the side <paramref name="n"/> points to.</summary>
        public void Quad(Vector3 a, Vector3 b, Vector3 c, Vector3 d, Vector3 n)
        {
            // Fix the winding if the caller's order disagrees with n.
            if (Vector3.Dot(Vector3.Cross(b - a, c - a), n) < 0f)
            {
                (b, d) = (d, b);
            }

            uint s = (uint)_p.Count;
            _p.Add(a); _p.Add(b); _p.Add(c); _p.Add(d);
            _n.Add(n); _n.Add(n); _n.Add(n); _n.Add(n);
            _i.Add(s); _i.Add(s + 1); _i.Add(s + 2);
            _i.Add(s); _i.Add(s + 2); _i.Add(s + 3);
        }

        public MeshData Build() => new(_p.ToArray(), _n.ToArray(), _i.ToArray());
    }
}
