using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A body whose search crawls a hair from a surface it neither closes on nor leaves advances a fraction of each step
/// and, once behind world time (after a hitch), never catches up. Soak worlds <c>eU0NsEZn7Du2</c> (a cylinder sliding
/// along a wall it touches) and <c>4lKzAIX4Ir22</c> (a small hull squashing on a ramp 0.4 mm thin, hovering over the
/// floor the ramp lies on), both still behind world time after an 0.9 s and an 8.1 s step.
/// </summary>
public class CatchUpTests
{
    [Test]
    public void SlideAlongATouchedWall_KeepsUpWithWorldTime_WhenItMovesAlongIt()
    {
        // 3D: a cylinder (radius 0.18 m, half length 0.17 m, axis along x) slides along +x on the floor at 6.6 m/s,
        // 1 um from the wall z = 0 (inside the contact skin), not toward it. Bounded by its whole speed, each of the slide
        // search's touching steps went 5e-5 m / 6.6 m/s, and its 4,096 iterations covered 15.5 ms of each 16.7 ms step.
        const float Radius = 0.18240774f;
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        world.AddCollider(ColliderDef.Floor());
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitZ, Vector3.Zero));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(Radius, 0.16666667f),
            Position = new Vector3(0f, Radius, Radius + 1e-6f),
            Velocity = new Vector3(6.6f, 0f, 0f),
            Style = new CartoonStyle(0f, 1.3333334f, 1f, 0f, 9f, 0f).WithFriction(0.1f),
        });

        int lagging = 0;
        int sliding = 0;
        for (int k = 0; k < 60; k++)
        {
            world.Step(1f / 60f);
            lagging += world.IsLagging(body) ? 1 : 0;
            sliding += world.GetMode(body) == BodyMode.Slide ? 1 : 0;
        }

        TestContext.Out.WriteLine($"sliding {sliding} of 60 steps, lagging after {lagging}, x = {world.GetPose(body).Center.X} m, clock {world.BodyClock(body)} s at {world.Time} s");
        Assert.That(sliding, Is.GreaterThan(50), "it slides along the wall");
        Assert.That(world.GetPose(body).Center.Z, Is.EqualTo(Radius).Within(1e-4f), "beside the wall, touching it");
        Assert.That(lagging, Is.EqualTo(0), "steps that ended with the body behind world time");
    }

    [Test]
    public void BodySquashingOnAThinRamp_KeepsUpWithWorldTime_WhenItHoversOverTheFloorUnderIt()
    {
        // Planar: a ramp 2.64 m long and 0.435 mm high at its left end lies on the floor; the soak world's small hull
        // (4.8 cm tall, s_min 0.13, squash rate 18.9, never rest) lands on it at (-4.92, -0.24) m/s. Squashed, it widens
        // along the ramp at thousands of m/s at its ends, 60-110 um over the floor (the ramp's top tilts 1.65e-4 rad
        // from it): under that bound the pending search for the floor crept 0.2-1.5 ms a step.
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.Floor());
        ColliderId ramp = world.AddCollider(ColliderDef.ConvexHull(
            [new(-1.322056f, 0f, -1f), new(1.322056f, 0f, -1f), new(-1.322056f, 0f, 1f), new(1.322056f, 0f, 1f), new(-1.322056f, 0.00043541315f, -1f), new(-1.322056f, 0.00043541315f, 1f)],
            Vector3.Zero, Quaternion.Identity));
        ShapeDef hull = ShapeDef.ConvexHull(
        [
            new(0f, 0f, 0.030303031f), new(0.011954829f, 0f, 0f), new(0f, 0.023809524f, 0f), new(0f, 0f, -0.030303031f),
            new(-0.011954829f, 0f, 0f), new(0f, -0.023809524f, 0f), new(-0.0054702433f, 0.010808779f, 0.010411111f),
        ]);
        var velocity = new Vector3(-4.9161167f, -0.24f, 0f);
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = hull,
            Position = new Vector3(1.1f, 0.03f, 0f),
            Velocity = velocity,
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.Atan2(velocity.Y, velocity.X)),
            Style = new CartoonStyle(0.4317267f, 1f, 0.13155094f, 0f, 18.871372f, 1.6f).WithNeverRest(true),
        });

        int lagging = 0;
        int collisions = 0;
        for (int k = 0; k < 120; k++)
        {
            world.Step(1f / 240f);
            lagging += world.IsLagging(body) ? 1 : 0;
            foreach (CartoonEvent e in world.Events)
            {
                collisions += e.Kind == CartoonEventKind.Impact && e.Collider == ramp ? 1 : 0;
            }
        }

        TestContext.Out.WriteLine($"impacts on the ramp {collisions}, lagging after {lagging} of 120 steps, clock {world.BodyClock(body)} s at {world.Time} s");
        Assert.That(collisions, Is.GreaterThan(0), "it lands on the ramp");
        Assert.That(lagging, Is.EqualTo(0), "steps that ended with the body behind world time");
    }
}
