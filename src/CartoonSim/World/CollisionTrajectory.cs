using System.Numerics;
using CartoonSim.Geometry;

namespace CartoonSim.World;

/// <summary>
/// A colliding body's pose over local time (from <see cref="Start"/>), as the collision mode sets it, used to find
/// the second surfaces it touches while the interpolation runs (pending contacts, paper §3.6).
/// </summary>
internal struct CollisionTrajectory : IBodyTrajectory
{
    public CartoonWorld World;
    public int Body;
    public double Start;

    /// <summary>Upper bound on the speed of any point of the body during this collision (m/s).</summary>
    public float PointSpeed;

    public readonly void PoseAt(float t, out Affine pose) => World.ColliderFacingPose(Body, Start + t, out pose);

    public readonly Vector3 VelocityAt(float t)
    {
        const float H = 1e-4f;
        PoseAt(t, out Affine a);
        PoseAt(t + H, out Affine b);
        return (b.T - a.T) / H;
    }

    public readonly float MaxDisplacement(float t0, float t1) => PointSpeed * (t1 - t0);
}
