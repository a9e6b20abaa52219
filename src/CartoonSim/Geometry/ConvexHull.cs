using System;
using System.Collections.Generic;
using System.Numerics;

namespace CartoonSim.Geometry;

/// <summary>
/// An immutable convex polytope computed from a point cloud by quickhull. Its vertices are a subset of the input
/// points (bit-exact), its triangles are counter-clockwise seen from outside, and coplanar triangles share one face plane.
/// </summary>
public sealed partial class ConvexHull
{
    // Visibility tolerance, relative to the cloud's largest extent: a point within this of a face plane is "on" it
    // and is not added as a vertex. Input floats carry ~6e-8 relative error, so this sits two decades above it.
    private const double PlaneTolerance = 1e-6;

    // Degeneracy threshold, relative to the cloud's largest extent: clouds thinner than this are rejected as flat.
    private const double FlatTolerance = 1e-5;

    // Above this many vertices Support hill-climbs over vertex adjacency instead of scanning every vertex.
    private const int BruteForceSupportLimit = 32;

    private readonly Vector3[] _vertices;
    private readonly int[] _triangles;
    private readonly Plane[] _planes;
    private readonly int[] _adjacencyStart; // CSR: neighbours of vertex v are _adjacency[_adjacencyStart[v] .. _adjacencyStart[v+1]).
    private readonly int[] _adjacency;

    private ConvexHull(Vector3[] vertices, int[] triangles, Plane[] planes, int[] adjacencyStart, int[] adjacency)
    {
        _vertices = vertices;
        _triangles = triangles;
        _planes = planes;
        _adjacencyStart = adjacencyStart;
        _adjacency = adjacency;

        float radiusSquared = 0f;
        Vector3 sum = Vector3.Zero;
        Vector3 min = vertices[0], max = vertices[0];
        foreach (Vector3 v in vertices)
        {
            radiusSquared = MathF.Max(radiusSquared, v.LengthSquared());
            sum += v;
            min = Vector3.Min(min, v);
            max = Vector3.Max(max, v);
        }

        BoundingRadius = MathF.Sqrt(radiusSquared);
        Centroid = sum / vertices.Length;
        LocalMin = min;
        LocalMax = max;

        // Volume: the sum of the signed tetrahedra from the centroid to each outward triangle.
        double volume = 0.0;
        for (int t = 0; t + 2 < triangles.Length; t += 3)
        {
            Vector3 a = vertices[triangles[t]] - Centroid, b = vertices[triangles[t + 1]] - Centroid, c = vertices[triangles[t + 2]] - Centroid;
            volume += Vector3.Dot(a, Vector3.Cross(b, c)) / 6.0;
        }

        Volume = (float)Math.Abs(volume);
    }

    /// <summary>The hull's vertices (a subset of the input points), in no particular order.</summary>
    public ReadOnlySpan<Vector3> Vertices => _vertices;

    /// <summary>Vertex indices, three per triangle, counter-clockwise seen from outside (right-hand normal points out).</summary>
    public ReadOnlySpan<int> TriangleIndices => _triangles;

    /// <summary>One plane per face (coplanar triangles merged): Normal is the outward unit normal and a point x is inside when Normal·x + D &lt;= 0.</summary>
    public ReadOnlySpan<Plane> FacePlanes => _planes;

    /// <summary>The largest distance of a vertex from the local origin, in metres.</summary>
    public float BoundingRadius { get; }

    /// <summary>Enclosed volume (m³).</summary>
    internal float Volume { get; }

    /// <summary>Mean of the vertices: a point strictly inside the hull.</summary>
    internal Vector3 Centroid { get; }

    /// <summary>Component-wise minimum of the vertices.</summary>
    internal Vector3 LocalMin { get; }

    /// <summary>Component-wise maximum of the vertices.</summary>
    internal Vector3 LocalMax { get; }

    /// <summary>The index of the face whose outward normal is nearest <paramref name="d"/> (a unit vector) with a cosine above <paramref name="minCosine"/>, or -1.</summary>
    internal int NearestFace(Vector3 d, float minCosine)
    {
        Plane[] planes = _planes;
        int best = -1;
        float bestDot = minCosine;
        for (int k = 0; k < planes.Length; k++)
        {
            float dot = Vector3.Dot(planes[k].Normal, d);
            if (dot > bestDot)
            {
                bestDot = dot;
                best = k;
            }
        }

        return best;
    }

    /// <summary>
    /// The centroid of the vertices whose dot product with <paramref name="d"/> is within <paramref name="slack"/> of the
    /// largest: the middle of the supporting face or edge (a stable contact point), the support vertex when it is unique.
    /// </summary>
    internal Vector3 SupportPatch(Vector3 d, float slack)
    {
        float best = Vector3.Dot(Support(d), d);
        Vector3 sum = Vector3.Zero;
        int count = 0;
        foreach (Vector3 v in _vertices)
        {
            if (Vector3.Dot(v, d) >= best - slack)
            {
                sum += v;
                count++;
            }
        }

        return sum / count;
    }

    /// <summary>The vertex with the largest dot product with <paramref name="d"/> (any vertex for d = 0).</summary>
    internal Vector3 Support(Vector3 d)
    {
        Vector3[] vertices = _vertices;
        if (vertices.Length <= BruteForceSupportLimit)
        {
            int best = 0;
            float bestDot = Vector3.Dot(vertices[0], d);
            for (int i = 1; i < vertices.Length; ++i)
            {
                float dot = Vector3.Dot(vertices[i], d);
                if (dot > bestDot)
                {
                    bestDot = dot;
                    best = i;
                }
            }

            return vertices[best];
        }

        // A linear function on a convex polytope has no local maximum over the vertex graph that is not global,
        // so greedy ascent terminates at the support vertex. Strict '>' guarantees termination on plateaus.
        int current = 0;
        float currentDot = Vector3.Dot(vertices[0], d);
        bool improved = true;
        while (improved)
        {
            improved = false;
            int end = _adjacencyStart[current + 1];
            for (int k = _adjacencyStart[current]; k < end; ++k)
            {
                int n = _adjacency[k];
                float dot = Vector3.Dot(vertices[n], d);
                if (dot > currentDot)
                {
                    currentDot = dot;
                    current = n;
                    improved = true;
                }
            }
        }

        return vertices[current];
    }

    /// <summary>
    /// Computes the convex hull of <paramref name="points"/> (at least 4 finite points spanning a volume; interior and
    /// on-face points are dropped).
    /// </summary>
    /// <exception cref="ArgumentException">
    /// Fewer than 4 points, a non-finite coordinate, or all points coincident, colinear or coplanar to within
    /// 1e-5 of the cloud's largest extent. ParamName is "points".
    /// </exception>
    public static ConvexHull Build(ReadOnlySpan<Vector3> points)
    {
        const string param = "points";
        if (points.Length < 4)
        {
            throw new ArgumentException($"A convex hull needs at least 4 points spanning a volume; got {points.Length}.", param);
        }

        var p = new Vec[points.Length];
        for (int i = 0; i < points.Length; ++i)
        {
            Vector3 q = points[i];
            if (!float.IsFinite(q.X) || !float.IsFinite(q.Y) || !float.IsFinite(q.Z))
            {
                throw new ArgumentException($"Every point must have finite coordinates; point {i} is {q}.", param);
            }

            p[i] = new Vec(q.X, q.Y, q.Z);
        }

        var builder = new Builder(p);
        builder.Run(param);
        return builder.Finish(points);
    }

    /// <summary>A double-precision vector: the hull is built in double so that float inputs classify exactly enough.</summary>
    private readonly struct Vec
    {
        public readonly double X, Y, Z;

        public Vec(double x, double y, double z)
        {
            X = x;
            Y = y;
            Z = z;
        }

        public static Vec operator -(Vec a, Vec b) => new(a.X - b.X, a.Y - b.Y, a.Z - b.Z);

        public static Vec operator +(Vec a, Vec b) => new(a.X + b.X, a.Y + b.Y, a.Z + b.Z);

        public static Vec operator *(Vec a, double s) => new(a.X * s, a.Y * s, a.Z * s);

        public static double Dot(Vec a, Vec b) => a.X * b.X + a.Y * b.Y + a.Z * b.Z;

        public static Vec Cross(Vec a, Vec b) => new(a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X);

        public double Length() => Math.Sqrt(Dot(this, this));
    }

    private struct Face
    {
        public int A, B, C;
        public Vec Normal; // unit, outward
        public double Offset; // Normal·x = Offset on the plane
        public bool Alive;
        public List<int>? Outside; // points assigned to this face (strictly above it by more than the tolerance)
    }

    private sealed class Builder
    {
        private readonly Vec[] _p;
        private readonly List<Face> _faces = new();
        private readonly Dictionary<(int, int), int> _edgeToFace = new(); // directed edge (u,v) of a CCW face -> face
        private double _eps;

        public Builder(Vec[] points) => _p = points;

        public void Run(string param)
        {
            Vec[] p = _p;

            // Extreme points along each axis give a first diameter estimate and the scale for every tolerance.
            Span<int> extremes = stackalloc int[6];
            extremes.Clear();
            double maxAbs = 0;
            for (int i = 0; i < p.Length; ++i)
            {
                if (p[i].X < p[extremes[0]].X) extremes[0] = i;
                if (p[i].X > p[extremes[1]].X) extremes[1] = i;
                if (p[i].Y < p[extremes[2]].Y) extremes[2] = i;
                if (p[i].Y > p[extremes[3]].Y) extremes[3] = i;
                if (p[i].Z < p[extremes[4]].Z) extremes[4] = i;
                if (p[i].Z > p[extremes[5]].Z) extremes[5] = i;
                maxAbs = Math.Max(maxAbs, Math.Max(Math.Abs(p[i].X), Math.Max(Math.Abs(p[i].Y), Math.Abs(p[i].Z))));
            }

            double span = Math.Max(p[extremes[1]].X - p[extremes[0]].X,
                Math.Max(p[extremes[3]].Y - p[extremes[2]].Y, p[extremes[5]].Z - p[extremes[4]].Z));

            // Float inputs are only known to ~1.2e-7 * |coordinate|, hence the absolute term.
            _eps = PlaneTolerance * span + 2.4e-7 * maxAbs;
            double flat = FlatTolerance * span + 4.8e-7 * maxAbs;
            if (!(span > 0))
            {
                throw new ArgumentException("The points must span a volume; all points coincide.", param);
            }

            int i0 = extremes[0], i1 = extremes[1];
            double best = -1;
            for (int a = 0; a < 6; ++a)
            {
                for (int b = a + 1; b < 6; ++b)
                {
                    Vec d = p[extremes[a]] - p[extremes[b]];
                    double l = Vec.Dot(d, d);
                    if (l > best)
                    {
                        best = l;
                        i0 = extremes[a];
                        i1 = extremes[b];
                    }
                }
            }

            // Third point: farthest from the line i0-i1.
            Vec axis = p[i1] - p[i0];
            axis *= 1.0 / axis.Length();
            int i2 = -1;
            best = -1;
            for (int i = 0; i < p.Length; ++i)
            {
                Vec r = p[i] - p[i0];
                Vec c = Vec.Cross(r, axis);
                double l = Vec.Dot(c, c);
                if (l > best)
                {
                    best = l;
                    i2 = i;
                }
            }

            if (Math.Sqrt(best) <= flat)
            {
                throw new ArgumentException("The points must span a volume; they are (nearly) colinear.", param);
            }

            // Fourth point: farthest from the plane of the first three.
            Vec n = Vec.Cross(p[i1] - p[i0], p[i2] - p[i0]);
            n *= 1.0 / n.Length();
            int i3 = -1;
            best = -1;
            double side = 0;
            for (int i = 0; i < p.Length; ++i)
            {
                double h = Vec.Dot(n, p[i] - p[i0]);
                if (Math.Abs(h) > best)
                {
                    best = Math.Abs(h);
                    i3 = i;
                    side = h;
                }
            }

            if (best <= flat)
            {
                throw new ArgumentException("The points must span a volume; they are (nearly) coplanar.", param);
            }

            // Orient the first triangle so the fourth point is behind it.
            if (side > 0)
            {
                (i1, i2) = (i2, i1);
            }

            AddFace(i0, i1, i2);
            AddFace(i0, i3, i1);
            AddFace(i1, i3, i2);
            AddFace(i2, i3, i0);

            // Assign every other point to the face it is farthest above.
            var all = new List<int>(p.Length);
            for (int i = 0; i < p.Length; ++i)
            {
                if (i != i0 && i != i1 && i != i2 && i != i3)
                {
                    all.Add(i);
                }
            }

            Assign(all, 0, _faces.Count);

            var visible = new List<int>();
            var stack = new Stack<int>();
            var horizon = new List<(int, int)>();
            var orphans = new List<int>();
            for (int f = 0; f < _faces.Count; ++f)
            {
                Face face = _faces[f];
                if (!face.Alive || face.Outside is null || face.Outside.Count == 0)
                {
                    continue;
                }

                // The farthest outside point of this face is on the final hull.
                int eye = -1;
                double far = -1;
                foreach (int i in face.Outside)
                {
                    double h = Vec.Dot(face.Normal, p[i]) - face.Offset;
                    if (h > far)
                    {
                        far = h;
                        eye = i;
                    }
                }

                AddPoint(eye, f, visible, stack, horizon, orphans);
                // Faces created by AddPoint are appended, so the loop reaches them later.
            }
        }

        private void AddPoint(int eye, int seed, List<int> visible, Stack<int> stack, List<(int, int)> horizon, List<int> orphans)
        {
            Vec e = _p[eye];
            visible.Clear();
            horizon.Clear();
            orphans.Clear();

            // Flood the visible region from the seed face; it is a topological disk for a convex hull.
            Face seedFace = _faces[seed];
            seedFace.Alive = false;
            _faces[seed] = seedFace;
            stack.Push(seed);
            visible.Add(seed);
            while (stack.Count > 0)
            {
                int f = stack.Pop();
                Face face = _faces[f];
                for (int k = 0; k < 3; ++k)
                {
                    int u = Corner(face, k), v = Corner(face, (k + 1) % 3);
                    int g = _edgeToFace[(v, u)];
                    Face other = _faces[g];
                    if (!other.Alive)
                    {
                        continue; // already visible
                    }

                    if (Vec.Dot(other.Normal, e) - other.Offset > _eps)
                    {
                        other.Alive = false;
                        _faces[g] = other;
                        visible.Add(g);
                        stack.Push(g);
                    }
                }
            }

            // Horizon: directed edges of visible faces whose twin belongs to a face that stays.
            foreach (int f in visible)
            {
                Face face = _faces[f];
                for (int k = 0; k < 3; ++k)
                {
                    int u = Corner(face, k), v = Corner(face, (k + 1) % 3);
                    if (_faces[_edgeToFace[(v, u)]].Alive)
                    {
                        horizon.Add((u, v));
                    }
                }
            }

            foreach (int f in visible)
            {
                Face face = _faces[f];
                _edgeToFace.Remove((face.A, face.B));
                _edgeToFace.Remove((face.B, face.C));
                _edgeToFace.Remove((face.C, face.A));
                if (face.Outside is not null)
                {
                    foreach (int i in face.Outside)
                    {
                        if (i != eye)
                        {
                            orphans.Add(i);
                        }
                    }

                    face.Outside = null;
                    _faces[f] = face;
                }
            }

            int first = _faces.Count;
            foreach ((int u, int v) in horizon)
            {
                AddFace(u, v, eye);
            }

            Assign(orphans, first, _faces.Count);
        }

        private static int Corner(in Face face, int k) => k == 0 ? face.A : k == 1 ? face.B : face.C;

        private void AddFace(int a, int b, int c)
        {
            Vec n = Vec.Cross(_p[b] - _p[a], _p[c] - _p[a]);
            double len = n.Length();
            // A zero-area face can only arise from exactly repeated horizon vertices; keep it with a neutral normal
            // so topology stays closed (it never wins a visibility test).
            n = len > 0 ? n * (1.0 / len) : new Vec(0, 0, 0);
            int index = _faces.Count;
            _faces.Add(new Face { A = a, B = b, C = c, Normal = n, Offset = Vec.Dot(n, _p[a]), Alive = true });
            _edgeToFace[(a, b)] = index;
            _edgeToFace[(b, c)] = index;
            _edgeToFace[(c, a)] = index;
        }

        private void Assign(List<int> candidates, int firstFace, int endFace)
        {
            foreach (int i in candidates)
            {
                int bestFace = -1;
                double best = _eps;
                for (int f = firstFace; f < endFace; ++f)
                {
                    Face face = _faces[f];
                    double h = Vec.Dot(face.Normal, _p[i]) - face.Offset;
                    if (h > best)
                    {
                        best = h;
                        bestFace = f;
                    }
                }

                if (bestFace >= 0)
                {
                    Face face = _faces[bestFace];
                    face.Outside ??= new List<int>();
                    face.Outside.Add(i);
                    _faces[bestFace] = face;
                }
            }
        }

        public ConvexHull Finish(ReadOnlySpan<Vector3> input)
        {
            var remap = new Dictionary<int, int>();
            var vertices = new List<Vector3>();
            var triangles = new List<int>();
            var liveFaces = new List<Face>();
            foreach (Face face in _faces)
            {
                if (!face.Alive)
                {
                    continue;
                }

                liveFaces.Add(face);
                foreach (int i in new[] { face.A, face.B, face.C })
                {
                    if (!remap.TryGetValue(i, out int j))
                    {
                        j = vertices.Count;
                        remap[i] = j;
                        vertices.Add(input[i]);
                    }

                    triangles.Add(j);
                }
            }

            // Merge coplanar triangles into one face plane. On a convex polytope a supporting plane touches exactly
            // one face, so equal planes mean the same face.
            var planes = new List<Plane>();
            var planeNormals = new List<Vec>();
            var planeOffsets = new List<double>();
            foreach (Face face in liveFaces)
            {
                if (face.Normal.X == 0 && face.Normal.Y == 0 && face.Normal.Z == 0)
                {
                    continue;
                }

                bool merged = false;
                for (int k = 0; k < planeNormals.Count; ++k)
                {
                    if (Vec.Dot(planeNormals[k], face.Normal) > 1 - 1e-9 && Math.Abs(planeOffsets[k] - face.Offset) <= _eps)
                    {
                        merged = true;
                        break;
                    }
                }

                if (!merged)
                {
                    planeNormals.Add(face.Normal);
                    planeOffsets.Add(face.Offset);
                    planes.Add(new Plane((float)face.Normal.X, (float)face.Normal.Y, (float)face.Normal.Z, (float)-face.Offset));
                }
            }

            // Vertex adjacency from triangle edges (face diagonals included, which keeps hill climbing correct).
            int count = vertices.Count;
            var neighbours = new HashSet<(int, int)>();
            for (int t = 0; t < triangles.Count; t += 3)
            {
                for (int k = 0; k < 3; ++k)
                {
                    int u = triangles[t + k], v = triangles[t + (k + 1) % 3];
                    neighbours.Add((u, v));
                    neighbours.Add((v, u));
                }
            }

            var start = new int[count + 1];
            foreach ((int u, _) in neighbours)
            {
                start[u + 1]++;
            }

            for (int v = 0; v < count; ++v)
            {
                start[v + 1] += start[v];
            }

            var adjacency = new int[start[count]];
            var fill = (int[])start.Clone();
            foreach ((int u, int v) in neighbours)
            {
                adjacency[fill[u]++] = v;
            }

            return new ConvexHull(vertices.ToArray(), triangles.ToArray(), planes.ToArray(), start, adjacency);
        }
    }
}
