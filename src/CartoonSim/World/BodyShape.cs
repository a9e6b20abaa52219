using CartoonSim.Shapes;

namespace CartoonSim.World;

/// <summary>The shape component: the rest shape and the extents derived from it once at creation.</summary>
internal struct BodyShape
{
    /// <summary>Rest shape.</summary>
    public ShapeDef Shape;

    /// <summary>Full undeformed extent along the principal axis (the paper's l).</summary>
    public float Extent;

    /// <summary>Largest distance of any rest-shape point from the centre.</summary>
    public float BoundingRadius;
}
