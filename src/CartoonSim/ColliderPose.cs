using System.Numerics;

namespace CartoonSim;

/// <summary>A collider's pose at one instant (a half-space's position is a point on its plane).</summary>
/// <param name="Position">Centre (m), or a point on a half-space's plane.</param>
/// <param name="Orientation">Orientation (identity for half-spaces).</param>
public readonly record struct ColliderPose(Vector3 Position, Quaternion Orientation)
{
    /// <summary>The model transform (row-vector order: rotate, then translate).</summary>
    public Matrix4x4 Matrix => Matrix4x4.CreateFromQuaternion(Orientation) * Matrix4x4.CreateTranslation(Position);
}
