using System.Numerics;
using System.Runtime.CompilerServices;

namespace CartoonSim.Geometry;

/// <summary>
/// An affine map world = M * local + T with M stored by columns. A deformed body's pose is
/// M = R * S(s) (rotation times the deformation); the support of the mapped shape in direction d is
/// M * support(M^T d) + T.
/// </summary>
internal struct Affine
{
    /// <summary>First column of M (image of local x).</summary>
    public Vector3 X;
    /// <summary>Second column of M (image of local y).</summary>
    public Vector3 Y;
    /// <summary>Third column of M (image of local z).</summary>
    public Vector3 Z;
    /// <summary>Translation T.</summary>
    public Vector3 T;

    public static Affine Identity => new() { X = Vector3.UnitX, Y = Vector3.UnitY, Z = Vector3.UnitZ };

    /// <summary>Rotation q, then scale (sx, sy, sz) along local axes applied first, then translation.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Affine FromRotationScale(Quaternion q, Vector3 scale, Vector3 translation)
    {
        var m = Matrix4x4.CreateFromQuaternion(q);
        // System.Numerics is row-vector: row i of the matrix is the image of basis vector i.
        return new Affine
        {
            X = new Vector3(m.M11, m.M12, m.M13) * scale.X,
            Y = new Vector3(m.M21, m.M22, m.M23) * scale.Y,
            Z = new Vector3(m.M31, m.M32, m.M33) * scale.Z,
            T = translation,
        };
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public readonly Vector3 Transform(Vector3 p) => X * p.X + Y * p.Y + Z * p.Z + T;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public readonly Vector3 TransformDirection(Vector3 p) => X * p.X + Y * p.Y + Z * p.Z;

    /// <summary>The local point that maps to world point <paramref name="p"/> (M must be invertible).</summary>
    public readonly Vector3 InverseTransform(Vector3 p)
    {
        // M^-1 = adj(M) / det(M), with the adjugate's rows the cross products of the columns.
        Vector3 r0 = Vector3.Cross(Y, Z);
        Vector3 r1 = Vector3.Cross(Z, X);
        Vector3 r2 = Vector3.Cross(X, Y);
        float det = Vector3.Dot(X, r0);
        Vector3 q = p - T;
        return new Vector3(Vector3.Dot(r0, q), Vector3.Dot(r1, q), Vector3.Dot(r2, q)) / det;
    }

    /// <summary>M^T d: pulls a world direction back into the local frame for a support query.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public readonly Vector3 TransposeMultiply(Vector3 d) => new(Vector3.Dot(X, d), Vector3.Dot(Y, d), Vector3.Dot(Z, d));

    /// <summary>The inverse map (local = M^-1 (world - T)); M must be invertible, which S(s) and rotations are.</summary>
    public readonly Affine Inverse()
    {
        // Rows of M^-1 are the cross products of M's columns divided by det M.
        Vector3 r0 = Vector3.Cross(Y, Z), r1 = Vector3.Cross(Z, X), r2 = Vector3.Cross(X, Y);
        float inverseDet = 1f / Vector3.Dot(X, r0);
        r0 *= inverseDet;
        r1 *= inverseDet;
        r2 *= inverseDet;
        var inverse = new Affine
        {
            X = new Vector3(r0.X, r1.X, r2.X),
            Y = new Vector3(r0.Y, r1.Y, r2.Y),
            Z = new Vector3(r0.Z, r1.Z, r2.Z),
        };
        inverse.T = -inverse.TransformDirection(T);
        return inverse;
    }
}
