using System.Numerics;

namespace CartoonSim.Rendering;

/// <summary>Matrix helpers in System.Numerics ROW-VECTOR convention (p' = p * M).</summary>
public static class Transforms
{
    /// <summary>
    /// Normal matrix for a world matrix: the inverse-transpose, so that for any surface tangent t
    /// (t' = TransformNormal(t, world)) and normal n, n' = TransformNormal(n, NormalMatrix(world)) stays
    /// perpendicular to t' under non-uniform scale. Translation is dropped. A singular matrix yields identity.
    /// </summary>
    public static Matrix4x4 NormalMatrix(Matrix4x4 world)
    {
        Matrix4x4 linear = world;
        linear.M41 = linear.M42 = linear.M43 = 0f;
        if (!Matrix4x4.Invert(linear, out Matrix4x4 inv))
        {
            return Matrix4x4.Identity;
        }

        return Matrix4x4.Transpose(inv);
    }

    /// <summary>
    /// The paper's volume-preserving squash/stretch pose: scale s along local X and 1/sqrt(s) across,
    /// then rotate by q and translate to c (world = S * R * T, row-vector convention).
    /// </summary>
    public static Matrix4x4 StretchPose(float stretch, Quaternion rotation, Vector3 position)
    {
        float across = 1f / System.MathF.Sqrt(stretch);
        return Matrix4x4.CreateScale(stretch, across, across) * Matrix4x4.CreateFromQuaternion(rotation) * Matrix4x4.CreateTranslation(position);
    }
}
