using System.Numerics;

namespace CartoonSim.World;

/// <summary>
/// Take-off contact: after a body leaves a surface it is held out of that surface's plane while its free-space turn
/// and stretch would dig it in (a box turning as it takes off). The lift is zero once the free pose clears the plane,
/// and the body re-contacts the surface if it starts to come back while still lifted.
/// </summary>
internal struct LiftState
{
    public bool Active;

    /// <summary>The surface left; its anchor is a point of the contact plane.</summary>
    public Surface Surface;

    /// <summary>Unit plane normal (frame at take-off).</summary>
    public Vector3 Normal;

    /// <summary>The collider left (for the re-contact's events).</summary>
    public ColliderId Collider;
}
