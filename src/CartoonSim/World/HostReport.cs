using System.Numerics;

namespace CartoonSim.World;

/// <summary>What a host told a driven body between two steps: an impact (which starts a collision) or a touching contact (a plane only).</summary>
internal enum HostReportKind : byte
{
    Impact = 0,
    Contact = 1,
}

/// <summary>One host report, queued until the next step applies it.</summary>
internal struct HostReport
{
    public BodyId Body;
    public HostReportKind Kind;
    public Vector3 Point;

    /// <summary>Unit normal away from the surface.</summary>
    public Vector3 Normal;

    /// <summary>Velocity relative to the surface at impact.</summary>
    public Vector3 VelocityIn;

    /// <summary>Velocity relative to the surface after the impact; NaN components: the velocity the next Drive gives.</summary>
    public Vector3 VelocityOut;

    /// <summary>The collider touched (impacts CartoonSim found against its own colliders), or the null handle for a host report.</summary>
    public ColliderId Collider;

    /// <summary>Normal approach speed (m/s, positive when approaching): the strongest impact of a step wins.</summary>
    public readonly float ApproachSpeed => -Vector3.Dot(VelocityIn, Normal);
}
