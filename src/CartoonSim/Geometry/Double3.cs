using System;
using System.Numerics;
using System.Runtime.CompilerServices;

namespace CartoonSim.Geometry;

/// <summary>
/// A double-precision vector. Absolute positions (body centres, collider poses, contact points) are kept in double so
/// every guarantee holds far from the origin; the narrow phase works in float relative to a nearby local origin.
/// Near parallel faces GJK's simplex arithmetic also runs in double (each step improves |v|² by less than float resolves).
/// </summary>
internal readonly struct Double3 : IEquatable<Double3>
{
    /// <summary>Components.</summary>
    public readonly double X, Y, Z;

    /// <summary>Creates a vector from components.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public Double3(double x, double y, double z)
    {
        X = x;
        Y = y;
        Z = z;
    }

    /// <summary>Exact widening of a float vector.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public Double3(Vector3 v)
    {
        X = v.X;
        Y = v.Y;
        Z = v.Z;
    }

    /// <summary>The zero vector.</summary>
    public static Double3 Zero => default;

    /// <summary>Sum.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Double3 operator +(Double3 a, Double3 b) => new(a.X + b.X, a.Y + b.Y, a.Z + b.Z);

    /// <summary>A float offset added to a double position (the offset is widened exactly).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Double3 operator +(Double3 a, Vector3 b) => new(a.X + b.X, a.Y + b.Y, a.Z + b.Z);

    /// <summary>Difference.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Double3 operator -(Double3 a, Double3 b) => new(a.X - b.X, a.Y - b.Y, a.Z - b.Z);

    /// <summary>A float offset subtracted from a double position.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Double3 operator -(Double3 a, Vector3 b) => new(a.X - b.X, a.Y - b.Y, a.Z - b.Z);

    /// <summary>Negation.</summary>
    public static Double3 operator -(Double3 a) => new(-a.X, -a.Y, -a.Z);

    /// <summary>Scaling.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Double3 operator *(double s, Double3 a) => new(a.X * s, a.Y * s, a.Z * s);

    /// <summary>Scaling.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Double3 operator *(Double3 a, double s) => new(a.X * s, a.Y * s, a.Z * s);

    /// <summary>Exact equality.</summary>
    public static bool operator ==(Double3 a, Double3 b) => a.Equals(b);

    /// <summary>Inequality.</summary>
    public static bool operator !=(Double3 a, Double3 b) => !a.Equals(b);

    /// <summary>Dot product.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static double Dot(Double3 a, Double3 b) => a.X * b.X + a.Y * b.Y + a.Z * b.Z;

    /// <summary>Dot product with a float vector.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static double Dot(Double3 a, Vector3 b) => a.X * b.X + a.Y * b.Y + a.Z * b.Z;

    /// <summary>Cross product.</summary>
    public static Double3 Cross(Double3 a, Double3 b) => new(a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X);

    /// <summary>Squared length.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public double LengthSquared() => X * X + Y * Y + Z * Z;

    /// <summary>Length.</summary>
    public double Length() => Math.Sqrt(LengthSquared());

    /// <summary>Rounded to the nearest float vector.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public Vector3 ToVector3() => new((float)X, (float)Y, (float)Z);

    /// <summary>
    /// Rounded to a float vector on the side of <paramref name="normal"/>: each component rounds toward the normal's sign,
    /// so the rounded point lies no closer to (or deeper into) a surface with that outward normal than this one.
    /// </summary>
    public Vector3 ToVector3Outward(Vector3 normal) => new(RoundToward(X, normal.X), RoundToward(Y, normal.Y), RoundToward(Z, normal.Z));

    /// <summary>True when every component is finite.</summary>
    public bool IsFinite() => double.IsFinite(X) && double.IsFinite(Y) && double.IsFinite(Z);

    /// <inheritdoc />
    public bool Equals(Double3 other) => X.Equals(other.X) && Y.Equals(other.Y) && Z.Equals(other.Z);

    /// <inheritdoc />
    public override bool Equals(object? obj) => obj is Double3 other && Equals(other);

    /// <inheritdoc />
    public override int GetHashCode() => HashCode.Combine(X, Y, Z);

    /// <inheritdoc />
    public override string ToString() => $"<{X}, {Y}, {Z}>";

    private static float RoundToward(double value, float direction)
    {
        float nearest = (float)value;
        if (direction > 0f && nearest < value)
        {
            return MathF.BitIncrement(nearest);
        }

        if (direction < 0f && nearest > value)
        {
            return MathF.BitDecrement(nearest);
        }

        return nearest;
    }
}
