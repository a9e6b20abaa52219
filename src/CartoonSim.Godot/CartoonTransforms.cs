using System;
using GodotTransform3D = Godot.Transform3D;

namespace CartoonSim.Godot;

/// <summary>Interpolated body poses as Godot transforms: pure functions, no scene tree or engine runtime needed.</summary>
public static class CartoonTransforms
{
    /// <summary>The transform of <paramref name="body"/> at <paramref name="alpha"/> of the way through the last step.</summary>
    public static GodotTransform3D TransformAt(CartoonWorld world, BodyId body, float alpha)
    {
        ArgumentNullException.ThrowIfNull(world);
        return world.GetPose(body, world.TimeAt(alpha)).ToGodotTransform();
    }

    /// <summary>
    /// Writes the transform of <paramref name="bodies"/>[i] at world <paramref name="time"/> (inside the last step) into
    /// <paramref name="destination"/>[i]. Entries of bodies no longer valid in the world are left unchanged.
    /// </summary>
    /// <exception cref="ArgumentException"><paramref name="destination"/> is shorter than <paramref name="bodies"/>.</exception>
    public static void FillAt(CartoonWorld world, ReadOnlySpan<BodyId> bodies, double time, Span<GodotTransform3D> destination)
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
                destination[i] = world.GetPose(bodies[i], time).ToGodotTransform();
            }
        }
    }
}
