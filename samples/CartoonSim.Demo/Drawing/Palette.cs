using System.Numerics;

namespace CartoonSim.Demo.Drawing;

/// <summary>Colours of the demo pictures (linear 0..1 RGB).</summary>
public static class Palette
{
    /// <summary>Plain, light background: every body colour is far from it.</summary>
    public static readonly Vector3 Background = new(0.93f, 0.95f, 0.97f);

    /// <summary>Floors and walls (half-spaces).</summary>
    public static readonly Vector3 Ground = new(0.95f, 0.90f, 0.78f);

    /// <summary>Box and hull colliders.</summary>
    public static readonly Vector3 Solid = new(0.55f, 0.62f, 0.72f);

    /// <summary>The first body's colour: a saturated red no other element uses (tests segment the ball by it).</summary>
    public static readonly Vector3 BodyRed = new(0.92f, 0.12f, 0.10f);

    private static readonly Vector3[] s_bodies =
    [
        BodyRed,
        new(0.15f, 0.45f, 0.95f),
        new(1.00f, 0.72f, 0.10f),
        new(0.20f, 0.75f, 0.35f),
        new(0.70f, 0.30f, 0.85f),
        new(0.10f, 0.75f, 0.80f),
        new(0.95f, 0.45f, 0.65f),
    ];

    /// <summary>Colour of body number <paramref name="index"/> in its scene.</summary>
    public static Vector3 Body(int index) => s_bodies[((index % s_bodies.Length) + s_bodies.Length) % s_bodies.Length];
}
