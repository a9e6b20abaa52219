using System.Numerics;

namespace CartoonSim.World;

/// <summary>
/// The rest component (paper §3.5): the surface that supports the body and the body's pose in that surface's frame,
/// so a moving support carries it.
/// </summary>
internal struct RestState
{
    /// <summary>The supporting surface; its anchor is the contact point at the start of rest.</summary>
    public Surface Support;

    /// <summary>Unit support normal (frame at the start of rest).</summary>
    public Vector3 Normal;

    /// <summary>Centre minus the anchor at the start of rest.</summary>
    public Vector3 CenterOffset;

    /// <summary>Orientation at the start of rest.</summary>
    public Quaternion Orientation;

    /// <summary>The supporting collider's handle for events (null when the body rests on another body).</summary>
    public ColliderId Collider;
}
