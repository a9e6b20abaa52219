using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Rendering;
using CartoonSim.Shapes;

namespace CartoonSim.Demo.Drawing;

/// <summary>
/// GPU meshes generated from the core's shapes, one per distinct <see cref="ShapeDef"/> (bodies) or box size
/// (colliders), in the body's local frame (principal axis = local X, as in the core).
/// </summary>
public sealed class MeshCache : IDisposable
{
    private readonly Dictionary<ShapeDef, Mesh> _shapes = new();
    private readonly Dictionary<Vector3, Mesh> _boxes = new();
    private readonly List<Mesh> _other = new();

    /// <summary>Creates an empty cache for <paramref name="toon"/>'s GL context.</summary>
    public MeshCache(ToonRenderer toon)
    {
        ArgumentNullException.ThrowIfNull(toon);
        Toon = toon;
    }

    /// <summary>The renderer whose context owns the meshes.</summary>
    public ToonRenderer Toon { get; }

    /// <summary>A unit box (half extents 1), scaled by callers into slabs.</summary>
    public Mesh UnitBox => Box(Vector3.One);

    /// <summary>The mesh of a body shape.</summary>
    public Mesh Shape(ShapeDef shape)
    {
        if (!_shapes.TryGetValue(shape, out Mesh? mesh))
        {
            mesh = Toon.CreateMesh(Build(shape));
            _shapes.Add(shape, mesh);
        }

        return mesh;
    }

    /// <summary>An axis-aligned box mesh with the given half extents.</summary>
    public Mesh Box(Vector3 halfExtents)
    {
        if (!_boxes.TryGetValue(halfExtents, out Mesh? mesh))
        {
            mesh = Toon.CreateMesh(MeshFactory.Box(halfExtents));
            _boxes.Add(halfExtents, mesh);
        }

        return mesh;
    }

    /// <summary>A convex hull mesh of a point cloud (built with the core's hull).</summary>
    public Mesh Hull(IReadOnlyList<Vector3> points)
    {
        ArgumentNullException.ThrowIfNull(points);
        Vector3[] array = new Vector3[points.Count];
        for (int i = 0; i < array.Length; i++)
        {
            array[i] = points[i];
        }

        Geometry.ConvexHull hull = Geometry.ConvexHull.Build(array);
        Mesh mesh = Toon.CreateMesh(MeshFactory.ConvexHull(hull.Vertices.ToArray(), hull.TriangleIndices.ToArray()));
        _other.Add(mesh);
        return mesh;
    }

    /// <summary>The triangle mesh of a body shape: sphere, box, cylinder along local X (prism when it has sides), hull.</summary>
    public static MeshData Build(ShapeDef shape) => shape.Kind switch
    {
        ShapeKind.Sphere => MeshFactory.UvSphere(shape.Radius),
        ShapeKind.Box => MeshFactory.Box(shape.HalfExtents),
        ShapeKind.Cylinder => shape.Sides == 0
            ? MeshFactory.Cylinder(shape.Radius, shape.HalfLength, 40, smooth: true)
            : MeshFactory.Cylinder(shape.Radius, shape.HalfLength, shape.Sides, smooth: false),
        ShapeKind.Hull => MeshFactory.ConvexHull(shape.Hull!.Vertices.ToArray(), shape.Hull.TriangleIndices.ToArray()),
        _ => throw new NotSupportedException($"shape kind {shape.Kind}"),
    };

    /// <summary>Radius of a sphere around the body centre that holds the undeformed shape.</summary>
    public static float BoundingRadius(ShapeDef shape) => shape.Kind switch
    {
        ShapeKind.Sphere => shape.Radius,
        ShapeKind.Box => shape.HalfExtents.Length(),
        ShapeKind.Cylinder => MathF.Sqrt((shape.Radius * shape.Radius) + (shape.HalfLength * shape.HalfLength)),
        ShapeKind.Hull => shape.Hull!.BoundingRadius,
        _ => 1f,
    };

    /// <inheritdoc />
    public void Dispose()
    {
        foreach (Mesh m in _shapes.Values)
        {
            m.Dispose();
        }

        foreach (Mesh m in _boxes.Values)
        {
            m.Dispose();
        }

        foreach (Mesh m in _other)
        {
            m.Dispose();
        }

        _shapes.Clear();
        _boxes.Clear();
        _other.Clear();
    }
}
