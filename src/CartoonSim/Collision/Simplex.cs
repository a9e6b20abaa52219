using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using CartoonSim.Geometry;

namespace CartoonSim.Collision;

/// <summary>A vertex of the Minkowski difference A - B, remembering the support points it came from.</summary>
internal struct SimplexVertex
{
    /// <summary>Support point on A.</summary>
    public Vector3 A;
    /// <summary>Support point on B.</summary>
    public Vector3 B;
    /// <summary>A - B, rounded to float.</summary>
    public Vector3 W;
    /// <summary>A - B computed exactly in double from the float support points.</summary>
    public Double3 Wd;
    /// <summary>Barycentric weight of this vertex in the closest point (sums to 1 over the simplex).</summary>
    public double Weight;
}

/// <summary>Fixed storage for up to four simplex vertices.</summary>
[InlineArray(4)]
internal struct SimplexVertices
{
    private SimplexVertex _element;
}

/// <summary>
/// The GJK simplex: 1 to 4 affinely independent vertices of A - B. After <see cref="Solve"/> it is the smallest
/// sub-simplex whose convex hull holds the point closest to the origin, with weights giving that point.
/// </summary>
internal struct Simplex
{
    /// <summary>Vertex storage; the first <see cref="Count"/> entries are live.</summary>
    public SimplexVertices Vertices;
    /// <summary>Number of live vertices (0..4).</summary>
    public int Count;

    // Relative threshold under which a triangle's squared area or a tetrahedron's volume counts as degenerate.
    private const double DegenerateArea = 1e-14;
    private const double DegenerateVolume = 1e-10;

    /// <summary>Adds a vertex; the caller guarantees Count &lt; 4.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public void Add(Vector3 a, Vector3 b)
    {
        ref SimplexVertex v = ref Vertices[Count++];
        v.A = a;
        v.B = b;
        v.W = a - b;
        v.Wd = new Double3(a) - new Double3(b);
        v.Weight = 1;
    }

    /// <summary>Weighted sum of the support points on A and B (the current closest points).</summary>
    public readonly void Witness(out Vector3 pointA, out Vector3 pointB)
    {
        Double3 a = default, b = default;
        for (int i = 0; i < Count; ++i)
        {
            a += Vertices[i].Weight * new Double3(Vertices[i].A);
            b += Vertices[i].Weight * new Double3(Vertices[i].B);
        }

        pointA = a.ToVector3();
        pointB = b.ToVector3();
    }

    /// <summary>Largest |W| of the live vertices: the length scale for relative tolerances.</summary>
    public readonly float Scale()
    {
        float s = 0f;
        for (int i = 0; i < Count; ++i)
        {
            s = MathF.Max(s, Vertices[i].W.LengthSquared());
        }

        return MathF.Sqrt(s);
    }

    /// <summary>
    /// Finds the point of the simplex closest to the origin, drops the vertices not needed to express it and sets
    /// the weights. Returns that point; sets <paramref name="containsOrigin"/> when a full tetrahedron holds the origin.
    /// </summary>
    public Double3 Solve(out bool containsOrigin)
    {
        if (Count == 1)
        {
            containsOrigin = false;
            Vertices[0].Weight = 1;
            return Vertices[0].Wd;
        }

        Region r = ClosestRegion(out containsOrigin);
        if (containsOrigin)
        {
            return default;
        }

        Reduce(r);
        return r.Closest;
    }

    /// <summary>
    /// As <see cref="Solve"/> for a simplex whose last vertex was just added, kept only when its closest point lies
    /// strictly nearer the origin than sqrt(<paramref name="bound"/>) (<paramref name="closest"/>, true). Otherwise false:
    /// the last vertex is dropped again and the rest are as they were before it was added (GJK's "no strict decrease"),
    /// or, with <paramref name="containsOrigin"/>, a full tetrahedron holds the origin and is kept whole. Saves GJK a copy
    /// of the simplex per iteration, for the same results.
    /// </summary>
    public bool SolveCloser(double bound, out Double3 closest, out bool containsOrigin)
    {
        if (Count == 1)
        {
            containsOrigin = false;
            closest = Vertices[0].Wd;
            if (closest.LengthSquared() >= bound)
            {
                Count = 0;
                return false;
            }

            Vertices[0].Weight = 1;
            return true;
        }

        Region r = ClosestRegion(out containsOrigin);
        if (containsOrigin)
        {
            closest = default;
            return false;
        }

        closest = r.Closest;
        if (closest.LengthSquared() >= bound)
        {
            // (Region finding reads the vertices only: those before the last are untouched.)
            Count--;
            return false;
        }

        Reduce(r);
        return true;
    }

    /// <summary>A sub-simplex (up to 3 vertex indices) with weights and the closest point it gives.</summary>
    private struct Region
    {
        public int Count;
        public int I0, I1, I2;
        public double W0, W1, W2;
        public Double3 Closest;

        public static Region Vertex(int i, Double3 w) => new() { Count = 1, I0 = i, W0 = 1f, Closest = w };
    }

    /// <summary>The sub-simplex of a segment, triangle or tetrahedron (Count 2 to 4) holding its point closest to the origin.</summary>
    // Inlined: Solve and SolveCloser call it once per GJK iteration, the hot path of every time-of-impact search.
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private readonly Region ClosestRegion(out bool containsOrigin)
    {
        containsOrigin = false;
        switch (Count)
        {
            case 2:
                return Segment(0, 1);
            case 3:
                return Triangle(0, 1, 2);
            default:
                return Tetrahedron(out containsOrigin);
        }
    }

    private void Reduce(in Region r)
    {
        SimplexVertex v0 = Vertices[r.I0], v1 = Vertices[r.I1], v2 = Vertices[r.I2];
        v0.Weight = r.W0;
        v1.Weight = r.W1;
        v2.Weight = r.W2;
        Vertices[0] = v0;
        if (r.Count > 1)
        {
            Vertices[1] = v1;
        }

        if (r.Count > 2)
        {
            Vertices[2] = v2;
        }

        Count = r.Count;
    }

    private readonly Region Segment(int i, int j)
    {
        Double3 a = Vertices[i].Wd, b = Vertices[j].Wd;
        Double3 e = b - a;
        double t = -Double3.Dot(a, e);
        if (t <= 0)
        {
            return Region.Vertex(i, a);
        }

        double ee = Double3.Dot(e, e);
        if (t >= ee)
        {
            return Region.Vertex(j, b);
        }

        t /= ee;
        return new Region { Count = 2, I0 = i, I1 = j, W0 = 1 - t, W1 = t, Closest = a + t * e };
    }

    // Closest point of triangle (i, j, k) to the origin by Voronoi regions (Ericson, Real-Time Collision Detection 5.1.5).
    private readonly Region Triangle(int i, int j, int k)
    {
        Double3 a = Vertices[i].Wd, b = Vertices[j].Wd, c = Vertices[k].Wd;
        Double3 ab = b - a, ac = c - a;
        Double3 n = Double3.Cross(ab, ac);
        double nn = n.LengthSquared();
        if (nn <= DegenerateArea * ab.LengthSquared() * ac.LengthSquared())
        {
            // Sliver: its hull is covered by its edges, so the best edge is exact.
            return BestOf(Segment(i, j), Segment(j, k), Segment(i, k));
        }

        double d1 = -Double3.Dot(ab, a), d2 = -Double3.Dot(ac, a);
        if (d1 <= 0 && d2 <= 0)
        {
            return Region.Vertex(i, a);
        }

        double d3 = -Double3.Dot(ab, b), d4 = -Double3.Dot(ac, b);
        if (d3 >= 0 && d4 <= d3)
        {
            return Region.Vertex(j, b);
        }

        double vc = d1 * d4 - d3 * d2;
        if (vc <= 0 && d1 >= 0 && d3 <= 0)
        {
            double t = d1 / (d1 - d3);
            return new Region { Count = 2, I0 = i, I1 = j, W0 = 1 - t, W1 = t, Closest = a + t * ab };
        }

        double d5 = -Double3.Dot(ab, c), d6 = -Double3.Dot(ac, c);
        if (d6 >= 0 && d5 <= d6)
        {
            return Region.Vertex(k, c);
        }

        double vb = d5 * d2 - d1 * d6;
        if (vb <= 0 && d2 >= 0 && d6 <= 0)
        {
            double t = d2 / (d2 - d6);
            return new Region { Count = 2, I0 = i, I1 = k, W0 = 1 - t, W1 = t, Closest = a + t * ac };
        }

        double va = d3 * d6 - d5 * d4;
        if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
        {
            double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
            return new Region { Count = 2, I0 = j, I1 = k, W0 = 1 - t, W1 = t, Closest = b + t * (c - b) };
        }

        // Face region. The projection onto the plane is more accurate than the weighted sum when faces are nearly
        // parallel, and the distance is what callers rely on; the weights only place the witness points.
        double denom = 1 / (va + vb + vc);
        double wj = vb * denom, wk = vc * denom;
        Double3 closest = n * (Double3.Dot(n, a) / nn);
        return new Region { Count = 3, I0 = i, I1 = j, I2 = k, W0 = 1 - wj - wk, W1 = wj, W2 = wk, Closest = closest };
    }

    private readonly Region Tetrahedron(out bool containsOrigin)
    {
        containsOrigin = false;
        Double3 a = Vertices[0].Wd, b = Vertices[1].Wd, c = Vertices[2].Wd, d = Vertices[3].Wd;
        double volume = Double3.Dot(b - a, Double3.Cross(c - a, d - a));
        double scale = Math.Max(Math.Max((b - a).LengthSquared(), (c - a).LengthSquared()),
            Math.Max((d - a).LengthSquared(), (c - b).LengthSquared()));
        bool flat = Math.Abs(volume) <= DegenerateVolume * scale * Math.Sqrt(scale);

        // The origin is outside face (a,b,c) when it lies on the other side of it from d, and so on. For a flat
        // tetrahedron the side tests are noise: its hull is covered by its faces, so take the best face.
        bool outside0 = flat || SideOfOrigin(a, b, c, d);
        bool outside1 = flat || SideOfOrigin(a, b, d, c);
        bool outside2 = flat || SideOfOrigin(a, c, d, b);
        bool outside3 = flat || SideOfOrigin(b, c, d, a);
        if (!outside0 && !outside1 && !outside2 && !outside3)
        {
            containsOrigin = true;
            return default;
        }

        Region best = default;
        double bestDistance = double.MaxValue;
        if (outside0) Keep(Triangle(0, 1, 2), ref best, ref bestDistance);
        if (outside1) Keep(Triangle(0, 1, 3), ref best, ref bestDistance);
        if (outside2) Keep(Triangle(0, 2, 3), ref best, ref bestDistance);
        if (outside3) Keep(Triangle(1, 2, 3), ref best, ref bestDistance);
        return best;
    }

    // True when the origin and p lie strictly on opposite sides of plane (a, b, c); an origin on the plane counts as inside.
    private static bool SideOfOrigin(Double3 a, Double3 b, Double3 c, Double3 p)
    {
        Double3 n = Double3.Cross(b - a, c - a);
        double sideOrigin = -Double3.Dot(n, a);
        double sidePoint = Double3.Dot(n, p - a);
        return sideOrigin * sidePoint < 0;
    }

    private static void Keep(in Region candidate, ref Region best, ref double bestDistance)
    {
        double distance = candidate.Closest.LengthSquared();
        if (distance < bestDistance)
        {
            bestDistance = distance;
            best = candidate;
        }
    }

    private static Region BestOf(in Region r0, in Region r1, in Region r2)
    {
        Region best = r0;
        double bestDistance = r0.Closest.LengthSquared();
        Keep(r1, ref best, ref bestDistance);
        Keep(r2, ref best, ref bestDistance);
        return best;
    }
}
