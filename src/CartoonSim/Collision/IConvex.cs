using System.Numerics;
using System.Runtime.CompilerServices;
using CartoonSim.Geometry;
using CartoonSim.Shapes;

namespace CartoonSim.Collision;

/// <summary>
/// A convex set in world space, given by its support function. Implement on a struct and pass it as a generic
/// argument so the queries inline the support calls without boxing.
/// </summary>
internal interface IConvex
{
    /// <summary>A point of the set maximising dot(point, d); any valid point of the set for d = 0.</summary>
    Vector3 Support(Vector3 dWorld);

    /// <summary>A point strictly inside the set (seeds the search direction and the penetration fallback).</summary>
    Vector3 Center { get; }
}

/// <summary>A rest shape under an affine map: a deformed body, or a static or kinematic collider.</summary>
internal struct MappedShape : IConvex
{
    /// <summary>The rest shape in its local frame.</summary>
    public ShapeDef Shape;
    /// <summary>world = Pose.Transform(local).</summary>
    public Affine Pose;

    /// <summary>Wraps <paramref name="shape"/> under <paramref name="pose"/>.</summary>
    public MappedShape(in ShapeDef shape, in Affine pose)
    {
        Shape = shape;
        Pose = pose;
    }

    /// <inheritdoc />
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public readonly Vector3 Support(Vector3 dWorld) =>
        Pose.Transform(ShapeSupport.Support(Shape, Pose.TransposeMultiply(dWorld)));

    /// <inheritdoc />
    public readonly Vector3 Center => Pose.Transform(ShapeSupport.InteriorPoint(Shape));
}
