using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A colliding body in a slot (the surface it squashes on and a second one facing it) is kept out of the second by its
/// pending-contact push and by a turn that never stands it up across the slot.
/// </summary>
public class SlotTests
{
    // Soak world awRufm1byCy1, cut down (planar): a rigid cylinder (0.58 m across, 0.63 m long) created overlapping a
    // box is pushed out into the 0.635 m slot between the box and a wall and meets the box at zero speed. Its collision
    // turned it about the contact from upright to lying across the slot, where it spans 0.68 m: it pressed 4.3 cm into
    // the wall (0.20 m here). The turn is now cut back to the part that keeps it out of the wall.
    [Test]
    public void RigidCylinderInASlot_StaysOutOfTheWall_WhenItsCollisionWouldTurnItAcross()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        const float Half = 1.7450547f;
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-Half, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(Half, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -Half, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, Half, 0f)));
        // (The generator's round-off kept: the box is off the body's line by 9e-25 m and 1e-26 rad.)
        scene.Add(ColliderDef.Box(new Vector3(0.9304975f, 8.889309E-25f, 0f), new Vector3(0.17925493f, 0.39886966f, 1f), Quaternion.Normalize(new Quaternion(0f, 0f, 1.232E-26f, 1f))));
        for (int k = 0; k < 10; k++)
        {
            scene.World.Step(1f / 240f);
        }

        BodyId body = scene.Body(new BodyDef { Shape = ShapeDef.Cylinder(0.29208162f, 0.31428573f, 7), Style = CartoonStyle.Rigid, Position = new Vector3(1.0472225f, 0f, 0f) });
        (double worst, double at, int which) = Run(scene, body, 1f / 240f, 480);
        Assert.That(worst, Is.GreaterThanOrEqualTo(-1e-4), $"penetration of collider {which} at t = {at:F3} s");
    }

    // Soak world 4j7nvfmmbhP2, cut down (planar): a cylinder created inside a thin hull, under a box closer than its
    // width, is pushed out onto the hull's top vertex and collides there at zero speed, stretched along its motion, with
    // the box's corner queued. The collision turned it up into the box; the push out of the corner's plane (facing the
    // hull's top within 8 degrees) ran along the primary, 0.7 m in 4 ms and metres a frame (the centre jumped between
    // x = -0.6 and 3.5 m; here it reached 3.55 m), and left it 0.2-0.3 m inside the box while off the hull. The turn is now cut back where it stands the body up
    // across the slot.
    [Test]
    public void CylinderStretchedInASlot_StaysInTheSlot_WhenItsCollisionWouldTurnItUp()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-5.5f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(5.5f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -5.5f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, 5.5f, 0f)));
        Vector3[] hull = [new(0.05172602f, 0f, 0f), new(-0.05172602f, 0f, 0f), new(0f, 0.6777245f, 0f), new(0f, -0.6777245f, 0f), new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.02586301f, 0.33886224f, 0.5f)];
        // (The generator's round-off kept: the hull's vertex and the box are off the axis by 4e-40 m and 7e-12 rad.)
        scene.Add(ColliderDef.ConvexHull(hull, new Vector3(3.92809E-40f, -0.42307693f, 0f), Quaternion.Normalize(new Quaternion(0f, 0f, -1.1896674E-38f, 1f))));
        scene.Add(ColliderDef.Box(new Vector3(2.54485E-29f, 0.89534885f, 0f), new Vector3(0.11537738f, 0.18333334f, 1f), Quaternion.Normalize(new Quaternion(0f, 0f, -7.103507E-12f, 1f))));
        var style = new CartoonStyle(0f, 3f, 0.35714287f, 0.84079134f, 13f, 0.7887324f).WithFriction(0.46153846f);
        BodyId body = scene.Body(new BodyDef { Shape = ShapeDef.Cylinder(0.3529412f, 0.33958542f, 7), Style = style, Orientation = new Quaternion(0f, 0f, 0.95739394f, 0.2887851f), Velocity = new Vector3(-2.1443632f, 0f, 0f) });
        // The body does not fit the slot (0.46 m, it is 0.7 m across and stretches to 2.04 m): it may press into the box
        // only while it squashes on the hull (a squeezed slot, docs/reliability.md), never pushed off along the slot.
        double farthest = 0.0, worstLoose = double.PositiveInfinity;
        for (int k = 0; k < 60; k++)
        {
            scene.World.Step(1f / 30f);
            farthest = Math.Max(farthest, Math.Abs(scene.World.GetPose(body).Center.X));
            double box = scene.Gap(body, 5);
            if (scene.Gap(body, 4) > 1e-3)
            {
                worstLoose = Math.Min(worstLoose, box);
            }
        }

        TestContext.Out.WriteLine($"farthest |x| {farthest:F3} m; deepest in the box off the hull {worstLoose:E3} m");
        Assert.That(farthest, Is.LessThan(0.5), "the centre's distance along the slot from the hull's vertex");
        Assert.That(worstLoose, Is.GreaterThanOrEqualTo(-1e-4), "in the box while not squashing on the hull");
    }

    // Soak world 8LTFYQwvwwj1, cut down (planar): a hull body lands on the floor at 1.9 m/s between a wall and the tip of
    // a low floor ramp (8 cm high over 2 m) and squashes to s = 0.29, 3.4 times as wide, with both queued. The ramp was
    // queued by its tip's plane, upright across the floor: pushed out of the wall, the body was held by that plane, the
    // two could not both be served, and the body ended 0.54 m inside the wall (0.35 m here). The tip's plane no longer bounds the push
    // out of the wall; the ramp itself does, where that push leaves the body (over the ramp, a few cm up).
    [Test]
    public void BodySquashingBesideALowRampsTip_StaysOutOfTheWall()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -1.9909382f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(1.9909382f, 0f, 0f)));
        Vector3[] ramp = [new(-0.9954691f, 0f, -1f), new(0.9954691f, 0f, -1f), new(-0.9954691f, 0f, 1f), new(0.9954691f, 0f, 1f), new(-0.9954691f, 0.07990196f, -1f), new(-0.9954691f, 0.07990196f, 1f)];
        scene.Add(ColliderDef.ConvexHull(ramp, new Vector3(0f, -1.9909382f, 0f), Quaternion.Identity));
        Vector3[] shape = [new(0f, -0.2835821f, 0f), new(0.24285714f, 0f, 0f), new(0f, 0f, 0.24849236f), new(0f, 0.2835821f, 0f), new(-0.24285714f, 0f, 0f), new(0f, 0f, -0.24849236f), new(0.120298564f, -0.045841392f, -0.08551154f)];
        var style = new CartoonStyle(0.16252863f, 1.7134371f, 0.23451754f, 1f, 9.21875f, 0.30871987f).WithFriction(0.24193548f);
        BodyId body = scene.Body(new BodyDef { Shape = ShapeDef.ConvexHull(shape), Style = style, Position = new Vector3(0.87018764f, -1.7477231f, 0f), Velocity = new Vector3(4.7018f, -1.383f, 0f) });
        (double worst, double at, int which) = Run(scene, body, 1f / 60f, 120);
        Assert.That(worst, Is.GreaterThanOrEqualTo(-1e-4), $"penetration of collider {which} at t = {at:F3} s");
    }

    private static (double Worst, double At, int Which) Run(Scene scene, BodyId body, float dt, int steps)
    {
        double worst = double.PositiveInfinity;
        double at = 0.0;
        int which = -1;
        for (int k = 0; k < steps; k++)
        {
            scene.World.Step(dt);
            double gap = scene.MinGap(body, out int collider);
            if (gap < worst)
            {
                worst = gap;
                at = scene.World.Time;
                which = collider;
            }
        }

        TestContext.Out.WriteLine($"smallest gap {worst:E3} m (collider {which}) at t = {at:F3} s");
        return (worst, at, which);
    }
}
