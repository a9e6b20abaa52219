using System.Numerics;
using CartoonSim.Shapes;

namespace CartoonSim;

/// <summary>
/// Everything needed to create a driven body (<see cref="CartoonWorld.CreateDrivenBody"/>): a body whose motion belongs
/// to the game's own physics, which sets it every step with <see cref="CartoonWorld.Drive(BodyId, Vector3, Vector3)"/>;
/// CartoonSim draws the cartoon pose on top of it. <c>new DrivenBodyDef()</c> gives a 0.5 m sphere at the origin with
/// the Figure 1 style, impacts reported by the host, and a rest shape turned by the host's orientation.
/// </summary>
public struct DrivenBodyDef
{
    /// <summary>Creates a def with sensible defaults.</summary>
    public DrivenBodyDef()
    {
    }

    /// <summary>Rest shape in the body's frame (local x = principal axis, the one the stretch runs along when the host's orientation is not followed).</summary>
    public ShapeDef Shape { get; set; } = ShapeDef.UnitSphere;

    /// <summary>The host body's centre (m, each coordinate within ±<see cref="CartoonWorld.MaxCoordinate"/>).</summary>
    public Vector3 Position { get; set; }

    /// <summary>The host body's velocity (m/s, speed up to <see cref="CartoonWorld.MaxSpeed"/>).</summary>
    public Vector3 Velocity { get; set; }

    /// <summary>The host body's orientation (unit quaternion).</summary>
    public Quaternion Orientation { get; set; } = Quaternion.Identity;

    /// <summary>Style parameters.</summary>
    public CartoonStyle Style { get; set; } = CartoonStyle.Default;

    /// <summary>Which of the world's colliders keep the drawn shape out and, for <see cref="CartoonSim.ContactSource.Colliders"/>, give its impacts (default: all).</summary>
    public CollisionFilter Filter { get; set; } = CollisionFilter.Default;

    /// <summary>Where impacts come from: reported by the host (default) or found against the world's colliders.</summary>
    public ContactSource ContactSource { get; set; } = ContactSource.Host;

    /// <summary>
    /// True (default): the rest shape keeps the host's orientation (a tumbling box is drawn tumbling) and the stretch runs
    /// along the deformation frame; false: the rest shape's local x is laid along the direction of travel, as for a body
    /// CartoonSim moves itself (the host's orientation is ignored).
    /// </summary>
    public bool FollowOrientation { get; set; } = true;

    /// <summary>A value the game can use to find its own object from a body (not used by the simulation).</summary>
    public int UserTag { get; set; }
}
