using System;
using System.Numerics;

namespace CartoonSim.Tests.Reliability;

/// <summary>A double-precision vector for measurements far from the origin (the published pose is float).</summary>
internal readonly record struct Vector3D(double X, double Y, double Z)
{
    public Vector3D(Vector3 v)
        : this(v.X, v.Y, v.Z)
    {
    }

    public static Vector3D operator +(Vector3D a, Vector3D b) => new(a.X + b.X, a.Y + b.Y, a.Z + b.Z);

    public static Vector3D operator -(Vector3D a, Vector3D b) => new(a.X - b.X, a.Y - b.Y, a.Z - b.Z);

    public static Vector3D operator -(Vector3D a) => new(-a.X, -a.Y, -a.Z);

    public static Vector3D operator *(Vector3D a, double s) => new(a.X * s, a.Y * s, a.Z * s);

    public static double Dot(Vector3D a, Vector3D b) => a.X * b.X + a.Y * b.Y + a.Z * b.Z;

    public static Vector3D Cross(Vector3D a, Vector3D b) => new(a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X);

    public double Length() => Math.Sqrt(Dot(this, this));

    public Vector3D Normalized() => Length() > 0 ? this * (1.0 / Length()) : new Vector3D(0, 1, 0);

    /// <summary>A unit vector perpendicular to this (unit) one.</summary>
    public Vector3D AnyPerpendicular()
    {
        Vector3D other = Math.Abs(X) < 0.9 ? new Vector3D(1, 0, 0) : new Vector3D(0, 1, 0);
        return Cross(this, other).Normalized();
    }
}
