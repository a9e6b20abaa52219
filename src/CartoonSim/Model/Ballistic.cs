using System.Numerics;
using System.Runtime.CompilerServices;

namespace CartoonSim.Model;

/// <summary>Closed-form point-mass flight: c(t) = c0 + v0 t + g t^2/2, v(t) = v0 + g t. No integration drift.</summary>
internal static class Ballistic
{
    /// <summary>Position after <paramref name="t"/> seconds.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector3 Position(Vector3 c0, Vector3 v0, Vector3 gravity, float t) => c0 + (v0 + 0.5f * t * gravity) * t;

    /// <summary>Velocity after <paramref name="t"/> seconds.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector3 Velocity(Vector3 v0, Vector3 gravity, float t) => v0 + gravity * t;

    /// <summary>
    /// The time in [0, h] at which speed is smallest (the apex along gravity), used to bound speed over an interval.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static float TimeOfMinSpeed(Vector3 v0, Vector3 gravity, float h)
    {
        float gg = gravity.LengthSquared();
        if (gg <= 0f)
        {
            return 0f;
        }

        // d|v|^2/dt = 2 v . g = 0 at t* = -(v0 . g) / |g|^2.
        float t = -Vector3.Dot(v0, gravity) / gg;
        return t < 0f ? 0f : (t > h ? h : t);
    }
}
