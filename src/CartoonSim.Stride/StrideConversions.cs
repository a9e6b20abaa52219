using System.Numerics;
using System.Runtime.CompilerServices;
using StrideMatrix = Stride.Core.Mathematics.Matrix;
using StrideQuaternion = Stride.Core.Mathematics.Quaternion;
using StrideVector3 = Stride.Core.Mathematics.Vector3;

namespace CartoonSim.Stride;

/// <summary>
/// Conversions between System.Numerics (the CartoonSim core) and Stride.Core.Mathematics. Both are right-handed,
/// Y-up and row-vector (<c>v * M</c>, translation in M41..M43), so the conversions copy element by element by name.
/// </summary>
public static class StrideConversions
{
    /// <summary>Copies a System.Numerics vector into a Stride vector.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static StrideVector3 ToStride(this Vector3 v) => new(v.X, v.Y, v.Z);

    /// <summary>Copies a Stride vector into a System.Numerics vector.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector3 ToNumerics(this StrideVector3 v) => new(v.X, v.Y, v.Z);

    /// <summary>Copies a System.Numerics quaternion (x, y, z, w) into a Stride quaternion (x, y, z, w).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static StrideQuaternion ToStride(this Quaternion q) => new(q.X, q.Y, q.Z, q.W);

    /// <summary>Copies a Stride quaternion into a System.Numerics quaternion.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Quaternion ToNumerics(this StrideQuaternion q) => new(q.X, q.Y, q.Z, q.W);

    /// <summary>Copies a System.Numerics matrix into a Stride matrix (same row-vector meaning of M<i>rc</i>).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static StrideMatrix ToStride(this in Matrix4x4 m) => new()
    {
        M11 = m.M11, M12 = m.M12, M13 = m.M13, M14 = m.M14,
        M21 = m.M21, M22 = m.M22, M23 = m.M23, M24 = m.M24,
        M31 = m.M31, M32 = m.M32, M33 = m.M33, M34 = m.M34,
        M41 = m.M41, M42 = m.M42, M43 = m.M43, M44 = m.M44,
    };

    /// <summary>Copies a Stride matrix into a System.Numerics matrix.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Matrix4x4 ToNumerics(this in StrideMatrix m) => new(
        m.M11, m.M12, m.M13, m.M14,
        m.M21, m.M22, m.M23, m.M24,
        m.M31, m.M32, m.M33, m.M34,
        m.M41, m.M42, m.M43, m.M44);

    /// <summary>The pose's render matrix for rest-shape vertices (scale, rotate, translate) as a Stride world matrix.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static StrideMatrix ToStrideMatrix(this in BodyPose pose)
    {
        Matrix4x4 m = pose.Matrix;
        return m.ToStride();
    }

    /// <summary>
    /// The pose as Stride TRS values for a <c>TransformComponent</c> (Position, Rotation, Scale): Stride composes
    /// scale, then rotation, then translation, which is exactly the pose's render transform.
    /// A driven body's <see cref="BodyPose.ShapeRotation"/> has no place in TRS: draw such bodies with the matrix.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static void ToStrideTrs(this in BodyPose pose, out StrideVector3 position, out StrideQuaternion rotation, out StrideVector3 scale)
    {
        position = pose.Center.ToStride();
        rotation = pose.Orientation.ToStride();
        scale = pose.Scale.ToStride();
    }
}
