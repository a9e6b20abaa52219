using System;
using System.Numerics;
using CartoonSim.Shapes;

namespace CartoonSim.Geometry;

/// <summary>Support functions and extents of body shapes in their local frame (temporary minimal version).</summary>
internal static class ShapeSupport
{
    public static Vector3 Support(in ShapeDef shape, Vector3 d)
    {
        switch (shape.Kind)
        {
            case ShapeKind.Sphere:
            {
                float len = d.Length();
                return len > 0f ? d * (shape.Radius / len) : new Vector3(shape.Radius, 0f, 0f);
            }

            case ShapeKind.Box:
                return new Vector3(d.X >= 0f ? shape.HalfExtents.X : -shape.HalfExtents.X, d.Y >= 0f ? shape.HalfExtents.Y : -shape.HalfExtents.Y, d.Z >= 0f ? shape.HalfExtents.Z : -shape.HalfExtents.Z);
            case ShapeKind.Cylinder:
            {
                float lateral = MathF.Sqrt(d.Y * d.Y + d.Z * d.Z);
                float x = d.X >= 0f ? shape.HalfLength : -shape.HalfLength;
                return lateral > 0f ? new Vector3(x, d.Y * shape.Radius / lateral, d.Z * shape.Radius / lateral) : new Vector3(x, shape.Radius, 0f);
            }

            default:
                throw new NotSupportedException();
        }
    }

    /// <summary>Support point in world space of the shape mapped by <paramref name="pose"/>: M support(M^T d) + T.</summary>
    public static Vector3 SupportWorld(in ShapeDef shape, in Affine pose, Vector3 d) => pose.Transform(Support(shape, pose.TransposeMultiply(d)));

    public static float PrincipalExtent(in ShapeDef shape) => shape.Kind switch
    {
        ShapeKind.Sphere => 2f * shape.Radius,
        ShapeKind.Box => 2f * shape.HalfExtents.X,
        ShapeKind.Cylinder => 2f * shape.HalfLength,
        _ => throw new NotSupportedException(),
    };

    public static float BoundingRadius(in ShapeDef shape) => shape.Kind switch
    {
        ShapeKind.Sphere => shape.Radius,
        ShapeKind.Box => shape.HalfExtents.Length(),
        ShapeKind.Cylinder => MathF.Sqrt(shape.Radius * shape.Radius + shape.HalfLength * shape.HalfLength),
        _ => throw new NotSupportedException(),
    };
}
