namespace CartoonSim.Shapes;

/// <summary>The kinds of convex rest shape a body can have.</summary>
public enum ShapeKind : byte
{
    /// <summary>A sphere of <see cref="ShapeDef.Radius"/>; an ellipsoid once deformed.</summary>
    Sphere = 0,
    /// <summary>A box of <see cref="ShapeDef.HalfExtents"/>, centred on the body.</summary>
    Box = 1,
    /// <summary>A cylinder whose axis is the body's principal (local x) axis, analytic or as an n-sided prism.</summary>
    Cylinder = 2,
    /// <summary>The convex hull of a point cloud.</summary>
    Hull = 3,
}
