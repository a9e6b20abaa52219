using System.Numerics;
using CartoonSim.Geometry;

namespace CartoonSim.World;

/// <summary>
/// A body's pose as a function of local time, with a bound on how far any of its points can move: what conservative
/// advancement needs. Implemented by structs so the time-of-impact search inlines them.
/// </summary>
internal interface IBodyTrajectory
{
    /// <summary>The body's pose at local time <paramref name="t"/>.</summary>
    void PoseAt(float t, out Affine pose);

    /// <summary>The centre's velocity at local time <paramref name="t"/>.</summary>
    Vector3 VelocityAt(float t);

    /// <summary>An upper bound on the distance any point of the body moves between local times t0 and t1.</summary>
    float MaxDisplacement(float t0, float t1);
}
