using System;
using System.Numerics;
using CartoonSim.Shapes;

namespace CartoonSim.Scenes.Tests.BodyBodyScenes;

/// <summary>
/// How deep two drawn body poses overlap: the smallest value over unit directions d of
/// <c>h_A(d) + h_B(-d)</c>, the support function of the Minkowski difference A - B. It is positive by the penetration
/// depth when the shapes overlap and not positive when a plane separates them. The supports are exact for spheres,
/// boxes and analytic cylinders under the pose's affine matrix (<see cref="BodyPose.Matrix"/>, the one drawn).
/// </summary>
internal static class OverlapDepth
{
    /// <summary>Penetration depth (m) of the two poses, or a value &lt;= 0 when they are apart.</summary>
    public static double Of(in BodyPose a, ShapeDef shapeA, in BodyPose b, ShapeDef shapeB) => Of(a.Matrix, shapeA, b.Matrix, shapeB);

    /// <summary>Penetration depth (m) of two shapes under row-vector affine matrices (rest-shape vertex times matrix), or a value &lt;= 0 when they are apart.</summary>
    public static double Of(Matrix4x4 ma, ShapeDef shapeA, Matrix4x4 mb, ShapeDef shapeB)
    {
        Vector3 between = mb.Translation - ma.Translation;
        Vector3 d = between.LengthSquared() > 1e-12f ? Vector3.Normalize(between) : Vector3.UnitY;
        double best = Gap(ma, shapeA, mb, shapeB, d);

        // Pattern search on the sphere of directions from the centre line, halving the step to 1e-5 rad.
        for (float step = 0.3f; step > 1e-5f; step *= 0.5f)
        {
            bool improved = true;
            while (improved)
            {
                improved = false;
                (Vector3 u, Vector3 v) = Tangents(d);
                foreach ((float du, float dv) in (ReadOnlySpan<(float, float)>)[(1, 0), (-1, 0), (0, 1), (0, -1)])
                {
                    Vector3 candidate = Vector3.Normalize(d + (step * ((du * u) + (dv * v))));
                    double gap = Gap(ma, shapeA, mb, shapeB, candidate);
                    if (gap < best)
                    {
                        best = gap;
                        d = candidate;
                        improved = true;
                    }
                }
            }
        }

        return best;
    }

    /// <summary>Support of a shape under a row-vector affine matrix, along world direction <paramref name="d"/>.</summary>
    public static double Support(Matrix4x4 m, ShapeDef shape, Vector3 d)
    {
        // world = local * L + T, so d . world = d . T + local . (L d).
        var u = new Vector3(
            (m.M11 * d.X) + (m.M12 * d.Y) + (m.M13 * d.Z),
            (m.M21 * d.X) + (m.M22 * d.Y) + (m.M23 * d.Z),
            (m.M31 * d.X) + (m.M32 * d.Y) + (m.M33 * d.Z));
        double local = shape.Kind switch
        {
            ShapeKind.Sphere => shape.Radius * (double)u.Length(),
            ShapeKind.Box => (shape.HalfExtents.X * Math.Abs((double)u.X)) + (shape.HalfExtents.Y * Math.Abs((double)u.Y)) + (shape.HalfExtents.Z * Math.Abs((double)u.Z)),
            ShapeKind.Cylinder when shape.Sides == 0 => (shape.HalfLength * Math.Abs((double)u.X)) + (shape.Radius * Math.Sqrt(((double)u.Y * u.Y) + ((double)u.Z * u.Z))),
            _ => throw new ArgumentException($"no exact support for {shape.Kind}", nameof(shape)),
        };
        return Vector3.Dot(d, m.Translation) + local;
    }

    private static double Gap(Matrix4x4 ma, ShapeDef a, Matrix4x4 mb, ShapeDef b, Vector3 d) =>
        Support(ma, a, d) + Support(mb, b, -d);

    private static (Vector3 U, Vector3 V) Tangents(Vector3 d)
    {
        Vector3 helper = MathF.Abs(d.X) < 0.9f ? Vector3.UnitX : Vector3.UnitY;
        Vector3 u = Vector3.Normalize(Vector3.Cross(d, helper));
        return (u, Vector3.Cross(d, u));
    }
}
