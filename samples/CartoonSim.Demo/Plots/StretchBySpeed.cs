using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Scenes;
using CartoonSim.Shapes;

namespace CartoonSim.Demo.Plots;

/// <summary>One preset's free-space stretch against speed, measured on a real world.</summary>
/// <param name="Preset">The preset's scene-file name (<see cref="StylePresets.Names"/>).</param>
/// <param name="Style">The preset.</param>
/// <param name="Speeds">Speeds, m/s.</param>
/// <param name="Stretches">The stretch s a body flying at each speed has, as <see cref="CartoonWorld.GetPose(BodyId)"/> reports it.</param>
public sealed record StretchBySpeed(string Preset, CartoonStyle Style, double[] Speeds, double[] Stretches)
{
    /// <summary>The fastest speed measured, m/s (the Figure 1 impact is 13.8 m/s).</summary>
    public const double MaxSpeed = 60;

    /// <summary>
    /// Measures every preset: one body per speed (0 to <see cref="MaxSpeed"/> m/s in steps of 0.5) in a world without
    /// gravity or colliders, stepped once; its stretch is the free-space rule's, read back through the public API.
    /// </summary>
    public static IReadOnlyList<StretchBySpeed> MeasurePresets()
    {
        var curves = new List<StretchBySpeed>();
        foreach (string name in StylePresets.Names)
        {
            StylePresets.TryGetStyle(name, out CartoonStyle style);
            curves.Add(Measure(name, style));
        }

        return curves;
    }

    /// <summary>Measures one style.</summary>
    public static StretchBySpeed Measure(string name, CartoonStyle style)
    {
        int count = (int)(MaxSpeed / 0.5) + 1;
        var world = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, BodyCapacity = count });
        var bodies = new BodyId[count];
        var speeds = new double[count];
        for (int i = 0; i < count; i++)
        {
            speeds[i] = i * 0.5;
            bodies[i] = world.CreateBody(new BodyDef
            {
                Shape = ShapeDef.Sphere(0.5f), Position = new Vector3(0, 0, 3f * i), Velocity = new Vector3((float)speeds[i], 0, 0), Style = style,
            });
        }

        world.Step(1f / 60f);
        var stretches = Array.ConvertAll(bodies, b => (double)world.GetPose(b).Stretch);
        return new StretchBySpeed(name, style, speeds, stretches);
    }
}
