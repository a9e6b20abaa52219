using System;
using System.Numerics;
using System.Runtime.CompilerServices;

namespace CartoonSim.Model;

/// <summary>The free-space stretch rule (paper §3.2) and the deformation scale it drives (§3.1).</summary>
public static class Stretch
{
    /// <summary>
    /// Free-space stretch <c>s = (k_str |v| s_max + 1) / (k_str |v| + 1)</c>: 1 at rest, tending to s_max as speed grows.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static float FreeSpace(float speed, float maxStretch, float stretchRate)
    {
        float k = stretchRate * speed;
        return (k * maxStretch + 1f) / (k + 1f);
    }

    /// <summary>Free-space stretch for a speed under a style.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static float FreeSpace(float speed, in CartoonStyle style) => FreeSpace(speed, style.MaxStretch, style.StretchRate);

    /// <summary>
    /// The scale along the deformation axes for stretch <paramref name="s"/>: (s, 1/sqrt s, 1/sqrt s) for
    /// <see cref="DeformationMode.Volume"/> (det 1), (s, 1/s, 1) for <see cref="DeformationMode.Planar"/> (area 1 in the plane).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector3 Scale(float s, DeformationMode mode)
    {
        if (mode == DeformationMode.Volume)
        {
            float lateral = 1f / MathF.Sqrt(s);
            return new Vector3(s, lateral, lateral);
        }

        return new Vector3(s, 1f / s, 1f);
    }

    /// <summary>
    /// The lateral scale at stretch <paramref name="s"/>: 1/sqrt(s) in <see cref="DeformationMode.Volume"/>, 1/s in
    /// <see cref="DeformationMode.Planar"/>; at s below 1 it is the largest scale of the deformation.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static float MaxLateral(float s, DeformationMode mode) => mode == DeformationMode.Volume ? 1f / MathF.Sqrt(s) : 1f / s;
}
