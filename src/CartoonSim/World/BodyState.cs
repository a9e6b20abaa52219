using CartoonSim.Shapes;

namespace CartoonSim.World;

/// <summary>Per-body flags that change how the body is stepped.</summary>
[System.Flags]
internal enum BodyFlags : byte
{
    None = 0,
    /// <summary>The game created, moved or re-shaped the body: push it out of anything it overlaps before it is stepped.</summary>
    Depenetrate = 1,
    /// <summary>The body's state is at <see cref="BodyState.Clock"/>, behind world time (a stalled search or a spent budget).</summary>
    Lagging = 2,
    /// <summary>The body is driven by the host engine (CartoonWorld.Driven.cs): it is stepped by StepDriven, never by the modes.</summary>
    Driven = 4,
    /// <summary>
    /// A free body whose axis is held off its velocity: turning it onto the line of travel would swing it into a
    /// collider beside it. Retried, as far as it clears, on the global slide grid (CartoonWorld.AxisTurn.cs).
    /// </summary>
    HoldAxis = 8,
    /// <summary>
    /// With <see cref="HoldAxis"/>: the turn was cut to keep the body out of another body (a take-off from it, or a
    /// freed squash beside it), so its retries on the grid keep out of the bodies within reach too.
    /// </summary>
    HeldOffBody = 16,
}

/// <summary>
/// The cold per-body component: mode, style, the extents derived from the shape once at creation, and bookkeeping.
/// The hot free-flight state lives in structure-of-arrays storage beside it (see CartoonWorld.Storage.cs).
/// </summary>
internal struct BodyState
{
    public BodyMode Mode;
    public BodyFlags Flags;
    public CartoonStyle Style;

    /// <summary>Full undeformed extent along the principal axis (the paper's l).</summary>
    public float Extent;

    /// <summary>Largest distance of any rest-shape point from the centre.</summary>
    public float BoundingRadius;

    /// <summary>Mass (kg) and its inverse.</summary>
    public float Mass;
    public float InverseMass;

    public CollisionFilter Filter;
    public int UserTag;

    /// <summary>World time the body's state is at while <see cref="BodyFlags.Lagging"/> (otherwise the world time).</summary>
    public double Clock;

    /// <summary>Largest scale any axis of the shape can take under the style (s_max, or the lateral 1/s_mid bound).</summary>
    public readonly float MaxScale(DeformationMode mode)
    {
        float lateral = mode == DeformationMode.Planar ? 1f / Style.MinSquash : 1f / System.MathF.Sqrt(Style.MinSquash);
        return System.MathF.Max(System.MathF.Max(Style.MaxStretch, 1f), lateral);
    }
}
