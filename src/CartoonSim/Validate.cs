using System;
using System.Numerics;
using System.Runtime.CompilerServices;

namespace CartoonSim;

/// <summary>Argument checks shared by every public entry point; each throws an ArgumentException-family error naming the parameter and the accepted range.</summary>
internal static class Validate
{
    public static void Finite(float value, string name)
    {
        if (!float.IsFinite(value))
        {
            Throw(name, value, "must be a finite number");
        }
    }

    public static void Finite(double value, string name)
    {
        if (!double.IsFinite(value))
        {
            throw new ArgumentOutOfRangeException(name, value, $"{name} must be a finite number.");
        }
    }

    public static void Finite(Vector3 value, string name)
    {
        if (!float.IsFinite(value.X) || !float.IsFinite(value.Y) || !float.IsFinite(value.Z))
        {
            throw new ArgumentOutOfRangeException(name, value, $"{name} must have finite components.");
        }
    }

    public static void PositiveFinite(float value, string name)
    {
        if (!(value > 0f) || !float.IsFinite(value))
        {
            Throw(name, value, "must be finite and > 0");
        }
    }

    public static void PositiveFinite(Vector3 value, string name)
    {
        if (!(value.X > 0f) || !(value.Y > 0f) || !(value.Z > 0f) ||
            !float.IsFinite(value.X) || !float.IsFinite(value.Y) || !float.IsFinite(value.Z))
        {
            throw new ArgumentOutOfRangeException(name, value, $"{name} must have finite components > 0.");
        }
    }

    public static void InRange(float value, float min, float max, string name)
    {
        if (!(value >= min && value <= max))
        {
            Throw(name, value, $"must be in [{min}, {max}]");
        }
    }

    public static void AtLeast(float value, float min, string name)
    {
        if (!(value >= min) || !float.IsFinite(value))
        {
            Throw(name, value, $"must be finite and >= {min}");
        }
    }

    public static void UnitQuaternion(Quaternion q, string name)
    {
        if (!float.IsFinite(q.X) || !float.IsFinite(q.Y) || !float.IsFinite(q.Z) || !float.IsFinite(q.W))
        {
            throw new ArgumentOutOfRangeException(name, q, $"{name} must have finite components.");
        }

        float len = q.Length();
        if (MathF.Abs(len - 1f) > 1e-3f)
        {
            throw new ArgumentOutOfRangeException(name, q, $"{name} must be a unit quaternion (length 1 +/- 1e-3), got length {len}.");
        }
    }

    public static void UnitVector(Vector3 v, string name)
    {
        Finite(v, name);
        float len = v.Length();
        if (MathF.Abs(len - 1f) > 1e-3f)
        {
            throw new ArgumentOutOfRangeException(name, v, $"{name} must be a unit vector (length 1 +/- 1e-3), got length {len}.");
        }
    }

    [MethodImpl(MethodImplOptions.NoInlining)]
    private static void Throw(string name, float value, string range) =>
        throw new ArgumentOutOfRangeException(name, value, $"{name} {range}; got {value}.");
}
