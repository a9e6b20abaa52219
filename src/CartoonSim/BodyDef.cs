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

    /// <summary>Initial centre (m).</summary>
    public Vector3 Position { get; set; }

    /// <summary>Initial velocity (m/s).</summary>
    public Vector3 Velocity { get; set; }

    /// <summary>Initial orientation (unit quaternion); its local x axis is the principal axis.</summary>
    public Quaternion Orientation { get; set; } = Quaternion.Identity;

    /// <summary>Style parameters.</summary>
    public CartoonStyle Style { get; set; } = CartoonStyle.Default;

    /// <summary>A value the game can use to find its own object from a body (not used by the simulation).</summary>
    public int UserTag { get; set; }
}
