using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using CartoonSim.Collision;
using CartoonSim.Shapes;

namespace CartoonSim.Geometry;

/// <summary>An axis-aligned bounding box in world space; valid when Min &lt;= Max component-wise.</summary>
internal struct Aabb
{
    /// <summary>Lower corner.</summary>
    public Vector3 Min;
    /// <summary>Upper corner.</summary>
    public Vector3 Max;

    /// <summary>Creates a box from its corners.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public Aabb(Vector3 min, Vector3 max)
    {
        Min = min;
        Max = max;
    }

    /// <summary>Centre of the box.</summary>
    public readonly Vector3 Center => 0.5f * (Min + Max);

    /// <summary>Half of the box's size along each axis.</summary>
    public readonly Vector3 HalfExtents => 0.5f * (Max - Min);

    /// <summary>The smallest box containing both.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Aabb Union(in Aabb a, in Aabb b) => new(Vector3.Min(a.Min, b.Min), Vector3.Max(a.Max, b.Max));

    /// <summary>True when <paramref name="other"/> lies inside this box (boundary included).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public readonly bool Contains(in Aabb other) =>
        Min.X <= other.Min.X && Min.Y <= other.Min.Y && Min.Z <= other.Min.Z &&
        other.Max.X <= Max.X && other.Max.Y <= Max.Y && other.Max.Z <= Max.Z;

    /// <summary>True when the boxes share at least one point (touching counts).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public readonly bool Overlaps(in Aabb other) =>
        Min.X <= other.Max.X && other.Min.X <= Max.X &&
        Min.Y <= other.Max.Y && other.Min.Y <= Max.Y &&
        Min.Z <= other.Max.Z && other.Min.Z <= Max.Z;

    /// <summary>This box grown by <paramref name="margin"/> on every side.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public readonly Aabb Expand(float margin) => new(Min - new Vector3(margin), Max + new Vector3(margin));

    /// <summary>Sum of the edge lengths / 4 (x + y + z): a cheap, monotone size measure.</summary>
    public readonly float Perimeter
    {
        get
        {
            Vector3 e = Max - Min;
            return e.X + e.Y + e.Z;
        }
    }

    /// <summary>Surface area, the cost measure of the tree's insertion heuristic.</summary>
    public readonly float SurfaceArea
    {
        get
        {
            Vector3 e = Max - Min;
            return 2f * (e.X * e.Y + e.Y * e.Z + e.Z * e.X);
        }
    }

    /// <summary>True when every coordinate is finite and Min &lt;= Max.</summary>
    public readonly bool IsValid =>
        float.IsFinite(Min.X) && float.IsFinite(Min.Y) && float.IsFinite(Min.Z) &&
        float.IsFinite(Max.X) && float.IsFinite(Max.Y) && float.IsFinite(Max.Z) &&
        Min.X <= Max.X && Min.Y <= Max.Y && Min.Z <= Max.Z;

    /// <summary>Exact AABB of <paramref name="shape"/> under <paramref name="pose"/>, from 6 support queries.</summary>
    public static Aabb OfMapped(in ShapeDef shape, in Affine pose)
    {
        // The world-axis direction e_i pulls back to M^T e_i = row i of M.
        Vector3 rowX = new(pose.X.X, pose.Y.X, pose.Z.X);
        Vector3 rowY = new(pose.X.Y, pose.Y.Y, pose.Z.Y);
        Vector3 rowZ = new(pose.X.Z, pose.Y.Z, pose.Z.Z);
        Vector3 t = pose.T;
        float maxX = Vector3.Dot(rowX, ShapeSupport.Support(shape, rowX));
        float minX = Vector3.Dot(rowX, ShapeSupport.Support(shape, -rowX));
        float maxY = Vector3.Dot(rowY, ShapeSupport.Support(shape, rowY));
        float minY = Vector3.Dot(rowY, ShapeSupport.Support(shape, -rowY));
        float maxZ = Vector3.Dot(rowZ, ShapeSupport.Support(shape, rowZ));
        float minZ = Vector3.Dot(rowZ, ShapeSupport.Support(shape, -rowZ));
        return new Aabb(new Vector3(minX, minY, minZ) + t, new Vector3(maxX, maxY, maxZ) + t);
    }

    /// <summary>Exact AABB of any convex set, from 6 world-space support queries.</summary>
    public static Aabb Of<T>(in T convex) where T : struct, IConvex
    {
        float maxX = convex.Support(Vector3.UnitX).X;
        float minX = convex.Support(-Vector3.UnitX).X;
        float maxY = convex.Support(Vector3.UnitY).Y;
        float minY = convex.Support(-Vector3.UnitY).Y;
        float maxZ = convex.Support(Vector3.UnitZ).Z;
        float minZ = convex.Support(-Vector3.UnitZ).Z;
        return new Aabb(new Vector3(minX, minY, minZ), new Vector3(maxX, maxY, maxZ));
    }

    /// <inheritdoc />
    public override readonly string ToString() => FormattableString.Invariant($"[{Min} .. {Max}]");
}
