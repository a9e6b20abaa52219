using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 8: with r = 1 a bounce off a static collider never gains energy (the centre's rise is paid for).</summary>
public class EnergyTests
{
    private const float G = 9.81f;

    /// <summary>Energy per unit mass as a height (m): the centre's height plus v^2 / 2g.</summary>
    private static double EnergyHeight(CartoonWorld world, BodyId body)
    {
        BodyMotion m = world.GetMotion(body);
        return m.Center.Y + m.Velocity.LengthSquared() / (2.0 * G);
    }

    private static (double Start, double Max) Run(Scene scene, BodyId ball, float seconds)
    {
        double start = EnergyHeight(scene.World, ball);
        double max = start;
        for (int k = 0; k < (int)(seconds * 60f); k++)
        {
            scene.World.Step(1f / 60f);
            if (scene.World.GetMode(ball) == BodyMode.FreeSpace)
            {
                max = Math.Max(max, EnergyHeight(scene.World, ball));
            }
        }

        return (start, max);
    }

    [Test]
    public void BallInShaft_NeverGainsEnergy_In50Seconds()
    {
        // A 0.5 m ball with r = 1 bouncing between the walls of a 3 m wide shaft and its floor.
        var scene = new Scene();
        scene.Add(ColliderDef.Floor());
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-1.5f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(1.5f, 0f, 0f)));
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0f, 5f, 0f), Velocity = new Vector3(5f, 0f, 0f), Style = CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f) });
        (double start, double max) = Run(scene, ball, 50f);
        TestContext.Out.WriteLine($"shaft: energy height {start:F4} m at the start, highest {max:F4} m");
        // 1 mm: float rounding of the centre and velocity over 50 s of bounces.
        Assert.That(max, Is.LessThanOrEqualTo(start + 1e-3));
    }

    [Test]
    public void BallInCorner_NeverGainsEnergy_In50Seconds()
    {
        // Thrown into the corners of a closed 3 m box (r = 1): every hit is a wall, floor or corner hit.
        var scene = new Scene();
        scene.AddClosedBox(new Vector3(1.5f, 3f, 1.5f));
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0f, 0f, 0f), Velocity = new Vector3(6f, 1f, 5.5f), Style = CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f) });
        (double start, double max) = Run(scene, ball, 50f);
        TestContext.Out.WriteLine($"corner: energy height {start:F4} m at the start, highest {max:F4} m");
        Assert.That(max, Is.LessThanOrEqualTo(start + 1e-3));
    }
}
