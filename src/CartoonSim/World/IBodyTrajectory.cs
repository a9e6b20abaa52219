using System.Numerics;
using CartoonSim.Geometry;

namespace CartoonSim.World;

/// <summary>A body's pose at one instant: centre in double, and the deformation (rotation times scale) about it.</summary>
internal struct TrajectoryPose
{
    /// <summary>Centre (absolute, m).</summary>
    public Double3 Center;

    /// <summary>World = Center + Local.Transform(rest point); Local.T is zero.</summary>
    public Affine Local;
}

/// <summary>
/// A body's pose as a function of local time, with bounds on how far its points can move: what the time-of-impact
/// search needs. Implemented by structs so the search inlines them. Local time is a double so long steps keep their
/// resolution; poses are anchored at a double centre so far coordinates keep theirs.
/// </summary>
internal interface IBodyTrajectory
{
    /// <summary>The body's pose at local time <paramref name="tau"/>.</summary>
    void PoseAt(double tau, out TrajectoryPose pose);

    /// <summary>The centre's velocity at local time <paramref name="tau"/> (m/s).</summary>
    Vector3 CenterVelocity(double tau);

    /// <summary>
    /// <see cref="CenterVelocity(double)"/>, the same value, given the poses at <paramref name="tau"/> and at tau + 1e-4
    /// (<paramref name="at"/>, <paramref name="after"/>): a trajectory that differences its own poses there takes them
    /// instead of posing twice more; the others do not need them.
    /// </summary>
    Vector3 CenterVelocity(double tau, in TrajectoryPose at, in TrajectoryPose after);

    /// <summary>
    /// The centre's velocity with the body's shape, on top of <see cref="CenterVelocity(double, in TrajectoryPose, in TrajectoryPose)"/>,
    /// from the poses at <paramref name="tau"/> and tau + 1e-4: a slide's centre follows its shape (its lowest point kept
    /// on the support); zero for the others.
    /// </summary>
    Vector3 ShapeShiftVelocity(double tau, in TrajectoryPose at, in TrajectoryPose after);

    /// <summary>
    /// An upper bound on how far the body's lowest extent along unit <paramref name="n"/> (min over its points of n·x)
    /// can decrease between local times <paramref name="t0"/> and <paramref name="t1"/>.
    /// </summary>
    float MaxApproach(Vector3 n, double t0, double t1);

    /// <summary>An upper bound on the distance any point of the body moves between local times t0 and t1.</summary>
    float MaxDisplacement(double t0, double t1);

    /// <summary>Largest distance of any point of the body from its centre over the trajectory (m).</summary>
    float Reach { get; }

    /// <summary>
    /// Local time of the trajectory's one instantaneous change of pose (a slow body's held axis turning onto its line
    /// of travel), or +inf. The motion bounds hold on either side of it; the search checks the pose after it directly.
    /// </summary>
    double JumpTime { get; }
}
