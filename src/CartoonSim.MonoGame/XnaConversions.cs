using System.Numerics;
using System.Runtime.CompilerServices;
using XnaMatrix = Microsoft.Xna.Framework.Matrix;
using XnaQuaternion = Microsoft.Xna.Framework.Quaternion;
using XnaVector3 = Microsoft.Xna.Framework.Vector3;

namespace CartoonSim.MonoGame;

/// <summary>
/// Conversions between System.Numerics (the CartoonSim core) and Microsoft.Xna.Framework (MonoGame). Both are
/// right-handed, Y-up and row-vector (<c>v * M</c>, translation in M41..M43), so every conversion is a plain copy.
/// </summary>
public static class XnaConversions
{
    /// <summary>Copies a System.Numerics vector into an XNA vector.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static XnaVector3 ToXna(this Vector3 v) => new(v.X, v.Y, v.Z);

    /// <summary>Copies an XNA vector into a System.Numerics vector.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector3 ToNumerics(this XnaVector3 v) => new(v.X, v.Y, v.Z);

    /// <summary>Copies a System.Numerics quaternion (x, y, z, w) into an XNA quaternion (x, y, z, w).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static XnaQuaternion ToXna(this Quaternion q) => new(q.X, q.Y, q.Z, q.W);

    /// <summary>Copies an XNA quaternion into a System.Numerics quaternion.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Quaternion ToNumerics(this XnaQuaternion q) => new(q.X, q.Y, q.Z, q.W);

    /// <summary>Copies a System.Numerics matrix into an XNA matrix element by element (same row-vector layout).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static XnaMatrix ToXna(this in Matrix4x4 m) => new(
        m.M11, m.M12, m.M13, m.M14,
        m.M21, m.M22, m.M23, m.M24,
        m.M31, m.M32, m.M33, m.M34,
        m.M41, m.M42, m.M43, m.M44);

    /// <summary>Copies an XNA matrix into a System.Numerics matrix element by element.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Matrix4x4 ToNumerics(this in XnaMatrix m) => new(
        m.M11, m.M12, m.M13, m.M14,
        m.M21, m.M22, m.M23, m.M24,
        m.M31, m.M32, m.M33, m.M34,
        m.M41, m.M42, m.M43, m.M44);

    /// <summary>The pose's render matrix for rest-shape vertices (scale, rotate, translate) as an XNA world matrix.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static XnaMatrix ToXnaMatrix(this in BodyPose pose)
    {
        Matrix4x4 m = pose.Matrix;
        return m.ToXna();
    }
}
