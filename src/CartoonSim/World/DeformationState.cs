using System.Numerics;

namespace CartoonSim.World;

/// <summary>The deformation component: stretch and the deformation frame (local x = principal axis).</summary>
internal struct DeformationState
{
    /// <summary>Orientation of the deformation frame.</summary>
    public Quaternion Orientation;

    /// <summary>Scalar stretch along the principal axis.</summary>
    public float Stretch;

    /// <summary>+1 when local x points along travel, -1 against (flipped at sharp reversals and at impacts).</summary>
    public float ForwardSign;
}
