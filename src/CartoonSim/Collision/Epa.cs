using System;
using System.Numerics;
using CartoonSim.Geometry;

namespace CartoonSim.Collision;

/// <summary>Penetration of two overlapping convex sets: the shortest translation of A that separates them.</summary>
internal struct PenetrationResult
{
    /// <summary>Penetration depth in metres, &gt;= 0: moving A by Depth · Normal makes the sets just touch.</summary>
    public float Depth;
    /// <summary>Unit separation direction from B toward A.</summary>
    public Vector3 Normal;
    /// <summary>Deepest point of A inside B (world).</summary>
    public Vector3 PointA;
    /// <summary>Point of B's surface matching <see cref="PointA"/> (PointA + Depth · Normal).</summary>
    public Vector3 PointB;
    /// <summary>Polytope expansions used.</summary>
    public int Iterations;
    /// <summary>
    /// False when the search ended before the closest face's support came within the tolerance of it: on the iteration
    /// or storage cap, or where an expansion would fold the polytope (the depth is then that face's distance).
    /// </summary>
    public bool Converged;
}

/// <summary>
/// Expanding polytope algorithm on the GJK simplex, for recovering from overlap. Allocation free (fixed stack
/// storage); depth accurate to 1e-5 · L (L = size of the Minkowski difference) when converged.
/// With <c>exact</c> the polytope lives in double (each vertex the exact double difference of its float support
/// points, each face's plane from a double cross product): a touching contact along an edge of A - B leaves GJK a
/// sliver triangle (2 mm wide and 3.7 m long for a cylinder's rim on a hull's ridge), whose float normal is off by
/// 1e-4 rad, and that error times the vertices' 2 m from the origin read a touching pose 0.1 mm deep. Without it the
/// polytope is the float one it was before (the body-pair contacts keep it: see <c>CartoonWorld.BodyDistance</c>).
/// </summary>
internal static class Epa
{
    /// <summary>Expansion cap.</summary>
    public const int MaxIterations = 48;

    private const int MaxVertices = MaxIterations + 4;
    private const int MaxFaces = 2 * MaxVertices; // a closed triangulated sphere has 2V - 4 faces
    private const int MaxEdges = 3 * MaxFaces;
    private const float Tolerance = 1e-5f;

    private struct Face
    {
        public int A, B, C;
        public Double3 Normal; // unit, outward from the polytope
        public double Distance; // Normal · vertex: signed distance of the plane from the origin
    }

    /// <summary>
    /// Penetration of <paramref name="a"/> into <paramref name="b"/> given the simplex a GJK query left when it
    /// reported overlap; <paramref name="exact"/> false keeps the float polytope.
    /// </summary>
    public static PenetrationResult Penetration<TA, TB>(in TA a, in TB b, in Simplex simplex, bool exact = true)
        where TA : struct, IConvex
        where TB : struct, IConvex
    {
        Span<SimplexVertex> vertices = stackalloc SimplexVertex[MaxVertices];
        Span<Face> faces = stackalloc Face[MaxFaces];
        Span<int> edges = stackalloc int[2 * MaxEdges];
        Span<bool> visible = stackalloc bool[MaxFaces];
        Span<int> walk = stackalloc int[MaxFaces];
        int vertexCount = simplex.Count;
        for (int i = 0; i < vertexCount; ++i)
        {
            vertices[i] = simplex.Vertices[i];
        }

        float scale = simplex.Scale();
        if (vertexCount == 0)
        {
            Vector3 d = a.Center - b.Center;
            vertices[0] = Make(a, b, d.LengthSquared() > 1e-30f ? -d : Vector3.UnitX);
            vertexCount = 1;
        }

        // A touching GJK exit can leave fewer than 4 vertices with the origin on them; grow to a tetrahedron, each
        // new vertex taken in a direction that adds a dimension, so the origin stays inside or on the hull.
        if (!Grow(a, b, vertices, ref vertexCount, ref scale))
        {
            // A - B has no volume: only possible for flat inputs.
            return Degenerate(a, b);
        }

        // Orient the tetrahedron's faces outward.
        if (exact ? WindsInward(vertices[0].Wd, vertices[1].Wd, vertices[2].Wd, vertices[3].Wd) : WindsInward(vertices[0].W, vertices[1].W, vertices[2].W, vertices[3].W))
        {
            (vertices[1], vertices[2]) = (vertices[2], vertices[1]);
        }

        int faceCount = 0;
        AddFace(vertices, faces, ref faceCount, 0, 1, 2, exact);
        AddFace(vertices, faces, ref faceCount, 0, 3, 1, exact);
        AddFace(vertices, faces, ref faceCount, 1, 3, 2, exact);
        AddFace(vertices, faces, ref faceCount, 2, 3, 0, exact);

        var result = new PenetrationResult();
        Face hit;
        int iteration = 0;
        while (true)
        {
            int best = Closest(faces, faceCount);
            hit = faces[best];
            SimplexVertex w = Make(a, b, hit.Normal.ToVector3());
            scale = MathF.Max(scale, w.W.Length());
            if (Gain(hit, w, exact) <= Tolerance * scale)
            {
                result.Converged = true;
                break;
            }

            if (iteration >= MaxIterations || vertexCount >= MaxVertices)
            {
                break;
            }

            ++iteration;
            int wi = vertexCount++;
            vertices[wi] = w;

            // Remove the faces that see w; the boundary of the removed region is the horizon.
            MarkVisible(faces, faceCount, best, w, exact, 0.1f * Tolerance * scale, visible, walk);
            int edgeCount = 0;
            for (int f = 0; f < faceCount;)
            {
                Face g = faces[f];
                if (visible[f])
                {
                    ToggleEdge(edges, ref edgeCount, g.A, g.B);
                    ToggleEdge(edges, ref edgeCount, g.B, g.C);
                    ToggleEdge(edges, ref edgeCount, g.C, g.A);
                    faces[f] = faces[--faceCount];
                    visible[f] = visible[faceCount];
                }
                else
                {
                    ++f;
                }
            }

            if (faceCount + edgeCount > MaxFaces)
            {
                break;
            }

            int first = faceCount;
            for (int e = 0; e < edgeCount; ++e)
            {
                AddFace(vertices, faces, ref faceCount, edges[2 * e], edges[2 * e + 1], wi, exact);
            }

            if (Folds(faces, first, faceCount, Tolerance * scale))
            {
                break;
            }
        }

        // hit is the closest face of the last whole polytope: a search stopped mid-expansion (storage cap, fold) ends on it.
        result.Iterations = iteration;
        if (!exact)
        {
            FloatWitness(vertices, hit, ref result);
            return result;
        }

        result.Depth = (float)Math.Max(0.0, hit.Distance);

        // Witness points: barycentric coordinates of the origin's projection on the closest face.
        Double3 p = hit.Distance * hit.Normal;
        Barycentric(vertices[hit.A].Wd, vertices[hit.B].Wd, vertices[hit.C].Wd, p, out double u, out double v, out double t);
        result.PointA = (u * new Double3(vertices[hit.A].A) + v * new Double3(vertices[hit.B].A) + t * new Double3(vertices[hit.C].A)).ToVector3();
        result.PointB = (u * new Double3(vertices[hit.A].B) + v * new Double3(vertices[hit.B].B) + t * new Double3(vertices[hit.C].B)).ToVector3();

        // The boundary point of A - B nearest the origin is Depth · n, so A separates by moving along -n.
        result.Normal = -hit.Normal.ToVector3();
        return result;
    }

    // True when the tetrahedron's first three vertices wind inward as given (swap two to turn its faces outward).
    private static bool WindsInward(Double3 v0, Double3 v1, Double3 v2, Double3 v3) => Double3.Dot(Double3.Cross(v1 - v0, v2 - v0), v3 - v0) > 0.0;

    private static bool WindsInward(Vector3 v0, Vector3 v1, Vector3 v2, Vector3 v3) => Vector3.Dot(Vector3.Cross(v1 - v0, v2 - v0), v3 - v0) > 0f;

    // How far w lies beyond face f's plane (in float, as it was, for the float polytope).
    private static double Gain(in Face f, in SimplexVertex w, bool exact) =>
        exact ? Double3.Dot(f.Normal, w.Wd) - f.Distance : Vector3.Dot(f.Normal.ToVector3(), w.W) - (float)f.Distance;

    // The float polytope's depth, normal and witness points, computed as they were before the polytope lived in double.
    private static void FloatWitness(Span<SimplexVertex> vertices, in Face hit, ref PenetrationResult result)
    {
        Vector3 normal = hit.Normal.ToVector3();
        float distance = (float)hit.Distance;
        result.Depth = MathF.Max(0f, distance);
        Vector3 p = normal * distance;
        Barycentric(vertices[hit.A].W, vertices[hit.B].W, vertices[hit.C].W, p, out float u, out float v, out float t);
        result.PointA = u * vertices[hit.A].A + v * vertices[hit.B].A + t * vertices[hit.C].A;
        result.PointB = u * vertices[hit.A].B + v * vertices[hit.B].B + t * vertices[hit.C].B;
        result.Normal = -normal;
    }

    private static SimplexVertex Make<TA, TB>(in TA a, in TB b, Vector3 d)
        where TA : struct, IConvex
        where TB : struct, IConvex
    {
        Vector3 pa = a.Support(d), pb = b.Support(-d);
        return new SimplexVertex { A = pa, B = pb, W = pa - pb, Wd = new Double3(pa) - new Double3(pb), Weight = 0f };
    }

    private static bool Grow<TA, TB>(in TA a, in TB b, Span<SimplexVertex> vertices, ref int count, ref float scale)
        where TA : struct, IConvex
        where TB : struct, IConvex
    {
        Span<Vector3> directions = stackalloc Vector3[6];
        while (count < 4)
        {
            // Candidate directions orthogonal to the current simplex's affine hull.
            int directionCount;
            if (count == 1)
            {
                directions[0] = Vector3.UnitX;
                directions[1] = -Vector3.UnitX;
                directions[2] = Vector3.UnitY;
                directions[3] = -Vector3.UnitY;
                directions[4] = Vector3.UnitZ;
                directions[5] = -Vector3.UnitZ;
                directionCount = 6;
            }
            else if (count == 2)
            {
                Vector3 e = Vector3.Normalize(vertices[1].W - vertices[0].W);
                Vector3 axis = MathF.Abs(e.X) < 0.57f ? Vector3.UnitX : MathF.Abs(e.Y) < 0.57f ? Vector3.UnitY : Vector3.UnitZ;
                Vector3 p = Vector3.Normalize(Vector3.Cross(e, axis));
                Vector3 q = Vector3.Cross(e, p);
                directions[0] = p;
                directions[1] = -p;
                directions[2] = q;
                directions[3] = -q;
                directionCount = 4;
            }
            else
            {
                Vector3 n = Vector3.Normalize(Vector3.Cross(vertices[1].W - vertices[0].W, vertices[2].W - vertices[0].W));
                directions[0] = n;
                directions[1] = -n;
                directionCount = 2;
            }

            SimplexVertex bestVertex = default;
            float bestSpread = 0f;
            for (int k = 0; k < directionCount; ++k)
            {
                SimplexVertex w = Make(a, b, directions[k]);
                scale = MathF.Max(scale, w.W.Length());
                float spread = Spread(vertices, count, w.W);
                if (spread > bestSpread)
                {
                    bestSpread = spread;
                    bestVertex = w;
                }
            }

            if (!(bestSpread > Tolerance * scale))
            {
                return false;
            }

            vertices[count++] = bestVertex;
        }

        return true;
    }

    // Distance of p from the affine hull of the first count vertices.
    private static float Spread(Span<SimplexVertex> vertices, int count, Vector3 p)
    {
        Vector3 r = p - vertices[0].W;
        if (count == 1)
        {
            return r.Length();
        }

        if (count == 2)
        {
            Vector3 e = Vector3.Normalize(vertices[1].W - vertices[0].W);
            return Vector3.Cross(r, e).Length();
        }

        Vector3 n = Vector3.Normalize(Vector3.Cross(vertices[1].W - vertices[0].W, vertices[2].W - vertices[0].W));
        return MathF.Abs(Vector3.Dot(r, n));
    }

    private static void AddFace(Span<SimplexVertex> vertices, Span<Face> faces, ref int count, int a, int b, int c, bool exact)
    {
        if (!exact)
        {
            AddFloatFace(vertices, faces, ref count, a, b, c);
            return;
        }

        Double3 pa = vertices[a].Wd;
        Double3 n = Double3.Cross(vertices[b].Wd - pa, vertices[c].Wd - pa);
        double length = n.Length();
        ref Face f = ref faces[count++];
        f.A = a;
        f.B = b;
        f.C = c;
        if (length > 0.0)
        {
            f.Normal = (1.0 / length) * n;
            f.Distance = Double3.Dot(f.Normal, pa);
        }
        else
        {
            // A zero-area face keeps the mesh closed but must never be chosen as closest.
            f.Normal = Double3.Zero;
            f.Distance = double.MaxValue;
        }
    }

    private static void AddFloatFace(Span<SimplexVertex> vertices, Span<Face> faces, ref int count, int a, int b, int c)
    {
        Vector3 pa = vertices[a].W;
        Vector3 n = Vector3.Cross(vertices[b].W - pa, vertices[c].W - pa);
        float length = n.Length();
        ref Face f = ref faces[count++];
        f.A = a;
        f.B = b;
        f.C = c;
        if (length > 0f)
        {
            Vector3 unit = n / length;
            f.Normal = new Double3(unit);
            f.Distance = Vector3.Dot(unit, pa);
        }
        else
        {
            f.Normal = Double3.Zero;
            f.Distance = float.MaxValue;
        }
    }

    private static int Closest(Span<Face> faces, int count)
    {
        int best = 0;
        for (int f = 1; f < count; ++f)
        {
            if (faces[f].Distance < faces[best].Distance)
            {
                best = f;
            }
        }

        return best;
    }

    /// <summary>
    /// Marks in <paramref name="visible"/> the faces that see <paramref name="w"/> (it lies beyond their plane by more
    /// than <paramref name="threshold"/>) and are reached from face <paramref name="best"/> (the one w was found for)
    /// across shared edges through faces that see it. On a convex polytope the faces a point sees form one connected
    /// patch; a face that sees it only within round-off of its plane, apart from that patch, is kept: removed, it makes a
    /// second horizon loop, and the faces fanned from both loops to w turn inward (a cylinder centred in a box, A - B's
    /// flat sides coplanar to round-off: a face facing the origin at -0.80 m was taken as the closest, depth 0).
    /// </summary>
    private static void MarkVisible(Span<Face> faces, int count, int best, in SimplexVertex w, bool exact, float threshold, Span<bool> visible, Span<int> walk)
    {
        visible[..count].Clear();
        visible[best] = true;
        walk[0] = best;
        int top = 1;
        while (top > 0)
        {
            Face f = faces[walk[--top]];
            for (int g = 0; g < count; ++g)
            {
                if (!visible[g] && SharesEdge(f, faces[g]) && Gain(faces[g], w, exact) > threshold)
                {
                    visible[g] = true;
                    walk[top++] = g;
                }
            }
        }
    }

    /// <summary>
    /// True when one of the faces from <paramref name="first"/> to <paramref name="count"/> (those just fanned to a new
    /// point) faces the origin, which lies inside the polytope: its plane is more than <paramref name="slack"/> on the
    /// wrong side. Where A - B's sides are coplanar to round-off, faces kept within the removal threshold leave the
    /// polytope slightly non-convex, and a new point barely beyond the closest face can lie past its edge over a neighbour
    /// that does not see it, or be a vertex the polytope has already: the fan folds over that edge, or about the point,
    /// inward (a box centred in a box: the closest face's support was a vertex it had already, 1.9e-5 m beyond it; a face at
    /// -1.04 m, taken as the closest, read the depth 0). The search then ends on the closest face from before the
    /// expansion, whose depth is within its support's gap.
    /// </summary>
    private static bool Folds(Span<Face> faces, int first, int count, float slack)
    {
        for (int f = first; f < count; ++f)
        {
            if (faces[f].Distance < -slack)
            {
                return true;
            }
        }

        return false;
    }

    // True when face g holds one of face f's edges (in the opposite direction, as two faces of a closed mesh share it).
    private static bool SharesEdge(in Face f, in Face g) => HasEdge(g, f.B, f.A) || HasEdge(g, f.C, f.B) || HasEdge(g, f.A, f.C);

    private static bool HasEdge(in Face g, int u, int v) => (g.A == u && g.B == v) || (g.B == u && g.C == v) || (g.C == u && g.A == v);

    // Adds directed edge (u, v) to the horizon list, or cancels it against (v, u) shared with another removed face.
    private static void ToggleEdge(Span<int> edges, ref int count, int u, int v)
    {
        for (int e = 0; e < count; ++e)
        {
            if (edges[2 * e] == v && edges[2 * e + 1] == u)
            {
                --count;
                edges[2 * e] = edges[2 * count];
                edges[2 * e + 1] = edges[2 * count + 1];
                return;
            }
        }

        if (2 * count + 1 < edges.Length)
        {
            edges[2 * count] = u;
            edges[2 * count + 1] = v;
            ++count;
        }
    }

    private static void Barycentric(Double3 a, Double3 b, Double3 c, Double3 p, out double u, out double v, out double w)
    {
        Double3 ab = b - a, ac = c - a, ap = p - a;
        double d00 = Double3.Dot(ab, ab), d01 = Double3.Dot(ab, ac), d11 = Double3.Dot(ac, ac);
        double d20 = Double3.Dot(ap, ab), d21 = Double3.Dot(ap, ac);
        double denom = d00 * d11 - d01 * d01;
        if (!(denom > 0.0))
        {
            u = 1.0;
            v = 0.0;
            w = 0.0;
            return;
        }

        v = (d11 * d20 - d01 * d21) / denom;
        w = (d00 * d21 - d01 * d20) / denom;
        u = 1.0 - v - w;
    }

    private static void Barycentric(Vector3 a, Vector3 b, Vector3 c, Vector3 p, out float u, out float v, out float w)
    {
        Vector3 ab = b - a, ac = c - a, ap = p - a;
        float d00 = Vector3.Dot(ab, ab), d01 = Vector3.Dot(ab, ac), d11 = Vector3.Dot(ac, ac);
        float d20 = Vector3.Dot(ap, ab), d21 = Vector3.Dot(ap, ac);
        float denom = d00 * d11 - d01 * d01;
        if (!(denom > 0f))
        {
            u = 1f;
            v = 0f;
            w = 0f;
            return;
        }

        v = (d11 * d20 - d01 * d21) / denom;
        w = (d00 * d21 - d01 * d20) / denom;
        u = 1f - v - w;
    }

    private static PenetrationResult Degenerate<TA, TB>(in TA a, in TB b)
        where TA : struct, IConvex
        where TB : struct, IConvex =>
        // A flat Minkowski difference has no polytope to expand: search the support function directly.
        DirectionalPenetration.InSpace(a, b);
}
