using System.Numerics;
using CartoonSim.Geometry;

namespace CartoonSim.World;

/// <summary>What a body will do next on its own, as predicted for the rest of a step.</summary>
internal enum BodyEventKind : byte
{
    /// <summary>Nothing before the horizon.</summary>
    None = 0,
    /// <summary>A closing contact with a collider: a collision starts.</summary>
    Impact,
    /// <summary>The time-of-impact search could not prove the way clear beyond this time: the body stops there.</summary>
    Stall,
    /// <summary>The take-off lift ends (the free pose is clear of the plane, or the body starts back toward it).</summary>
    LiftEnd,
    /// <summary>A second surface is touched during a collision (paper §3.6).</summary>
    PendingTouch,
    /// <summary>The running collision reaches its maximum squash.</summary>
    MaxSquash,
    /// <summary>The running collision ends.</summary>
    CollisionEnd,
    /// <summary>A resting or sliding body loses its support (removed, ended under it, or it moved away faster than gravity follows).</summary>
    SupportLost,
    /// <summary>A slide's speed reaches zero (it rests if friction holds it).</summary>
    SlideStop,
    /// <summary>A curving slide refreshes friction's direction (a point of the global slide grid).</summary>
    SlideSegment,
    /// <summary>A free body whose axis is held off its velocity retries the turn (a point of the global slide grid).</summary>
    AxisTurn,
    /// <summary>The take-off lift off a box or hull ends where the free pose is clear of it (nothing lifted: the segment goes on).</summary>
    LiftClear,
}

/// <summary>A predicted event of one body: when, what, and (for contacts) where.</summary>
internal struct BodyEvent
{
    public BodyEventKind Kind;

    /// <summary>World time of the event.</summary>
    public double Time;

    /// <summary>Contact point on the surface (absolute) and unit normal away from it.</summary>
    public Double3 Point;
    public Vector3 Normal;

    /// <summary>Collider slot touched (-1 for none).</summary>
    public int Collider;
}
