using System;
using System.Numerics;
using CartoonSim.Geometry;

namespace CartoonSim.Collision;

/// <summary>Outcome of a GJK distance query between convex sets A and B.</summary>
internal struct DistanceResult
{
    /// <summary>Separation in metres, &gt;= 0 (0 when <see cref="Overlap"/>).</summary>
    public float Distance;
    /// <summary>Closest point on A (world).</summary>
    public Vector3 PointA;
    /// <summary>Closest point on B (world).</summary>
    public Vector3 PointB;
    /// <summary>Unit vector from B toward A (PointA - PointB normalised); zero when overlapping.</summary>
    public Vector3 Normal;
    /// <summary>True when the sets touch or overlap (separation under the relative tolerance).</summary>
    public bool Overlap;
    /// <summary>Support-query iterations used.</summary>
    public int Iterations;
}

/// <summary>
/// Gilbert-Johnson-Keerthi distance between two convex sets given by support functions, allocation free. Support
/// queries run in float; the simplex sub-algorithm (closest point on a segment, triangle or tetrahedron by Voronoi
/// regions, with sliver and flat-tetrahedron guards) runs in double.
/// Tolerances: the returned distance is within max(1e-6 · d, 1e-6 · L) of the true distance, where L is the size of
/// the Minkowski difference (its largest support point); separations under 1e-7 · L are reported as overlap. Support
/// points carry float rounding of their coordinates, so express poses relative to a nearby origin (TimeOfImpact does).
/// </summary>
internal static class Gjk
{
    /// <summary>Iteration cap; convergence on polytopes and smooth shapes takes far fewer.</summary>
    public const int MaxIterations = 64;

    /// <summary>Relative gap between the upper bound |v| and the lower bound v·w/|v| at which the search stops.</summary>
    public const float RelativeTolerance = 1e-6f;

    /// <summary>Separations under this fraction of the Minkowski difference's size count as touching.</summary>
    public const float OverlapTolerance = 1e-7f;

    /// <summary>Distance between <paramref name="a"/> and <paramref name="b"/>.</summary>
    public static DistanceResult Distance<TA, TB>(in TA a, in TB b)
        where TA : struct, IConvex
        where TB : struct, IConvex
    {
        Simplex simplex = default;
        return Distance(a, b, ref simplex);
    }

    /// <summary>
    /// Distance between <paramref name="a"/> and <paramref name="b"/>, leaving the final simplex in
    /// <paramref name="simplex"/> (input is ignored) so an overlap can be handed to <see cref="Epa.Penetration"/>.
    /// </summary>
    public static DistanceResult Distance<TA, TB>(in TA a, in TB b, ref Simplex simplex)
        where TA : struct, IConvex
        where TB : struct, IConvex =>
        Distance(a, b, ref simplex, RelativeTolerance);

    /// <summary>
    /// As <see cref="Distance{TA, TB}(in TA, in TB, ref Simplex)"/> with the stopping gap <paramref name="relativeTolerance"/>.
    /// The normal of a stopped search is off by up to sqrt(2 · tolerance) radians (the distance is flat in the direction
    /// near its minimum): a tiny tolerance runs polytope pairs to their exact closest features (the search then stops on
    /// a repeated support point) and smooth shapes to the iteration cap, for a normal accurate to float round-off.
    /// </summary>
    public static DistanceResult Distance<TA, TB>(in TA a, in TB b, ref Simplex simplex, float relativeTolerance)
        where TA : struct, IConvex
        where TB : struct, IConvex
    {
        DistanceResult result = default;
        Vector3 d = a.Center - b.Center;
        if (d.LengthSquared() < 1e-30f)
        {
            d = Vector3.UnitX;
        }

        // Start from the support point facing B from A: a point of A - B near the origin side.
        simplex.Count = 0;
        simplex.Add(a.Support(-d), b.Support(d));
        Double3 v = simplex.Vertices[0].Wd;
        double vv = v.LengthSquared();
        double scale = simplex.Scale();
        bool overlap = false;
        int iteration = 0;
        while (iteration < MaxIterations)
        {
            if (vv <= (OverlapTolerance * scale) * (OverlapTolerance * scale))
            {
                overlap = true;
                break;
            }

            ++iteration;
            Vector3 direction = v.ToVector3();
            Vector3 wA = a.Support(-direction), wB = b.Support(direction);
            Double3 w = new Double3(wA) - new Double3(wB);
            scale = Math.Max(scale, Math.Sqrt(w.LengthSquared()));

            // vv - v·w = |v| (|v| - lower bound): stop when the bracket on the distance is tight, relative to the
            // distance or, near contact, to the float resolution of the support points.
            double gap = vv - Double3.Dot(v, w);
            double vLength = Math.Sqrt(vv);
            if (gap <= relativeTolerance * vv || gap <= 0.1 * OverlapTolerance * scale * vLength)
            {
                break;
            }

            // A repeated support point means no further progress is possible.
            bool repeated = false;
            for (int i = 0; i < simplex.Count; ++i)
            {
                if (simplex.Vertices[i].A == wA && simplex.Vertices[i].B == wB)
                {
                    repeated = true;
                    break;
                }
            }

            if (repeated)
            {
                break;
            }

            simplex.Add(wA, wB);
            if (!simplex.SolveCloser(vv, out Double3 next, out bool containsOrigin))
            {
                // The origin inside, or no strict decrease (rounding, not geometry): the better simplex is kept, stop.
                overlap = containsOrigin;
                break;
            }

            v = next;
            vv = next.LengthSquared();
        }

        result.Iterations = iteration;
        simplex.Witness(out result.PointA, out result.PointB);
        if (overlap)
        {
            result.Overlap = true;
            result.Distance = 0f;
            result.Normal = Vector3.Zero;
            return result;
        }

        double distance = Math.Sqrt(vv);
        result.Distance = (float)distance;
        result.Normal = ((1.0 / distance) * v).ToVector3();
        return result;
    }
}
