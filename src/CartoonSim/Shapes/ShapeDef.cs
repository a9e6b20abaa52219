using System;
using System.Numerics;
using CartoonSim.Geometry;

namespace CartoonSim.Shapes;

/// <summary>
/// The undeformed (rest) shape of a body, in the body's deformation frame: local x is the principal axis
/// along which the body stretches and squashes. Create one with the static factories, which validate input.
/// </summary>
public readonly struct ShapeDef : IEquatable<ShapeDef>
{
    private ShapeDef(ShapeKind kind, float radius, Vector3 halfExtents, float halfLength, int sides, ConvexHull? hull)
    {
        Kind = kind;
        Radius = radius;
        HalfExtents = halfExtents;
        HalfLength = halfLength;
        Sides = sides;
        Hull = hull;
    }

    /// <summary>Which kind of shape this is.</summary>
    public ShapeKind Kind { get; }

    /// <summary>Sphere or cylinder radius in metres (0 for other kinds).</summary>
    public float Radius { get; }

    /// <summary>Box half extents in metres along local x, y, z (zero for other kinds).</summary>
    public Vector3 HalfExtents { get; }

    /// <summary>Cylinder half length along local x (the principal axis) in metres.</summary>
    public float HalfLength { get; }

    /// <summary>Cylinder side count: 0 for an analytic cylinder, otherwise the prism's side count (>= 3).</summary>
    public int Sides { get; }

    /// <summary>The computed convex hull, for <see cref="ShapeKind.Hull"/>; null otherwise.</summary>
    public ConvexHull? Hull { get; }

    /// <summary>True when this value was made by a factory (the default value is not a valid shape).</summary>
    public bool IsValid => Kind == ShapeKind.Hull ? Hull is not null : (Radius > 0f || HalfExtents.X > 0f);

    /// <summary>A unit sphere, the default body shape.</summary>
    public static ShapeDef UnitSphere => Sphere(0.5f);

    /// <summary>A sphere of the given radius (metres, finite, &gt; 0).</summary>
    public static ShapeDef Sphere(float radius)
    {
        Validate.PositiveFinite(radius, nameof(radius));
        return new ShapeDef(ShapeKind.Sphere, radius, Vector3.Zero, 0f, 0, null);
    }

    /// <summary>A box with the given half extents (metres, each finite and &gt; 0).</summary>
    public static ShapeDef Box(Vector3 halfExtents)
    {
        Validate.PositiveFinite(halfExtents, nameof(halfExtents));
        return new ShapeDef(ShapeKind.Box, 0f, halfExtents, 0f, 0, null);
    }

    /// <summary>
    /// A cylinder with its axis along the principal (local x) axis. <paramref name="sides"/> = 0 gives an analytic
    /// cylinder; 3..256 gives an n-sided prism.
    /// </summary>
    public static ShapeDef Cylinder(float radius, float halfLength, int sides = 0)
    {
        Validate.PositiveFinite(radius, nameof(radius));
        Validate.PositiveFinite(halfLength, nameof(halfLength));
        if (sides != 0 && (sides < 3 || sides > 256))
        {
            throw new ArgumentOutOfRangeException(nameof(sides), sides, "sides must be 0 (analytic) or in [3, 256].");
        }

        return new ShapeDef(ShapeKind.Cylinder, radius, Vector3.Zero, halfLength, sides, null);
    }

    /// <summary>The convex hull of a point cloud (body-local, centred where the body's centre should be).</summary>
    /// <exception cref="ArgumentException">Fewer than 4 points, non-finite points, or all points (nearly) coplanar.</exception>
    public static ShapeDef ConvexHull(ReadOnlySpan<Vector3> points)
    {
        var hull = Geometry.ConvexHull.Build(points);
        return new ShapeDef(ShapeKind.Hull, 0f, Vector3.Zero, 0f, 0, hull);
    }

    /// <summary>Wraps an already-built hull as a body shape.</summary>
    public static ShapeDef FromHull(ConvexHull hull)
    {
        ArgumentNullException.ThrowIfNull(hull);
        return new ShapeDef(ShapeKind.Hull, 0f, Vector3.Zero, 0f, 0, hull);
    }

    /// <inheritdoc />
    public bool Equals(ShapeDef other) =>
        Kind == other.Kind && Radius == other.Radius && HalfExtents == other.HalfExtents &&
        HalfLength == other.HalfLength && Sides == other.Sides && ReferenceEquals(Hull, other.Hull);

    /// <inheritdoc />
    public override bool Equals(object? obj) => obj is ShapeDef other && Equals(other);

    /// <inheritdoc />
    public override int GetHashCode() => HashCode.Combine(Kind, Radius, HalfExtents, HalfLength, Sides, Hull);

    /// <summary>Value equality.</summary>
    public static bool operator ==(ShapeDef left, ShapeDef right) => left.Equals(right);

    /// <summary>Value inequality.</summary>
    public static bool operator !=(ShapeDef left, ShapeDef right) => !left.Equals(right);
}
