using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>A slide along a crease (two surfaces gravity presses the body into) keeps the body on both surfaces, never in either.</summary>
public class CreaseTests
{
    // Soak world 1_pjKHKwB8Q2, cut down: gravity turned to (0.25, 7.55, 6.26) presses a cylinder into a ceiling and a
    // wall. It slides along their crease and slows; its stretch runs down and it widens toward the crease surface, which
    // the slide did not follow (it kept only the lowest point on its support): 1.8 to 2.6 cm into it here, 7.9 mm there.
    [TestCase(3f, 0.5f, 3.3f)]
    [TestCase(3f, 0.5f, 2.5f)]
    [TestCase(3f, 2f, 2.5f)]
    public void CreaseSlide_PenetratesNeitherSurface_WhileItUnstretches(float vx, float vz, float y)
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0.25f, 7.55f, 6.26f) });
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, 3.72f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitZ, new Vector3(0f, 0f, 3.72f)));
        BodyId body = scene.Body(new BodyDef { Shape = ShapeDef.Cylinder(0.2857143f, 0.17548022f), Position = new Vector3(0f, y, 3f), Velocity = new Vector3(vx, 0f, vz) });
        double worst = double.PositiveInfinity;
        double at = 0.0;
        int slideSteps = 0;
        for (int k = 0; k < 300; k++)
        {
            scene.World.Step(1f / 30f);
            slideSteps += scene.World.GetMode(body) == BodyMode.Slide ? 1 : 0;
            double gap = scene.MinGap(body, out _);
            if (gap < worst)
            {
                worst = gap;
                at = scene.World.Time;
            }
        }

        TestContext.Out.WriteLine($"smallest gap {worst:E3} m at t = {at:F3} s; {slideSteps} steps sliding");
        // (It comes to a stop in the crease and starts again from still: its turn onto the line it falls along would swing
        // it into the crease's surfaces and is held, the axis along the crease, so it slides 20-25 of these 300 steps.)
        Assert.That(slideSteps, Is.GreaterThanOrEqualTo(15), "the body slides along the crease");
        Assert.That(worst, Is.GreaterThanOrEqualTo(-1e-4), $"penetration at t = {at:F3} s");
    }

    // A collision against a wall ends (take-off at 0.25 m/s) at the instant the floor it has queued is met, and a slide
    // starts on the floor. Gravity lies across its motion, so the slide curves and its axis turns onto its velocity
    // where the segment starts: turned at once from where the collision left it, it swung the body 8.1 cm into the wall
    // it had just left. The turn is now cut back to what keeps the body out, and retried at each segment start.
    [Test]
    public void SlideStartingBesideAWall_PenetratesNeitherSurface_WhenItsAxisTurnsOntoItsLine()
    {
        (double worst, double at) = ThrowAtCorner(1f, -2f);
        Assert.That(worst, Is.GreaterThanOrEqualTo(-1e-4), $"penetration at t = {at:F3} s");
    }

    // The same corner thrown at from other velocities (each starts slides beside the wall it has left).
    [TestCase(0.5f, -1f)]
    [TestCase(0.5f, -3f)]
    [TestCase(1.5f, -1f)]
    [TestCase(1.5f, -2f)]
    [TestCase(1.5f, -3f)]
    [TestCase(2f, -2f)]
    [TestCase(0.25f, -2f)]
    [TestCase(1f, -1f)]
    [TestCase(1f, -3f)]
    public void ThrowAtAFloorWallCorner_PenetratesNeitherSurface_WhateverItsVelocity(float vx, float vz)
    {
        (double worst, double at) = ThrowAtCorner(vx, vz);
        Assert.That(worst, Is.GreaterThanOrEqualTo(-1e-4), $"penetration at t = {at:F3} s");
    }

    // A 0.29 m cylinder thrown at a floor-wall corner with gravity across it, stepped 20 s at 30 Hz: its smallest gap to
    // either surface and when.
    private static (double Worst, double At) ThrowAtCorner(float vx, float vz)
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0.25f, -7.55f, -6.26f) });
        scene.Add(ColliderDef.Floor());
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitZ, Vector3.Zero));
        BodyId body = scene.Body(new BodyDef { Shape = ShapeDef.Cylinder(0.2857143f, 0.17548022f), Position = new Vector3(0f, 0.6f, 1f), Velocity = new Vector3(vx, 0f, vz) });
        double worst = double.PositiveInfinity;
        double at = 0.0;
        for (int k = 0; k < 600; k++)
        {
            scene.World.Step(1f / 30f);
            double gap = scene.MinGap(body, out _);
            if (gap < worst)
            {
                worst = gap;
                at = scene.World.Time;
            }
        }

        TestContext.Out.WriteLine($"smallest gap {worst:E3} m at t = {at:F3} s");
        return (worst, at);
    }
}
