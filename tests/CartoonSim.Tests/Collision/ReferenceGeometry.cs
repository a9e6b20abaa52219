using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Geometry;

namespace CartoonSim.Tests.Collision;

/// <summary>A double-precision vector for the brute-force oracles.</summary>
internal readonly record struct D3(double X, double Y, double Z)
{
    public static D3 From(Vector3 v) => new(v.X, v.Y, v.Z);
    public static D3 operator +(D3 a, D3 b) => new(a.X + b.X, a.Y + b.Y, a.Z + b.Z);
    public static D3 operator -(D3 a, D3 b) => new(a.X - b.X, a.Y - b.Y, a.Z - b.Z);
    public static D3 operator *(D3 a, double s) => new(a.X * s, a.Y * s, a.Z * s);
    public static D3 operator *(double s, D3 a) => a * s;
    public static double Dot(D3 a, D3 b) => a.X * b.X + a.Y * b.Y + a.Z * b.Z;
    public static D3 Cross(D3 a, D3 b) => new(a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X);
    public double Length => Math.Sqrt(Dot(this, this));
    public Vector3 ToVector3() => new((float)X, (float)Y, (float)Z);
}

/// <summary>A polytope in world space: transformed hull vertices plus the hull's triangles (exact under affine maps).</summary>
internal sealed class WorldPolytope
{
    public WorldPolytope(ConvexHull hull, in Affine pose)
    {
        var v = new D3[hull.Vertices.Length];
        for (int i = 0; i < v.Length; ++i)
        {
            // Same float arithmetic as the GJK support path, so both see bit-identical vertices.
            v[i] = D3.From(pose.Transform(hull.Vertices[i]));
        }

        Vertices = v;
        Triangles = hull.TriangleIndices.ToArray();
        var edges = new HashSet<(int, int)>();
        for (int t = 0; t < Triangles.Length; t += 3)
        {
            for (int k = 0; k < 3; ++k)
            {
                int a = Triangles[t + k], b = Triangles[t + (k + 1) % 3];
                edges.Add(a < b ? (a, b) : (b, a));
            }
        }

        Edges = new List<(int, int)>(edges).ToArray();
    }

    public D3[] Vertices { get; }
    public int[] Triangles { get; }
    public (int A, int B)[] Edges { get; }

    public D3 TriangleNormal(int t)
    {
        D3 a = Vertices[Triangles[t]], b = Vertices[Triangles[t + 1]], c = Vertices[Triangles[t + 2]];
        D3 n = D3.Cross(b - a, c - a);
        return n * (1.0 / n.Length);
    }
}

/// <summary>Brute-force oracles in double precision.</summary>
internal static class ReferenceGeometry
{
    /// <summary>Exact distance between two polytopes: 0 when SAT finds no separating axis, else the min over vertex-face and edge-edge pairs.</summary>
    public static double Distance(WorldPolytope a, WorldPolytope b, out D3 pointA, out D3 pointB)
    {
        pointA = default;
        pointB = default;
        if (!Separated(a, b))
        {
            return 0.0;
        }

        double best = double.MaxValue;
        foreach (D3 p in a.Vertices)
        {
            for (int t = 0; t < b.Triangles.Length; t += 3)
            {
                D3 q = ClosestOnTriangle(p, b.Vertices[b.Triangles[t]], b.Vertices[b.Triangles[t + 1]], b.Vertices[b.Triangles[t + 2]]);
                double d = (p - q).Length;
                if (d < best)
                {
                    best = d;
                    pointA = p;
                    pointB = q;
                }
            }
        }

        foreach (D3 p in b.Vertices)
        {
            for (int t = 0; t < a.Triangles.Length; t += 3)
            {
                D3 q = ClosestOnTriangle(p, a.Vertices[a.Triangles[t]], a.Vertices[a.Triangles[t + 1]], a.Vertices[a.Triangles[t + 2]]);
                double d = (p - q).Length;
                if (d < best)
                {
                    best = d;
                    pointA = q;
                    pointB = p;
                }
            }
        }

        foreach ((int a0, int a1) in a.Edges)
        {
            foreach ((int b0, int b1) in b.Edges)
            {
                SegmentSegment(a.Vertices[a0], a.Vertices[a1], b.Vertices[b0], b.Vertices[b1], out D3 p, out D3 q);
                double d = (p - q).Length;
                if (d < best)
                {
                    best = d;
                    pointA = p;
                    pointB = q;
                }
            }
        }

        return best;
    }

    /// <summary>Separating axis test over face normals and edge-edge cross products.</summary>
    public static bool Separated(WorldPolytope a, WorldPolytope b)
    {
        for (int t = 0; t < a.Triangles.Length; t += 3)
        {
            if (SeparatesAlong(a, b, a.TriangleNormal(t))) return true;
        }

        for (int t = 0; t < b.Triangles.Length; t += 3)
        {
            if (SeparatesAlong(a, b, b.TriangleNormal(t))) return true;
        }

        foreach ((int a0, int a1) in a.Edges)
        {
            D3 ea = a.Vertices[a1] - a.Vertices[a0];
            foreach ((int b0, int b1) in b.Edges)
            {
                D3 axis = D3.Cross(ea, b.Vertices[b1] - b.Vertices[b0]);
                double l = axis.Length;
                if (l > 1e-12 && SeparatesAlong(a, b, axis * (1.0 / l))) return true;
            }
        }

        return false;
    }

    /// <summary>Exact penetration depth of overlapping polytopes: the smallest overlap over all SAT candidate axes.</summary>
    public static double PenetrationDepth(WorldPolytope a, WorldPolytope b)
    {
        double best = double.MaxValue;
        for (int t = 0; t < a.Triangles.Length; t += 3) best = Math.Min(best, OverlapAlong(a, b, a.TriangleNormal(t)));
        for (int t = 0; t < b.Triangles.Length; t += 3) best = Math.Min(best, OverlapAlong(a, b, b.TriangleNormal(t)));
        foreach ((int a0, int a1) in a.Edges)
        {
            D3 ea = a.Vertices[a1] - a.Vertices[a0];
            foreach ((int b0, int b1) in b.Edges)
            {
                D3 axis = D3.Cross(ea, b.Vertices[b1] - b.Vertices[b0]);
                double l = axis.Length;
                if (l > 1e-9 * ea.Length) best = Math.Min(best, OverlapAlong(a, b, axis * (1.0 / l)));
            }
        }

        return best;
    }

    private static double OverlapAlong(WorldPolytope a, WorldPolytope b, D3 axis)
    {
        double minA = double.MaxValue, maxA = double.MinValue, minB = double.MaxValue, maxB = double.MinValue;
        foreach (D3 v in a.Vertices) { double d = D3.Dot(v, axis); minA = Math.Min(minA, d); maxA = Math.Max(maxA, d); }
        foreach (D3 v in b.Vertices) { double d = D3.Dot(v, axis); minB = Math.Min(minB, d); maxB = Math.Max(maxB, d); }
        return Math.Min(maxA - minB, maxB - minA);
    }

    private static bool SeparatesAlong(WorldPolytope a, WorldPolytope b, D3 axis)
    {
        double minA = double.MaxValue, maxA = double.MinValue, minB = double.MaxValue, maxB = double.MinValue;
        foreach (D3 v in a.Vertices)
        {
            double d = D3.Dot(v, axis);
            minA = Math.Min(minA, d);
            maxA = Math.Max(maxA, d);
        }

        foreach (D3 v in b.Vertices)
        {
            double d = D3.Dot(v, axis);
            minB = Math.Min(minB, d);
            maxB = Math.Max(maxB, d);
        }

        return maxA < minB || maxB < minA;
    }

    /// <summary>Closest point of triangle abc to p (Ericson 5.1.5), double precision.</summary>
    public static D3 ClosestOnTriangle(D3 p, D3 a, D3 b, D3 c)
    {
        D3 ab = b - a, ac = c - a, ap = p - a;
        double d1 = D3.Dot(ab, ap), d2 = D3.Dot(ac, ap);
        if (d1 <= 0 && d2 <= 0) return a;
        D3 bp = p - b;
        double d3 = D3.Dot(ab, bp), d4 = D3.Dot(ac, bp);
        if (d3 >= 0 && d4 <= d3) return b;
        double vc = d1 * d4 - d3 * d2;
        if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
        D3 cp = p - c;
        double d5 = D3.Dot(ab, cp), d6 = D3.Dot(ac, cp);
        if (d6 >= 0 && d5 <= d6) return c;
        double vb = d5 * d2 - d1 * d6;
        if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
        double va = d3 * d6 - d5 * d4;
        if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
        // Face region: project onto the plane (accurate even for near-degenerate barycentrics).
        D3 n = D3.Cross(ab, ac);
        return p - n * (D3.Dot(n, ap) / D3.Dot(n, n));
    }

    /// <summary>Closest points of segments p1q1 and p2q2 (Ericson 5.1.9), double precision.</summary>
    public static void SegmentSegment(D3 p1, D3 q1, D3 p2, D3 q2, out D3 c1, out D3 c2)
    {
        D3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
        double a = D3.Dot(d1, d1), e = D3.Dot(d2, d2), f = D3.Dot(d2, r);
        double s, t;
        double c = D3.Dot(d1, r);
        double b = D3.Dot(d1, d2);
        double denom = a * e - b * b;
        s = denom > 1e-300 ? Math.Clamp((b * f - c * e) / denom, 0, 1) : 0;
        t = (b * s + f) / e;
        if (t < 0)
        {
            t = 0;
            s = Math.Clamp(-c / a, 0, 1);
        }
        else if (t > 1)
        {
            t = 1;
            s = Math.Clamp((b - c) / a, 0, 1);
        }

        c1 = p1 + d1 * s;
        c2 = p2 + d2 * t;
    }

    /// <summary>Distance from p to an oriented box (centre c, unit axes u0..u2, half extents h).</summary>
    public static double PointBoxDistance(D3 p, D3 c, D3 u0, D3 u1, D3 u2, D3 h)
    {
        D3 r = p - c;
        double dx = Math.Max(0, Math.Abs(D3.Dot(r, u0)) - h.X);
        double dy = Math.Max(0, Math.Abs(D3.Dot(r, u1)) - h.Y);
        double dz = Math.Max(0, Math.Abs(D3.Dot(r, u2)) - h.Z);
        return Math.Sqrt(dx * dx + dy * dy + dz * dz);
    }
}

/// <summary>Seeded random geometry for the tests.</summary>
internal static class RandomGeometry
{
    public static Vector3 InBall(Random rng, float radius)
    {
        while (true)
        {
            var v = new Vector3(rng.NextSingle() * 2f - 1f, rng.NextSingle() * 2f - 1f, rng.NextSingle() * 2f - 1f);
            if (v.LengthSquared() <= 1f) return v * radius;
        }
    }

    public static Vector3 UnitVector(Random rng)
    {
        while (true)
        {
            Vector3 v = InBall(rng, 1f);
            float l = v.Length();
            if (l > 0.1f) return v / l;
        }
    }

    public static Quaternion Rotation(Random rng)
    {
        while (true)
        {
            var q = new Quaternion(rng.NextSingle() * 2f - 1f, rng.NextSingle() * 2f - 1f, rng.NextSingle() * 2f - 1f, rng.NextSingle() * 2f - 1f);
            float l = q.Length();
            if (l > 0.1f && l <= 1f) return Quaternion.Normalize(q);
        }
    }

    /// <summary>Rotation times diag(s, 1/√s, 1/√s) with s in [0.2, 2.5], plus a translation.</summary>
    public static Affine Deformation(Random rng, Vector3 translation)
    {
        float s = 0.2f + 2.3f * rng.NextSingle();
        float q = 1f / MathF.Sqrt(s);
        return Affine.FromRotationScale(Rotation(rng), new Vector3(s, q, q), translation);
    }

    public static ConvexHull Hull(Random rng, int count, float radius)
    {
        var points = new Vector3[count];
        for (int i = 0; i < count; ++i) points[i] = InBall(rng, radius);
        return ConvexHull.Build(points);
    }

    public static ConvexHull Box(Vector3 h)
    {
        var points = new Vector3[8];
        for (int i = 0; i < 8; ++i)
        {
            points[i] = new Vector3((i & 1) != 0 ? h.X : -h.X, (i & 2) != 0 ? h.Y : -h.Y, (i & 4) != 0 ? h.Z : -h.Z);
        }

        return ConvexHull.Build(points);
    }
}
