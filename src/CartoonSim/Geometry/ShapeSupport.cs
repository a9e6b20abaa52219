using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using CartoonSim.Shapes;

namespace CartoonSim.Geometry;

/// <summary>
/// Support functions of the rest shapes in their LOCAL frame (local x = principal axis): each returns a point of the
/// shape maximising dot(point, d). A zero direction returns a valid point of the shape, never NaN.
/// </summary>
internal static class ShapeSupport
{
    // Directions shorter than this (squared) are treated as zero: normalising them would amplify noise.
    private const float ZeroDirectionSquared = 1e-30f;

    /// <summary>Support of the shape in local direction <paramref name="dLocal"/>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector3 Support(in ShapeDef shape, Vector3 dLocal)
    {
        switch (shape.Kind)
        {
            case ShapeKind.Sphere:
                return Sphere(shape.Radius, dLocal);
            case ShapeKind.Box:
                return Box(shape.HalfExtents, dLocal);
            case ShapeKind.Cylinder:
                return shape.Sides == 0
                    ? Cylinder(shape.Radius, shape.HalfLength, dLocal)
                    : Prism(shape.Radius, shape.HalfLength, shape.Sides, dLocal);
            default:
                // Hull; a default ShapeDef has no hull and degenerates to the origin.
                return shape.Hull is { } hull ? hull.Support(dLocal) : Vector3.Zero;
        }
    }

    /// <summary>Sphere of <paramref name="radius"/> about the origin.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector3 Sphere(float radius, Vector3 d)
    {
        float lengthSquared = d.LengthSquared();
        if (lengthSquared < ZeroDirectionSquared)
        {
            return new Vector3(radius, 0f, 0f);
        }

        return d * (radius / MathF.Sqrt(lengthSquared));
    }

    /// <summary>Axis-aligned box with <paramref name="halfExtents"/> about the origin; ties pick the + corner.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector3 Box(Vector3 halfExtents, Vector3 d) => new(
        d.X >= 0f ? halfExtents.X : -halfExtents.X,
        d.Y >= 0f ? halfExtents.Y : -halfExtents.Y,
        d.Z >= 0f ? halfExtents.Z : -halfExtents.Z);

    /// <summary>Analytic cylinder with its axis along local x; a direction along the axis returns the cap centre.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector3 Cylinder(float radius, float halfLength, Vector3 d)
    {
        float x = d.X >= 0f ? halfLength : -halfLength;
        float radialSquared = d.Y * d.Y + d.Z * d.Z;
        if (radialSquared < ZeroDirectionSquared)
        {
            return new Vector3(x, 0f, 0f);
        }

        float s = radius / MathF.Sqrt(radialSquared);
        return new Vector3(x, d.Y * s, d.Z * s);
    }

    /// <summary>
    /// Regular n-sided prism along local x: vertices at (±halfLength, r cos(2πk/n), r sin(2πk/n)), so
    /// <paramref name="radius"/> is the circumradius.
    /// </summary>
    public static Vector3 Prism(float radius, float halfLength, int sides, Vector3 d)
    {
        float x = d.X >= 0f ? halfLength : -halfLength;
        float phi = MathF.Atan2(d.Z, d.Y); // atan2(0, 0) = 0: vertex 0, still a valid point
        float theta = PrismVertexAngle(phi, 2f * MathF.PI / sides, sides);
        return new Vector3(x, radius * MathF.Cos(theta), radius * MathF.Sin(theta));
    }

    /// <summary>The angle θk = k·step of the prism vertex nearest the direction angle <paramref name="phi"/>.</summary>
    private static float PrismVertexAngle(float phi, float step, int sides)
    {
        // cos(θk - φ) is largest for the vertex angle nearest the direction's angle φ.
        int k = (int)MathF.Round(phi / step);
        k %= sides;
        if (k < 0)
        {
            k += sides;
        }

        return k * step;
    }

    /// <summary>Support point in world space of the shape mapped by <paramref name="pose"/>: M support(M^T d) + T.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector3 SupportWorld(in ShapeDef shape, in Affine pose, Vector3 d) => pose.Transform(Support(shape, pose.TransposeMultiply(d)));

    /// <summary>The full length of the undeformed body along local x (the paper's l).</summary>
    public static float PrincipalExtent(in ShapeDef shape) => shape.Kind switch
    {
        ShapeKind.Sphere => 2f * shape.Radius,
        ShapeKind.Box => 2f * shape.HalfExtents.X,
        ShapeKind.Cylinder => 2f * shape.HalfLength,
        _ => shape.Hull is { } hull ? hull.LocalMax.X - hull.LocalMin.X : 0f,
    };

    /// <summary>Largest distance of a point of the shape from the local origin.</summary>
    public static float BoundingRadius(in ShapeDef shape) => shape.Kind switch
    {
        ShapeKind.Sphere => shape.Radius,
        ShapeKind.Box => shape.HalfExtents.Length(),
        ShapeKind.Cylinder => MathF.Sqrt(shape.HalfLength * shape.HalfLength + shape.Radius * shape.Radius),
        _ => shape.Hull?.BoundingRadius ?? 0f,
    };

    /// <summary>
    /// The middle of the shape's supporting feature in local direction <paramref name="dLocal"/>: for a face or an edge
    /// seen head-on (within float noise) its centre rather than whichever corner round-off picks, so a flat contact has
    /// one contact point whatever the noise; the support point itself otherwise.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector3 SupportPatch(in ShapeDef shape, Vector3 dLocal)
    {
        // A sphere has no face or edge: its patch is its support point, whatever the direction's length (the general
        // path below comes to the same Sphere call on every branch). Inline, so the time-of-impact distance to a
        // half-space, which asks for it at every evaluation, pays neither the call nor the length's square root.
        if (shape.Kind == ShapeKind.Sphere)
        {
            return Sphere(shape.Radius, dLocal);
        }

        return FeatureSupportPatch(shape, dLocal);
    }

    /// <summary><see cref="SupportPatch"/> of a shape that is not a sphere.</summary>
    private static Vector3 FeatureSupportPatch(in ShapeDef shape, Vector3 dLocal)
    {
        float length = dLocal.Length();
        if (!(length > 0f))
        {
            return Support(shape, dLocal);
        }

        float radius = BoundingRadius(shape);
        float slack = 1e-6f * radius * length;
        switch (shape.Kind)
        {
            case ShapeKind.Box:
            {
                Vector3 h = shape.HalfExtents;
                Vector3 p = Box(h, dLocal);
                for (int k = 0; k < 3; k++)
                {
                    if (MathF.Abs(dLocal[k]) * h[k] <= slack)
                    {
                        p[k] = 0f;
                    }
                }

                return p;
            }

            case ShapeKind.Cylinder when shape.Sides > 0:
                return PrismPatch(shape.Radius, shape.HalfLength, shape.Sides, dLocal, slack);
            case ShapeKind.Cylinder:
            {
                Vector3 p = Support(shape, dLocal);
                if (MathF.Abs(dLocal.X) * shape.HalfLength <= slack)
                {
                    // Seen side-on: the contact is a line along the cylinder; its middle.
                    p.X = 0f;
                }
                else if (MathF.Sqrt(dLocal.Y * dLocal.Y + dLocal.Z * dLocal.Z) * shape.Radius <= slack)
                {
                    p.Y = 0f;
                    p.Z = 0f;
                }

                return p;
            }

            case ShapeKind.Hull when shape.Hull is { } hull:
                return hull.SupportPatch(dLocal, slack);
            default:
                return Support(shape, dLocal);
        }
    }

    /// <summary>
    /// <see cref="SupportPatch"/> of a regular prism (<see cref="Prism"/>): a cap's edge or a side face seen head-on (its two
    /// vertices within <paramref name="slack"/> of each other along <paramref name="d"/>) gives the edge's middle, a
    /// direction across the axis the side's middle, a direction along it the cap's centre.
    /// </summary>
    private static Vector3 PrismPatch(float radius, float halfLength, int sides, Vector3 d, float slack)
    {
        float step = 2f * MathF.PI / sides;
        float phi = MathF.Atan2(d.Z, d.Y);
        float theta = PrismVertexAngle(phi, step, sides);
        Vector3 p = new(d.X >= 0f ? halfLength : -halfLength, radius * MathF.Cos(theta), radius * MathF.Sin(theta));
        if (MathF.Abs(d.X) * halfLength <= slack)
        {
            p.X = 0f;
        }

        float radial = MathF.Sqrt(d.Y * d.Y + d.Z * d.Z);
        if (radial * radius <= slack)
        {
            p.Y = 0f;
            p.Z = 0f;
            return p;
        }

        // The vertex next to the support one on the side of the direction: when the two are level along it (the direction
        // points at the edge between them within round-off), which of them wins is the sign of that round-off. A triangular
        // prism landing on a cap's edge had its contact at one end of the edge or the other with the pose's 1e-7 noise, and
        // the squash turned it about that end (steady soak world 7J9v9IUaEY_2: 1.2 mm apart at 30 and 60 Hz).
        float side = MathF.Sin(phi - theta) >= 0f ? 1f : -1f;
        float next = theta + side * step;
        float nextY = radius * MathF.Cos(next);
        float nextZ = radius * MathF.Sin(next);
        float gap = (p.Y - nextY) * d.Y + (p.Z - nextZ) * d.Z;
        if (gap <= slack)
        {
            p.Y = 0.5f * (p.Y + nextY);
            p.Z = 0.5f * (p.Z + nextZ);
        }

        return p;
    }

    /// <summary>The world point of <see cref="SupportPatch"/> under <paramref name="pose"/>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector3 SupportPatchWorld(in ShapeDef shape, in Affine pose, Vector3 d) => pose.Transform(SupportPatch(shape, pose.TransposeMultiply(d)));

    /// <summary>Volume of the rest shape (m³).</summary>
    public static float Volume(in ShapeDef shape) => shape.Kind switch
    {
        ShapeKind.Sphere => 4f / 3f * MathF.PI * shape.Radius * shape.Radius * shape.Radius,
        ShapeKind.Box => 8f * shape.HalfExtents.X * shape.HalfExtents.Y * shape.HalfExtents.Z,
        ShapeKind.Cylinder => 2f * shape.HalfLength * (shape.Sides == 0
            ? MathF.PI * shape.Radius * shape.Radius
            : 0.5f * shape.Sides * shape.Radius * shape.Radius * MathF.Sin(2f * MathF.PI / shape.Sides)),
        _ => shape.Hull?.Volume ?? 0f,
    };

    /// <summary>A point strictly inside the shape, in the local frame (the origin except for hulls).</summary>
    public static Vector3 InteriorPoint(in ShapeDef shape) =>
        shape.Kind == ShapeKind.Hull && shape.Hull is { } hull ? hull.Centroid : Vector3.Zero;
}
