using System;
using System.Numerics;
using CartoonSim.Model;

namespace CartoonSim.Benchmarks.Floor;

/// <summary>
/// Gravity as the floor kernels use it, with what the steep-path rule of <see cref="Alignment.AlignAlongPath"/> derives
/// from it once per step (CartoonSim derives it per body, in the rare calls that need it): its length, the squared
/// <see cref="Alignment.SteepSpeed"/> and the unit direction down.
/// </summary>
public readonly struct FreeFlightGravity
{
    /// <summary>Gravity <paramref name="gravity"/> (m/s²) and its derived constants, computed as AlignAlongPath computes them.</summary>
    public FreeFlightGravity(Vector3 gravity)
    {
        X = gravity.X;
        Y = gravity.Y;
        Z = gravity.Z;
        float gg = (X * X) + (Y * Y) + (Z * Z);
        // (A gravity whose square underflows has no direction: AlignAlongPath then aligns onto the velocity.)
        HasDirection = gg > 1e-30f;
        Length = MathF.Sqrt(gg);
        float steep = Alignment.SteepSpeed(Length);
        SteepSquared = steep * steep;
        float inverse = 1f / Length;
        DownX = X * inverse;
        DownY = Y * inverse;
        DownZ = Z * inverse;
    }

    /// <summary>Gravity's x component (m/s²).</summary>
    public float X { get; }

    /// <summary>Gravity's y component (m/s²).</summary>
    public float Y { get; }

    /// <summary>Gravity's z component (m/s²).</summary>
    public float Z { get; }

    /// <summary>|g| (m/s²).</summary>
    public float Length { get; }

    /// <summary>True when |g|² &gt; 1e-30: the steep-path rule applies.</summary>
    public bool HasDirection { get; }

    /// <summary>The squared steep speed (m²/s²): a path slower than it across gravity is steep.</summary>
    public float SteepSquared { get; }

    /// <summary>Unit gravity's x component (g · (1 / |g|)).</summary>
    public float DownX { get; }

    /// <summary>Unit gravity's y component.</summary>
    public float DownY { get; }

    /// <summary>Unit gravity's z component.</summary>
    public float DownZ { get; }
}
