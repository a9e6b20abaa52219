using System.Numerics;
using CartoonSim.Shapes;

namespace CartoonSim.Snapshots;

/// <summary>
/// A <see cref="ShapeDef"/> as stored in a snapshot: its kind (-1 for the default, invalid value of an empty slot or a
/// half-space), its dimensions, and for a hull how many of each part follow in the hull sections. 13 × 4 bytes, no padding.
/// </summary>
internal struct ShapeRecord
{
    public int Kind;
    public int Sides;
    public float Radius;
    public float HalfLength;
    public Vector3 HalfExtents;
    public int Vertices;
    public int TriangleIndices;
    public int Planes;
    public int Adjacency;
    public int Reserved0;
    public int Reserved1;

    public static ShapeRecord From(in ShapeDef shape)
    {
        if (!shape.IsValid)
        {
            return new ShapeRecord { Kind = -1 };
        }

        var r = new ShapeRecord
        {
            Kind = (int)shape.Kind,
            Sides = shape.Sides,
            Radius = shape.Radius,
            HalfLength = shape.HalfLength,
            HalfExtents = shape.HalfExtents,
        };
        if (shape.Kind == ShapeKind.Hull && shape.Hull is not null)
        {
            r.Vertices = shape.Hull.Vertices.Length;
            r.TriangleIndices = shape.Hull.TriangleIndices.Length;
            r.Planes = shape.Hull.FacePlanes.Length;
            r.Adjacency = shape.Hull.Adjacency.Length;
        }

        return r;
    }

    /// <summary>The shape of a validated non-hull record (the factories store the values bit for bit).</summary>
    public readonly ShapeDef ToShape() => Kind switch
    {
        (int)ShapeKind.Sphere => ShapeDef.Sphere(Radius),
        (int)ShapeKind.Box => ShapeDef.Box(HalfExtents),
        (int)ShapeKind.Cylinder => ShapeDef.Cylinder(Radius, HalfLength, Sides),
        _ => default,
    };
}
