using System;
using System.Numerics;

namespace CartoonSim.Collision;

/// <summary>
/// Penetration by direct search of the support function: the push that separates A from B along a unit direction u is
/// depth(u) = max over B of u·b − min over A of u·a, and the penetration depth is its minimum over directions. Slower
/// than the expanding polytope but defined for any overlap: it is the fallback when the polytope degenerates (flat sets)
/// and the exact answer when the push must stay in a plane (planar worlds), where the polytope's 3D minimum may point
/// out of the plane. Whatever direction it returns, pushing A by Depth along it separates the sets to within round-off.
/// </summary>
internal static class DirectionalPenetration
{
    private const int PlaneSamples = 72;
    private const int SphereSamples = 256;
    private const int RefinePasses = 24;

    /// <summary>Push of A along unit <paramref name="u"/> that leaves it just touching B.</summary>
    public static float Depth<TA, TB>(in TA a, in TB b, Vector3 u)
        where TA : struct, IConvex
        where TB : struct, IConvex =>
        Vector3.Dot(b.Support(u), u) - Vector3.Dot(a.Support(-u), u);

    /// <summary>Shortest push of A out of B along a direction in the z = 0 plane.</summary>
    public static PenetrationResult InPlane<TA, TB>(in TA a, in TB b)
        where TA : struct, IConvex
        where TB : struct, IConvex
    {
        double bestAngle = 0.0;
        float best = float.PositiveInfinity;
        for (int k = 0; k < PlaneSamples; k++)
        {
            double angle = 2.0 * Math.PI * k / PlaneSamples;
            float d = Depth(a, b, Planar(angle));
            if (d < best)
            {
                best = d;
                bestAngle = angle;
            }
        }

        // Local refinement: halve a bracketing step around the best sample (depth(u) is continuous in the angle).
        double step = Math.PI / PlaneSamples;
        for (int pass = 0; pass < RefinePasses; pass++)
        {
            float left = Depth(a, b, Planar(bestAngle - step));
            float right = Depth(a, b, Planar(bestAngle + step));
            if (left < best && left <= right)
            {
                best = left;
                bestAngle -= step;
            }
            else if (right < best)
            {
                best = right;
                bestAngle += step;
            }
            else
            {
                step *= 0.5;
            }
        }

        return Result(a, b, Planar(bestAngle), best);
    }

    /// <summary>Shortest push of A out of B over all directions.</summary>
    public static PenetrationResult InSpace<TA, TB>(in TA a, in TB b)
        where TA : struct, IConvex
        where TB : struct, IConvex
    {
        Vector3 bestU = Vector3.UnitX;
        float best = float.PositiveInfinity;
        // Fibonacci sphere: near-uniform directions without clustering at the poles.
        double golden = Math.PI * (3.0 - Math.Sqrt(5.0));
        for (int k = 0; k < SphereSamples; k++)
        {
            double z = 1.0 - (2.0 * k + 1.0) / SphereSamples;
            double r = Math.Sqrt(1.0 - z * z);
            double phi = golden * k;
            var u = new Vector3((float)(r * Math.Cos(phi)), (float)(r * Math.Sin(phi)), (float)z);
            float d = Depth(a, b, u);
            if (d < best)
            {
                best = d;
                bestU = u;
            }
        }

        // Local refinement: try tilting toward each of two tangent axes, halving the tilt when neither helps.
        Vector3 t1 = Vector3.Normalize(Vector3.Cross(bestU, MathF.Abs(bestU.X) < 0.9f ? Vector3.UnitX : Vector3.UnitY));
        Vector3 t2 = Vector3.Cross(bestU, t1);
        float tilt = 0.15f;
        for (int pass = 0; pass < 2 * RefinePasses; pass++)
        {
            bool improved = false;
            for (int k = 0; k < 4; k++)
            {
                Vector3 axis = (k & 1) == 0 ? t1 : t2;
                float sign = k < 2 ? 1f : -1f;
                Vector3 u = Vector3.Normalize(bestU + sign * tilt * axis);
                float d = Depth(a, b, u);
                if (d < best)
                {
                    best = d;
                    bestU = u;
                    improved = true;
                }
            }

            if (!improved)
            {
                tilt *= 0.5f;
            }

            t1 = Vector3.Normalize(Vector3.Cross(bestU, MathF.Abs(bestU.X) < 0.9f ? Vector3.UnitX : Vector3.UnitY));
            t2 = Vector3.Cross(bestU, t1);
        }

        return Result(a, b, bestU, best);
    }

    private static Vector3 Planar(double angle) => new((float)Math.Cos(angle), (float)Math.Sin(angle), 0f);

    private static PenetrationResult Result<TA, TB>(in TA a, in TB b, Vector3 u, float depth)
        where TA : struct, IConvex
        where TB : struct, IConvex
    {
        Vector3 deepest = a.Support(-u);
        return new PenetrationResult
        {
            Depth = MathF.Max(depth, 0f),
            Normal = u,
            PointA = deepest,
            PointB = deepest + MathF.Max(depth, 0f) * u,
            Converged = true,
        };
    }
}
