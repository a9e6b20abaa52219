using System.Numerics;
using CartoonSim.Shapes;

namespace CartoonSim;

/// <summary>Everything needed to create a body. <c>new BodyDef()</c> gives a 0.5 m sphere at rest at the origin with the Figure 1 style.</summary>
public struct BodyDef
{
    /// <summary>Creates a def with sensible defaults.</summary>
    public BodyDef()
    {
    }

    /// <summary>Rest shape in the body's deformation frame (local x = principal axis).</summary>
    public ShapeDef Shape { get; set; } = ShapeDef.UnitSphere;

    /// <summary>Initial centre (m, each coordinate within ±<see cref="CartoonWorld.MaxCoordinate"/>).</summary>
    public Vector3 Position { get; set; }

    /// <summary>Initial velocity (m/s, speed up to <see cref="CartoonWorld.MaxSpeed"/>).</summary>
    public Vector3 Velocity { get; set; }

    /// <summary>Initial orientation (unit quaternion); its local x axis is the principal axis.</summary>
    public Quaternion Orientation { get; set; } = Quaternion.Identity;

    /// <summary>Style parameters.</summary>
    public CartoonStyle Style { get; set; } = CartoonStyle.Default;

    /// <summary>Which bodies and colliders this body touches (default: everything).</summary>
    public CollisionFilter Filter { get; set; } = CollisionFilter.Default;

    /// <summary>Mass (kg) for body-body impacts; 0 (the default) takes <see cref="Density"/> times the shape's volume.</summary>
    public float Mass { get; set; }

    /// <summary>Density (kg/m³) used when <see cref="Mass"/> is 0. Default 1, so equal shapes have equal masses.</summary>
    public float Density { get; set; } = 1f;

    /// <summary>A value the game can use to find its own object from a body (not used by the simulation).</summary>
    public int UserTag { get; set; }
}
