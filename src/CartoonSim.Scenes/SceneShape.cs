using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Shapes;

namespace CartoonSim.Scenes;

/// <summary>
/// The rest shape of a scene body as written in a scene file: a sphere, box, cylinder or the convex hull of a point
/// list. Unlike <see cref="ShapeDef"/> it keeps the hull's input points, so a scene writes back exactly what was read.
/// </summary>
public sealed class SceneShape : IEquatable<SceneShape>
{
    private readonly Vector3[] _points;

    private SceneShape(ShapeKind kind, float radius, Vector3 halfExtents, float halfLength, int sides, Vector3[] points)
    {
        Kind = kind;
        Radius = radius;
        HalfExtents = halfExtents;
        HalfLength = halfLength;
        Sides = sides;
        _points = points;
    }

    /// <summary>Which kind of shape this is.</summary>
    public ShapeKind Kind { get; }

    /// <summary>Sphere or cylinder radius (m); 0 for other kinds.</summary>
    public float Radius { get; }

    /// <summary>Box half extents (m); zero for other kinds.</summary>
    public Vector3 HalfExtents { get; }

    /// <summary>Cylinder half length along local x (m); 0 for other kinds.</summary>
    public float HalfLength { get; }

    /// <summary>Cylinder side count: 0 = analytic, otherwise a prism with 3..256 sides.</summary>
    public int Sides { get; }

    /// <summary>Hull input points (body-local, m); empty for other kinds.</summary>
    public IReadOnlyList<Vector3> Points => _points;

    /// <summary>A sphere (radius finite and &gt; 0).</summary>
    public static SceneShape Sphere(float radius)
    {
        _ = ShapeDef.Sphere(radius);
        return new SceneShape(ShapeKind.Sphere, radius, Vector3.Zero, 0f, 0, []);
    }

    /// <summary>A box (half extents finite and &gt; 0).</summary>
    public static SceneShape Box(Vector3 halfExtents)
    {
        _ = ShapeDef.Box(halfExtents);
        return new SceneShape(ShapeKind.Box, 0f, halfExtents, 0f, 0, []);
    }

    /// <summary>A cylinder along local x; <paramref name="sides"/> 0 = analytic, 3..256 = prism.</summary>
    public static SceneShape Cylinder(float radius, float halfLength, int sides = 0)
    {
        _ = ShapeDef.Cylinder(radius, halfLength, sides);
        return new SceneShape(ShapeKind.Cylinder, radius, Vector3.Zero, halfLength, sides, []);
    }

    /// <summary>
    /// The convex hull of at least 4 finite points. Degenerate (coplanar) point sets are detected when the hull is
    /// built, by <see cref="ToShapeDef"/> (which <see cref="SceneDef.CreateWorld()"/> calls before creating the world).
    /// </summary>
    public static SceneShape Hull(ReadOnlySpan<Vector3> points)
    {
        ValidateHullPoints(points, nameof(points));
        return new SceneShape(ShapeKind.Hull, 0f, Vector3.Zero, 0f, 0, points.ToArray());
    }

    /// <summary>The core shape; builds the convex hull for <see cref="ShapeKind.Hull"/>.</summary>
    /// <exception cref="ArgumentException">The hull points are degenerate.</exception>
    public ShapeDef ToShapeDef() => Kind switch
    {
        ShapeKind.Sphere => ShapeDef.Sphere(Radius),
        ShapeKind.Box => ShapeDef.Box(HalfExtents),
        ShapeKind.Cylinder => ShapeDef.Cylinder(Radius, HalfLength, Sides),
        _ => ShapeDef.ConvexHull(_points),
    };

    /// <inheritdoc />
    public bool Equals(SceneShape? other) =>
        other is not null && Kind == other.Kind && Radius == other.Radius && HalfExtents == other.HalfExtents &&
        HalfLength == other.HalfLength && Sides == other.Sides && _points.AsSpan().SequenceEqual(other._points);

    /// <inheritdoc />
    public override bool Equals(object? obj) => Equals(obj as SceneShape);

    /// <inheritdoc />
    public override int GetHashCode() => HashCode.Combine(Kind, Radius, HalfExtents, HalfLength, Sides, _points.Length);

    internal static void ValidateHullPoints(ReadOnlySpan<Vector3> points, string name)
    {
        if (points.Length < 4)
        {
            throw new ArgumentException($"{name} must hold at least 4 points; got {points.Length}.", name);
        }

        for (int i = 0; i < points.Length; i++)
        {
            Validate.Finite(points[i], $"{name}[{i}]");
        }
    }
}
