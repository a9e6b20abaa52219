using System;
using StrideMatrix = Stride.Core.Mathematics.Matrix;

namespace CartoonSim.Stride;

/// <summary>Fills Stride world-matrix arrays (for instancing or for <c>TransformComponent.LocalMatrix</c>) with interpolated body poses.</summary>
public static class CartoonMatrices
{
    /// <summary>
    /// Writes the pose of <paramref name="bodies"/>[i] at <paramref name="alpha"/> of the way through the last step into
    /// <paramref name="destination"/>[i]. Entries of bodies no longer valid in the world are left unchanged.
    /// </summary>
    /// <exception cref="ArgumentException"><paramref name="destination"/> is shorter than <paramref name="bodies"/>.</exception>
    public static void Fill(CartoonWorld world, ReadOnlySpan<BodyId> bodies, float alpha, Span<StrideMatrix> destination)
    {
        ArgumentNullException.ThrowIfNull(world);
        FillAt(world, bodies, world.TimeAt(alpha), destination);
    }

    /// <summary>Writes the pose of <paramref name="bodies"/>[i] at world <paramref name="time"/> (inside the last step) into <paramref name="destination"/>[i].</summary>
    /// <exception cref="ArgumentException"><paramref name="destination"/> is shorter than <paramref name="bodies"/>.</exception>
    public static void FillAt(CartoonWorld world, ReadOnlySpan<BodyId> bodies, double time, Span<StrideMatrix> destination)
    {
        ArgumentNullException.ThrowIfNull(world);
        if (destination.Length < bodies.Length)
        {
            throw new ArgumentException($"destination has {destination.Length} entries for {bodies.Length} bodies.", nameof(destination));
        }

        for (int i = 0; i < bodies.Length; i++)
        {
            if (world.IsValid(bodies[i]))
            {
                destination[i] = world.GetPose(bodies[i], time).ToStrideMatrix();
            }
        }
    }
}
