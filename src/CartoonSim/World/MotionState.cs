using System.Numerics;

namespace CartoonSim.World;

/// <summary>
/// The motion component: a ballistic segment (origin, origin velocity, origin time) re-based at every event,
/// and the centre and velocity it gives at the current world time.
/// </summary>
internal struct MotionState
{
    /// <summary>Centre at <see cref="OriginTime"/>.</summary>
    public Vector3 Origin;

    /// <summary>Velocity at <see cref="OriginTime"/>.</summary>
    public Vector3 OriginVelocity;

    /// <summary>World time (s) the segment starts at; local time t = now - OriginTime stays small.</summary>
    public double OriginTime;

    /// <summary>Centre at the current world time.</summary>
    public Vector3 Center;

    /// <summary>Velocity at the current world time.</summary>
    public Vector3 Velocity;
}
