using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A colliding body whose contact point lies a hair from a second wall pivots about that point, so its gap to the wall
/// stays where it is, just outside the contact skin. The pending-contact search must count that as touching (and queue
/// the wall) rather than crawl toward it in steps its loose collision bound allows.
/// </summary>
public class PivotBesideWallTests
{
    // Soak world 2cadIHzEnkG1, cut down to its one lagging body (3D, a 4 m box with three hulls, 1/60 s steps): a 0.19 m
    // four-sided cylinder thrown at 14.5 m/s ends up cartwheeling along the crease of the floor and the far wall (z = 2),
    // a zero-speed collision with that wall after every take-off. At 2.5607 s the contact point is 47 um from the left
    // wall (x = -2); the body turns about it, so its gap to the left wall stays 4.71e-5 m, while the collision's bound
    // (its 180 degree turn, one pending push: 500 m/s for a body moving at 5 m/s) let the search advance 1.5e-7 s a
    // step. Every step the search ran out of its 4096 iterations 0.6 ms on and the body lagged world time for good.
    [Test]
    public void BodyPivotingBesideAWall_KeepsUpWithWorldTime_WhenItsGapStaysWithinTheSlack()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-2f, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(2f, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -2f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, 2f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitZ, new Vector3(0f, 0f, -2f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitZ, new Vector3(0f, 0f, 2f)));
        // (The generator's round-off kept in the hulls' poses.)
        world.AddCollider(ColliderDef.ConvexHull(
            [new(0.32210454f, 0f, 0f), new(-0.32210454f, 0f, 0f), new(0f, 0.3794543f, 0f), new(0f, -0.3794543f, 0f), new(0f, 0f, 0.39697555f), new(0f, 0f, -0.39697555f), new(0.16105227f, 0.18972716f, 0.19848777f)],
            new Vector3(7.646E-13f, 7.842E-13f, 0.09475362f), Quaternion.Normalize(new Quaternion(-9.987369E-13f, -1.3132716E-12f, -1.8132001E-12f, 1f))));
        world.AddCollider(ColliderDef.ConvexHull(
            [new(0.4173069f, 0f, 0f), new(-0.4173069f, 0f, 0f), new(0f, 0.4f, 0f), new(0f, -0.4f, 0f), new(0f, 0f, 0.09142857f), new(0f, 0f, -0.09142857f), new(0.20865345f, 0.2f, 0.045714285f)],
            new Vector3(-0.19444445f, 3.08E-07f, -0.42857143f), Quaternion.Normalize(new Quaternion(0.24701165f, 0f, -0.41089427f, 0.87758255f))));
        world.AddCollider(ColliderDef.ConvexHull(
            [new(0.20877445f, 0f, 0f), new(-0.20877445f, 0f, 0f), new(0f, 0.088100396f, 0f), new(0f, -0.088100396f, 0f), new(0f, 0f, 0.4f), new(0f, 0f, -0.4f), new(0.10438722f, 0.044050198f, 0.2f)],
            new Vector3(1.0743563f, 0f, 0f), Quaternion.Normalize(new Quaternion(-1.9407399E-15f, 1.3366459E-15f, 1.9725792E-31f, 1f))));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.19144504f, 0.05102041f, 4),
            Position = new Vector3(-1.9490252E-14f, -1.043055E-26f, 0f),
            Orientation = Quaternion.Normalize(new Quaternion(0.0005629497f, -1.9906406E-10f, 0.016656386f, 0.9998611f)),
            Velocity = new Vector3(0f, -5.5861317E-05f, 14.485167f),
            Style = new CartoonStyle(6.118E-26f, 2.1678436f, 0.30335587f, 0.5837358f, 15f, 0.5625f).WithFriction(0.4091f),
        });

        // 3 s: the body reaches the corner at 2.56 s; before, it was 0.49 s behind world time at 3.07 s (0.6 ms a step).
        int lagging = 0;
        for (int k = 0; k < 184; k++)
        {
            world.Step(1f / 60f);
            lagging += world.IsLagging(body) ? 1 : 0;
        }

        Assert.That(lagging, Is.EqualTo(0), "steps that ended with the body behind world time");
        Assert.That(world.BodyClock(body), Is.EqualTo(world.Time));
    }
}
