using System;
using System.Numerics;

namespace CartoonSim.Geometry;

/// <summary>
/// The shortest translation δ that satisfies a few plane constraints nₖ·δ ≥ bₖ (push a body out of the planes it
/// penetrates, by bₖ > 0, without pushing it into those it clears by −bₖ), optionally within a subspace orthogonal to
/// up to two locked unit directions. Exact for the handful of constraints a pending-contact queue holds: the minimum of
/// |δ|² under linear constraints is the feasible candidate δ = Σ λⱼ aⱼ with λ ≥ 0 over some active set, and every active
/// set of up to the subspace's dimension is tried (at most 4 + 6 + 4 small solves for four planes, 9 + 36 + 84 for nine:
/// a full pending queue and the primary). Deterministic.
/// </summary>
internal static class MinimalPush
{
    /// <summary>Most constraints accepted: a full pending queue (eight) and the primary.</summary>
    public const int MaxConstraints = 9;

    /// <summary>
    /// Solves for δ. <paramref name="normals"/> are unit plane normals, <paramref name="depths"/> the bₖ. Locked directions
    /// (unit; <see cref="Vector3.Zero"/> when unused) are excluded from δ. Returns false when no
    /// translation in the subspace satisfies every constraint.
    /// </summary>
    public static bool Solve(ReadOnlySpan<Vector3> normals, ReadOnlySpan<float> depths, Vector3 lock0, Vector3 lock1, out Vector3 push)
    {
        int m = normals.Length;
        if (m > MaxConstraints || depths.Length != m)
        {
            throw new ArgumentException($"At most {MaxConstraints} constraints, one depth each.", nameof(normals));
        }

        if (lock0 == Vector3.Zero)
        {
            (lock0, lock1) = (lock1, lock0);
        }

        if (lock1 != Vector3.Zero)
        {
            // Orthonormal locks: a second one nearly along the first adds nothing.
            lock1 -= Vector3.Dot(lock1, lock0) * lock0;
            float length = lock1.Length();
            lock1 = length > 1e-3f ? lock1 / length : Vector3.Zero;
        }

        int dims = 3 - (lock0 == Vector3.Zero ? 0 : 1) - (lock1 == Vector3.Zero ? 0 : 1);
        Span<Vector3> a = stackalloc Vector3[MaxConstraints];
        float scale = 0f;
        bool anyPositive = false;
        for (int k = 0; k < m; k++)
        {
            // The part of each normal in the subspace: a translation there changes n·δ exactly as a·δ.
            Vector3 n = normals[k];
            n -= Vector3.Dot(n, lock0) * lock0;
            n -= Vector3.Dot(n, lock1) * lock1;
            a[k] = n;
            scale = MathF.Max(scale, MathF.Abs(depths[k]));
            anyPositive |= depths[k] > 0f;
        }

        push = Vector3.Zero;
        if (!anyPositive)
        {
            return true;
        }

        float slack = 1e-6f * scale + 1e-9f;
        float best = float.PositiveInfinity;
        Vector3 bestPush = Vector3.Zero;
        // Active sets of one, two and three constraints (never more than the subspace has dimensions).
        for (int i = 0; i < m; i++)
        {
            Consider(a, depths, m, slack, i, -1, -1, ref best, ref bestPush);
            if (dims < 2)
            {
                continue;
            }

            for (int j = i + 1; j < m; j++)
            {
                Consider(a, depths, m, slack, i, j, -1, ref best, ref bestPush);
                if (dims < 3)
                {
                    continue;
                }

                for (int k = j + 1; k < m; k++)
                {
                    Consider(a, depths, m, slack, i, j, k, ref best, ref bestPush);
                }
            }
        }

        push = bestPush;
        return best < float.PositiveInfinity;
    }

    private static void Consider(ReadOnlySpan<Vector3> a, ReadOnlySpan<float> b, int m, float slack, int i, int j, int k, ref float best, ref Vector3 bestPush)
    {
        Vector3 delta;
        // The size of the terms δ is summed from: a·δ carries their round-off, not δ's own (λ₁a₁ + λ₂a₂ for two planes
        // nearly facing each other is a short δ from two long terms).
        float terms;
        if (j < 0)
        {
            float g = a[i].LengthSquared();
            if (!(g > 1e-12f) || !(b[i] > 0f))
            {
                return;
            }

            delta = (b[i] / g) * a[i];
            terms = delta.Length();
        }
        else if (k < 0)
        {
            float g11 = a[i].LengthSquared(), g12 = Vector3.Dot(a[i], a[j]), g22 = a[j].LengthSquared();
            float det = g11 * g22 - g12 * g12;
            // det / (g11 g22) is the squared sine between the two, and its float round-off is a few 1e-7: a cut below that
            // took two normals locked onto one line for a pair, whose huge multipliers cancelled to round-off (1/64 m
            // steps) that the tolerance, grown with them, let through (soak world fAQGTXm-dm62; Geometry/MinimalPushTests).
            // Under a sine of 2e-3 a pair's vertex lies hundreds of depths out; the single planes are still considered.
            if (!(det > 4e-6f * g11 * g22))
            {
                return;
            }

            float l1 = (b[i] * g22 - b[j] * g12) / det;
            float l2 = (b[j] * g11 - b[i] * g12) / det;
            if (l1 < 0f || l2 < 0f)
            {
                return;
            }

            delta = l1 * a[i] + l2 * a[j];
            terms = l1 * MathF.Sqrt(g11) + l2 * MathF.Sqrt(g22);
        }
        else
        {
            // Three independent constraints in 3D: δ is the point where all three planes meet.
            Vector3 c12 = Vector3.Cross(a[i], a[j]), c23 = Vector3.Cross(a[j], a[k]), c31 = Vector3.Cross(a[k], a[i]);
            float det = Vector3.Dot(a[i], c23);
            float norm = a[i].Length() * a[j].Length() * a[k].Length();
            if (!(MathF.Abs(det) > 1e-5f * norm))
            {
                return;
            }

            delta = (b[i] * c23 + b[j] * c31 + b[k] * c12) / det;
            if (!MultipliersNonNegative(a[i], a[j], a[k], delta))
            {
                return;
            }

            terms = (MathF.Abs(b[i]) * c23.Length() + MathF.Abs(b[j]) * c31.Length() + MathF.Abs(b[k]) * c12.Length()) / MathF.Abs(det);
        }

        float size = delta.LengthSquared();
        if (!(size < best))
        {
            return;
        }

        // Each constraint is checked within the round-off of the depths and of the terms (8 float epsilons of each): with
        // the depths' alone, a wedge 12.6 degrees wide rejected the exact push out of one plane along the other (the terms
        // 1.2 m for a 0.27 m push, a·δ off by 1.5e-7 where the slack was 6e-8), so a body squashing there was served as
        // squeezed, 5.6 cm into the hull past the wedge's tip (soak world 1YYFb8hT2FS2; Geometry/MinimalPushTests).
        float tolerance = slack + 1e-6f * terms;
        for (int q = 0; q < m; q++)
        {
            if (Vector3.Dot(a[q], delta) < b[q] - tolerance)
            {
                return;
            }
        }

        best = size;
        bestPush = delta;
    }

    /// <summary>True when <paramref name="delta"/> = λ₁a₁ + λ₂a₂ + λ₃a₃ with every λ ≥ 0.</summary>
    private static bool MultipliersNonNegative(Vector3 a1, Vector3 a2, Vector3 a3, Vector3 delta)
    {
        // Cramer's rule on [a1 a2 a3] λ = δ.
        float det = Vector3.Dot(a1, Vector3.Cross(a2, a3));
        float l1 = Vector3.Dot(delta, Vector3.Cross(a2, a3)) / det;
        float l2 = Vector3.Dot(a1, Vector3.Cross(delta, a3)) / det;
        float l3 = Vector3.Dot(a1, Vector3.Cross(a2, delta)) / det;
        return l1 >= 0f && l2 >= 0f && l3 >= 0f;
    }
}
