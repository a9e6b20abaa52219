using System.Numerics;
using CartoonSim.Geometry;

namespace CartoonSim.World;

/// <summary>A body's pose at one instant, kept from the start of the last step for render interpolation.</summary>
internal struct PoseSample
{
    public Double3 Center;
    public Quaternion Orientation;
    public float Stretch;
    public BodyMode Mode;
}
