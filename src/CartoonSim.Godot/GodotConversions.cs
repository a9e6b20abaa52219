using System.Numerics;
using System.Runtime.CompilerServices;
using GodotBasis = Godot.Basis;
using GodotQuaternion = Godot.Quaternion;
using GodotTransform3D = Godot.Transform3D;
using GodotVector3 = Godot.Vector3;

namespace CartoonSim.Godot;

/// <summary>
/// Conversions between System.Numerics (the CartoonSim core) and Godot 4's C# math types. Both are right-handed and
/// Y-up with (x, y, z, w) quaternions; Godot is column-vector (<c>T * v</c>), its <see cref="GodotBasis"/> columns
/// being the images of the local axes, so a row-vector System.Numerics matrix is transposed into it.
/// </summary>
public static class GodotConversions
{
    /// <summary>Copies a System.Numerics vector into a Godot vector.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static GodotVector3 ToGodot(this Vector3 v) => new(v.X, v.Y, v.Z);

    /// <summary>Copies a Godot vector into a System.Numerics vector.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector3 ToNumerics(this GodotVector3 v) => new(v.X, v.Y, v.Z);

    /// <summary>Copies a System.Numerics quaternion (x, y, z, w) into a Godot quaternion (x, y, z, w).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static GodotQuaternion ToGodot(this Quaternion q) => new(q.X, q.Y, q.Z, q.W);

    /// <summary>Copies a Godot quaternion into a System.Numerics quaternion.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Quaternion ToNumerics(this GodotQuaternion q) => new(q.X, q.Y, q.Z, q.W);

    /// <summary>The affine part of a row-vector System.Numerics matrix as a Godot transform (rows 1-3 become basis columns, row 4 the origin).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static GodotTransform3D ToGodot(this in Matrix4x4 m) => new(
        new GodotBasis(new GodotVector3(m.M11, m.M12, m.M13), new GodotVector3(m.M21, m.M22, m.M23), new GodotVector3(m.M31, m.M32, m.M33)),
        new GodotVector3(m.M41, m.M42, m.M43));

    /// <summary>A Godot transform as a row-vector System.Numerics matrix (basis columns become rows 1-3, the origin row 4).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Matrix4x4 ToNumerics(this in GodotTransform3D t)
    {
        GodotVector3 x = t.Basis.Column0, y = t.Basis.Column1, z = t.Basis.Column2, o = t.Origin;
        return new Matrix4x4(x.X, x.Y, x.Z, 0f, y.X, y.Y, y.Z, 0f, z.X, z.Y, z.Z, 0f, o.X, o.Y, o.Z, 1f);
    }

    /// <summary>
    /// The pose as a Godot transform for rest-shape vertices: basis = rotation(orientation) * scale(pose scale) (*
    /// rotation(shape rotation) for a driven body that follows its host),
    /// origin = centre, so <c>T * p</c> equals <c>Vector3.Transform(p, pose.Matrix)</c>.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static GodotTransform3D ToGodotTransform(this in BodyPose pose) => pose.ShapeRotation.IsIdentity
        ? new(new GodotBasis(pose.Orientation.ToGodot()) * GodotBasis.FromScale(pose.Scale.ToGodot()), pose.Center.ToGodot())
        : new(new GodotBasis(pose.Orientation.ToGodot()) * GodotBasis.FromScale(pose.Scale.ToGodot()) * new GodotBasis(pose.ShapeRotation.ToGodot()), pose.Center.ToGodot());
}
