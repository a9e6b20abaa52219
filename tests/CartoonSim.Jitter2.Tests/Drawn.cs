using System;
using System.Numerics;
using CartoonSim.Shapes;

namespace CartoonSim.Jitter2.Tests;

/// <summary>Exact lowest extents of drawn poses (<see cref="BodyPose.Matrix"/> applied to the rest shape).</summary>
internal static class Drawn
{
    /// <summary>min over the drawn shape's points x of n·x, for spheres, boxes and round cylinders.</summary>
    public static float Lowest(in BodyPose pose, in ShapeDef shape, Vector3 n)
    {
        Matrix4x4 m = pose.Matrix;
        // Mᵀn: the direction in the rest shape's frame (the rows of the row-vector matrix are the images of the local axes).
        var d = new Vector3(
            m.M11 * n.X + m.M12 * n.Y + m.M13 * n.Z,
            m.M21 * n.X + m.M22 * n.Y + m.M23 * n.Z,
            m.M31 * n.X + m.M32 * n.Y + m.M33 * n.Z);
        float reach = shape.Kind switch
        {
            ShapeKind.Sphere => shape.Radius * d.Length(),
            ShapeKind.Box => MathF.Abs(d.X) * shape.HalfExtents.X + MathF.Abs(d.Y) * shape.HalfExtents.Y + MathF.Abs(d.Z) * shape.HalfExtents.Z,
            ShapeKind.Cylinder => MathF.Abs(d.X) * shape.HalfLength + shape.Radius * MathF.Sqrt(d.Y * d.Y + d.Z * d.Z),
            _ => throw new ArgumentException($"no exact measure for {shape.Kind}", nameof(shape)),
        };
        return Vector3.Dot(pose.Center, n) - reach;
    }
}
