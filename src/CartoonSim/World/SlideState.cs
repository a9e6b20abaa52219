using System.Numerics;

namespace CartoonSim.World;

/// <summary>
/// The slide component (a small-angle contact, the paper's future work): the body moves along a supporting surface
/// under the surface's share of gravity and Coulomb friction, stretched along its motion. Each segment has constant
/// acceleration in the surface's frame (friction's direction is refreshed on a fixed time grid while the path curves),
/// so its motion is closed form like free flight.
/// </summary>
internal struct SlideState
{
    /// <summary>The supporting surface; its anchor is a point of the contact plane.</summary>
    public Surface Support;

    /// <summary>The supporting collider (for events).</summary>
    public ColliderId Collider;

    /// <summary>Unit plane normal (frame at the reference time).</summary>
    public Vector3 Normal;

    /// <summary>Segment start: in-plane offset of the centre from the anchor, velocity and acceleration (frame coordinates).</summary>
    public Vector3 Offset;
    public Vector3 Velocity;
    public Vector3 Acceleration;

    /// <summary>World time the segment starts, and the time friction's direction is refreshed (+inf when it cannot change).</summary>
    public double SegmentStart;
    public double SegmentEnd;

    /// <summary>
    /// True when the body slides along a crease: a second surface (<see cref="CreaseSurface"/>) that gravity also presses
    /// it into; its motion keeps to <see cref="Crease"/>, the unit line both surfaces share (frame coordinates).
    /// </summary>
    public bool HasCrease;
    public Surface CreaseSurface;
    public Vector3 Crease;

    /// <summary>
    /// The crease surface's unit normal (frame coordinates), and the body's extent along it at the segment start: as the
    /// stretch changes the body widens or narrows toward that surface, and its centre follows so the two stay in touch.
    /// </summary>
    public Vector3 CreaseNormal;
    public float CreaseExtent;

    /// <summary>Deformation frame (frame coordinates) and forward sign at the segment start.</summary>
    public Quaternion Orientation;
    public float ForwardSign;

    /// <summary>
    /// True when the segment keeps <see cref="Orientation"/> although its path curves: turning the axis onto the
    /// velocity at the segment start would have swung the body into a collider beside it (the turn is retried, as far
    /// as it clears, at each segment start).
    /// </summary>
    public bool HoldAxis;

    /// <summary>
    /// True when the slide is on a kinematic collider that moved across under the body faster than the body itself
    /// moved as the slide began (the collider picks it up, as a moving platform a body lands on): the body then slides
    /// undeformed with its axis held, as on a body, and can hold a body in turn. Decided once, where the slide starts.
    /// </summary>
    public bool PickedUp;
}
