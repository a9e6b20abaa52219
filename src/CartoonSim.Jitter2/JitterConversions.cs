using System.Numerics;
using System.Runtime.CompilerServices;
using Jitter2.LinearMath;

namespace CartoonSim.Jitter2;

/// <summary>
/// Conversions between System.Numerics (the CartoonSim core) and Jitter2's linear math. Both are right-handed and use
/// the same quaternion convention (x, y, z, w with w the scalar part), so the conversions copy by name.
/// </summary>
public static class JitterConversions
{
    /// <summary>Copies a Jitter2 vector into a System.Numerics vector.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector3 ToNumerics(this JVector v) => new(v.X, v.Y, v.Z);

    /// <summary>Copies a System.Numerics vector into a Jitter2 vector.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static JVector ToJitter(this Vector3 v) => new(v.X, v.Y, v.Z);

    /// <summary>Copies a Jitter2 quaternion into a System.Numerics quaternion.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Quaternion ToNumerics(this JQuaternion q) => new(q.X, q.Y, q.Z, q.W);

    /// <summary>Copies a System.Numerics quaternion into a Jitter2 quaternion.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static JQuaternion ToJitter(this Quaternion q) => new(q.X, q.Y, q.Z, q.W);
}
