using System.Numerics;

namespace CartoonSim;

/// <summary>The deformation component of a body.</summary>
/// <param name="Stretch">Scalar stretch along the principal axis.</param>
/// <param name="Orientation">Orientation of the deformation frame (local x = principal axis).</param>
/// <param name="ForwardSign">+1 when the principal axis points along travel, -1 when against.</param>
public readonly record struct BodyDeformation(float Stretch, Quaternion Orientation, float ForwardSign)
{
    /// <summary>The principal (stretch) axis in world space.</summary>
    public Vector3 PrincipalAxis => Vector3.Transform(Vector3.UnitX, Orientation);
}
