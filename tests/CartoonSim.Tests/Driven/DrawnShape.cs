using System;
using System.Numerics;
using CartoonSim.Shapes;

namespace CartoonSim.Tests.Driven;

/// <summary>Measures a published pose the way a renderer draws it (<see cref="BodyPose.Matrix"/> applied to the rest shape).</summary>
internal static class DrawnShape
{
    /// <summary>The lowest extent of the drawn shape along unit <paramref name="n"/>: min over its points of n·x.</summary>
    public static float Lowest(in BodyPose pose, in ShapeDef shape, Vector3 n)
    {
        Matrix4x4 m = pose.Matrix;
        switch (shape.Kind)
        {
            case ShapeKind.Sphere:
            {
                // The image of a sphere under x -> M x + c has support c·n + r |Mᵀn| (rows of the row-vector matrix are M's columns).
                var mt = new Vector3(
                    m.M11 * n.X + m.M12 * n.Y + m.M13 * n.Z,
                    m.M21 * n.X + m.M22 * n.Y + m.M23 * n.Z,
                    m.M31 * n.X + m.M32 * n.Y + m.M33 * n.Z);
                return Vector3.Dot(pose.Center, n) - shape.Radius * mt.Length();
            }

            case ShapeKind.Box:
            {
                float lowest = float.PositiveInfinity;
                Vector3 h = shape.HalfExtents;
                for (int k = 0; k < 8; k++)
                {
                    var corner = new Vector3((k & 1) == 0 ? -h.X : h.X, (k & 2) == 0 ? -h.Y : h.Y, (k & 4) == 0 ? -h.Z : h.Z);
                    lowest = MathF.Min(lowest, Vector3.Dot(Vector3.Transform(corner, m), n));
                }

                return lowest;
            }

            default:
                throw new ArgumentException($"no exact measure for {shape.Kind}", nameof(shape));
        }
    }
}
