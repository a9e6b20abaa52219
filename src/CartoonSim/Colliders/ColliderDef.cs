using System;
using System.Numerics;
using CartoonSim.Geometry;

namespace CartoonSim.Colliders;

/// <summary>
/// Everything needed to add a static or kinematic collider. Use a factory (<see cref="HalfSpace"/>, <c>Box</c>,
/// <see cref="ConvexHull"/>); colliders do not deform.
/// </summary>
public struct ColliderDef
{
    /// <summary>Shape kind.</summary>
    public ColliderKind Kind { get; private set; }

    /// <summary>Half-space: a point on the plane; box and hull: the centre (m).</summary>
    public Vector3 Position { get; set; }

    /// <summary>Box and hull orientation (ignored for half-spaces, which use <see cref="Normal"/>).</summary>
    public Quaternion Orientation { get; set; }

    /// <summary>Half-space: unit outward normal (pointing out of the solid).</summary>
    public Vector3 Normal { get; private set; }

    /// <summary>Box half extents (m).</summary>
    public Vector3 HalfExtents { get; private set; }

    /// <summary>Hull shape (local to <see cref="Position"/>/<see cref="Orientation"/>).</summary>
    public ConvexHull? Hull { get; private set; }

    /// <summary>True for a collider the game moves every frame (see <see cref="CartoonWorld.MoveKinematic(ColliderId, Vector3)"/> or <see cref="CartoonWorld.SetKinematicVelocity"/>).</summary>
    public bool IsKinematic { get; set; }

    /// <summary>A value the game can use to find its own object from a collider.</summary>
    public int UserTag { get; set; }

    /// <summary>Which bodies this collider touches (the factories set <see cref="CollisionFilter.Default"/>: every body).</summary>
    public CollisionFilter Filter { get; set; }

    /// <summary>A half-space whose surface passes through <paramref name="point"/> with outward unit <paramref name="normal"/>.</summary>
    public static ColliderDef HalfSpace(Vector3 normal, Vector3 point)
    {
        Validate.Finite(normal, nameof(normal));
        Validate.Finite(point, nameof(point));
        // Scale by the largest component first, so huge or tiny (but non-zero) normals normalise without overflow.
        float largest = MathF.Max(MathF.Abs(normal.X), MathF.Max(MathF.Abs(normal.Y), MathF.Abs(normal.Z)));
        if (!(largest > 0f))
        {
            throw new ArgumentOutOfRangeException(nameof(normal), normal, "normal must be a non-zero vector.");
        }

        Vector3 scaled = normal / largest;
        Vector3 unit = scaled / scaled.Length();
        return new ColliderDef { Kind = ColliderKind.HalfSpace, Normal = unit, Position = point, Orientation = Quaternion.Identity, Filter = CollisionFilter.Default };
    }

    /// <summary>A floor: the half-space below height <paramref name="height"/> on the Y axis.</summary>
    public static ColliderDef Floor(float height = 0f)
    {
        Validate.Finite(height, nameof(height));
        return HalfSpace(Vector3.UnitY, new Vector3(0f, height, 0f));
    }

    /// <summary>An oriented box with the given centre, half extents and orientation.</summary>
    public static ColliderDef Box(Vector3 center, Vector3 halfExtents, Quaternion orientation)
    {
        Validate.Finite(center, nameof(center));
        Validate.PositiveFinite(halfExtents, nameof(halfExtents));
        Validate.UnitQuaternion(orientation, nameof(orientation));
        return new ColliderDef { Kind = ColliderKind.Box, Position = center, HalfExtents = halfExtents, Orientation = Quaternion.Normalize(orientation), Filter = CollisionFilter.Default };
    }

    /// <summary>An axis-aligned box.</summary>
    public static ColliderDef Box(Vector3 center, Vector3 halfExtents) => Box(center, halfExtents, Quaternion.Identity);

    /// <summary>The convex hull of <paramref name="points"/> (local), placed at <paramref name="position"/>.</summary>
    public static ColliderDef ConvexHull(ReadOnlySpan<Vector3> points, Vector3 position, Quaternion orientation)
    {
        Validate.Finite(position, nameof(position));
        Validate.UnitQuaternion(orientation, nameof(orientation));
        var hull = Geometry.ConvexHull.Build(points);
        return new ColliderDef { Kind = ColliderKind.Hull, Position = position, Orientation = Quaternion.Normalize(orientation), Hull = hull, Filter = CollisionFilter.Default };
    }

    internal readonly void ThrowIfInvalid(string name)
    {
        Validate.Finite(Position, name + ".Position");
        if (Kind == ColliderKind.HalfSpace)
        {
            Validate.UnitVector(Normal, name + ".Normal");
            if (Normal == Vector3.Zero)
            {
                throw new ArgumentException($"{name} was not made by a ColliderDef factory.", name);
            }
        }
        else
        {
            Validate.UnitQuaternion(Orientation, name + ".Orientation");
            if (Kind == ColliderKind.Box)
            {
                Validate.PositiveFinite(HalfExtents, name + ".HalfExtents");
            }
            else if (Hull is null)
            {
                throw new ArgumentException($"{name}.Hull must be set (use ColliderDef.ConvexHull).", name);
            }
        }
    }
}
