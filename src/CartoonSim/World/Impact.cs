using System.Numerics;

namespace CartoonSim.World;

/// <summary>A time of impact found by detection, handed to the collision mode in one place (<c>BeginCollision</c>).</summary>
internal struct Impact
{
    /// <summary>World time of impact (s).</summary>
    public double Time;

    /// <summary>Contact point on the collider's surface.</summary>
    public Vector3 Point;

    /// <summary>Unit normal pointing away from the collider.</summary>
    public Vector3 Normal;

    /// <summary>Collider slot index.</summary>
    public int Collider;

    /// <summary>Collider velocity at the time of impact.</summary>
    public Vector3 ColliderVelocity;
}
