using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A body taking off from a wall or a ceiling at the bounce floor while it touches a second one, queued, that this
/// velocity closes on, and that gravity does not press it onto, leaves both instead of being handed to the second at
/// once. Soak world 50TUiWnbMnp1: a small cylinder created inside a diamond hull was pushed out below it, its top's two
/// corners touching the lower faces of two overlapping diamond hulls, an overhang like a roof's ridge seen from below
/// (normals n5 = (-0.7575, -0.6528) and n6 = (0.7081, -0.7061), 94.3 degrees apart, n5 . n6 = -0.0746). Each take-off
/// left one face at the bounce floor along its normal, which closes on the other face at 0.001 x 0.0746 = 7.5e-5 m/s:
/// handed over at the same instant, a collision of 0.18 ms, left along that normal into the first face again, and so on.
/// Gravity acts only in free flight, which never lasted: it hung under the ridge from t = 0.0195 s, 85-97 events every
/// 1/240 s step, over its budget every other step (its clock 0.1-0.3 ms behind world time), and still behind after the
/// run's ten closing 1/60 s steps, each needing four times that (CatchesUp). Soak world fmyJWVc9j5A1 is the same pinch
/// between a box's upright face (a wall) and a hull's lower face (a ceiling), 141 degrees apart.
/// </summary>
public class OverhangPinchTests
{
    private static readonly Vector3 N5 = Vector3.Normalize(new Vector3(-0.86248004f, -0.7432373f, 0f));
    private static readonly Vector3 N6 = Vector3.Normalize(new Vector3(0.99301964f, -0.99019986f, 0f));

    [Test]
    public void CylinderUnderAnOverhangRidge_FallsFromIt_WhenLeavingOneFaceClosesOnTheOther()
    {
        // The soak world cut down to its three hulls and the one body (the world's other bodies pass through it, its box
        // walls are far from it). The body is created inside all three; its placement pushes it out below the ridge.
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.ConvexHull(Diamond(1.0290116f, 0.72907776f), new Vector3(0f, 0.4849228f, 0f), new Quaternion(0f, 0f, 0.02839358f, 0.99959683f)));
        world.AddCollider(ColliderDef.ConvexHull(Diamond(0.7432373f, 0.86248004f), Vector3.Zero, Quaternion.Identity));
        world.AddCollider(ColliderDef.ConvexHull(Diamond(0.99019986f, 0.99301964f), new Vector3(-0.8683591f, 0f, 0f), Quaternion.Identity));
        CartoonStyle style = new CartoonStyle(0.87773323f, 3f, 0.71847993f, 0.24394071f, 6.457143f, 2.456E-34f).WithFriction(1.358209f);
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.071428575f, 0.05882353f),
            Position = Vector3.Zero,
            Velocity = new Vector3(0f, 0.014705882f, 0f),
            Style = style,
        });

        // Placed out of the first hull, below the ridge: its top corners touch both lower faces.
        Vector3 placed = world.GetPose(body).Center;
        const float dt = 1f / 240f;
        (double leftAt, _, int most, int lagged) = TakeOffCount.Step(world, body, dt, 12);

        Vector3 v = world.GetMotion(body).Velocity;
        Vector3 c = world.GetPose(body).Center;
        TestContext.Out.WriteLine($"placed at {placed}; left at {leftAt}; at most {most} events a step, lagging after {lagged}; {world.GetMode(body)} at {c}, v {v}, t = {world.Time}");
        Assert.Multiple(() =>
        {
            // Its first collision (on n5, n6 queued) ends at t = 0.0195 s, in the fifth step. Before, it was handed between
            // the two faces from there on: up to 97 events a step, lagging after 4 of the 12 steps, in a collision at the end.
            Assert.That(lagged, Is.EqualTo(0), "steps that ended with the body behind world time");
            Assert.That(most, Is.LessThanOrEqualTo(4), "events in one step (impact, queued, maximum squash, take-off)");
            Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.FreeSpace));
            // Left both faces: along n5 at the bounce floor it had, along n6 at the bounce floor the queued face gets, in the
            // plane of the two normals: v0 = 0.001 n5 + b (n6 - c n5), c = n5 . n6, b = (0.001 c' + 0.001) / (1 - c^2) with
            // c' = -c the closing; then it falls freely: v = v0 + g (t - t_off).
            float cn = Vector3.Dot(N5, N6);
            float b = (-0.001f * cn + 0.001f) / (1f - cn * cn);
            Vector3 v0 = 0.001f * N5 + b * (N6 - cn * N5);
            Assert.That(v.X, Is.EqualTo(v0.X).Within(1e-6f), "no speed along the ridge but its take-off's");
            Assert.That(v.Y, Is.EqualTo(v0.Y - 9.81 * (world.Time - leftAt)).Within(1e-5), "falling freely since it left");
            Assert.That(Vector3.Dot(v0, N5), Is.EqualTo(0.001f).Within(1e-7f), "leaving n5 at the bounce floor");
            Assert.That(Vector3.Dot(v0, N6), Is.EqualTo(0.001f).Within(1e-7f), "leaving n6 at the bounce floor");
        });
    }

    [Test]
    public void BoxUnderAHullOverhang_FallsBesideAWall_WhenLeavingOneClosesOnTheOther()
    {
        // Soak world fmyJWVc9j5A1 cut down to its box collider, its turned diamond hull and the one body (the world's other
        // bodies pass through it, its walls are far from it), at the origin. A rigid box body (s_min = 1) created inside the
        // box collider is pushed out onto its upright right face (nW = +x, a wall: gravity along it is 0), under the hull's
        // lower-left face (nH = (-0.778, -0.628), a ceiling), the two 141 degrees apart (nW . nH = -0.778). It bounces
        // between them, slower each time, until at t = 0.4616 s each take-off leaves one at the bounce floor along its
        // normal and closes on the other at 0.001 x 0.778 m/s: handed over at once, 0.17-0.2 ms a collision, gravity never
        // acting; 344 events every 1/30 s step, over its budget (128, twice that while it lags), its clock falling further
        // behind world time every step.
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.Box(Vector3.Zero, new Vector3(0.455625951f, 1.09376109f, 1f), Quaternion.Identity));
        Quaternion turn = new Quaternion(0f, 0f, -0.853923202f, 0.520399034f);
        world.AddCollider(ColliderDef.ConvexHull(Diamond(0.30284676f, 0.69004792f), new Vector3(1.29568624f, 0f, 0f), turn));
        var style = new CartoonStyle(0.522211194f, 2f, 1f, 0.845035076f, 14.4285717f, 1f).WithFriction(1.54185963f);
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.347387463f, 0.274416476f, 0.0740847439f)),
            Position = Vector3.Zero,
            Velocity = new Vector3(-0.0389921106f, 0.409914345f, 0f),
            Style = style,
        });

        (double leftAt, _, int most, int lagged) = TakeOffCount.Step(world, body, 1f / 30f, 24);

        Vector3 v = world.GetMotion(body).Velocity;
        Vector3 c = world.GetPose(body).Center;
        TestContext.Out.WriteLine($"left at {leftAt}; at most {most} events a step, lagging after {lagged}; {world.GetMode(body)} at {c}, v {v}, t = {world.Time}");
        Assert.Multiple(() =>
        {
            // Before, from the 14th step on: 344 events a step, lagging after 10 of the 24 steps, in a collision at the end.
            Assert.That(lagged, Is.EqualTo(0), "steps that ended with the body behind world time");
            Assert.That(most, Is.LessThanOrEqualTo(4), "events in one step (impact, queued, maximum squash, take-off)");
            Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.FreeSpace));
            // Its last take-off leaves the hull's face at the bounce floor along nH and the wall at the bounce floor too, in
            // the plane of the two: v0 = 0.001 nH + b (nW - c nH), c = nH . nW, b = (-0.001 c + 0.001) / (1 - c^2); then it
            // falls freely beside the wall: v = v0 + g (t - t_off).
            Vector3 nH = Vector3.Transform(Vector3.Normalize(new Vector3(0.69004792f, -0.30284676f, 0f)), turn);
            Vector3 nW = Vector3.UnitX;
            float cn = Vector3.Dot(nH, nW);
            float b = (-0.001f * cn + 0.001f) / (1f - cn * cn);
            Vector3 v0 = 0.001f * nH + b * (nW - cn * nH);
            Assert.That(v.X, Is.EqualTo(v0.X).Within(1e-6f), "no speed across but its take-off's");
            Assert.That(v.Y, Is.EqualTo(v0.Y - 9.81 * (world.Time - leftAt)).Within(1e-5), "falling freely since it left");
            Assert.That(Vector3.Dot(v0, nH), Is.EqualTo(0.001f).Within(1e-7f), "leaving the hull's face at the bounce floor");
            Assert.That(Vector3.Dot(v0, nW), Is.EqualTo(0.001f).Within(1e-7f), "leaving the wall at the bounce floor");
        });
    }

    [Test]
    public void BoxUnderTwoOverhangs_FallsFromThem_WhenItsCollisionQueuesNeither()
    {
        // Soak world 7Aj2uu-RJxj2 cut down to its three diamond hulls and the one body (the world's other bodies pass
        // through it, its walls and floor hulls are far from it). A frictionless never-rest box (restitution 0.49, its
        // squash rate 8) created upright inside the hull at the origin, rising at 1.2e-9 m/s, is placed out of it below the
        // overhang of the other two, lying across, its top corners on their lower faces (nA = (-0.766, -0.643) of the hull
        // on the right, nB = (0.710, -0.704) of the slightly turned one on the left, 95.2 degrees apart, nA . nB = -0.0916).
        // Its collision on nA at 7.9e-10 m/s plays in no time, so it queues nothing, and ends 2.2 mm clear of nB; its
        // take-off leaves nA at the bounce floor along nA, and the turn onto that line, cut where its corner touches nB,
        // leaves it closing on nB at 0.001 x 0.0916 m/s: the time of impact met nB at the same instant, whose take-off
        // closed on nA, and so on: 258 events every 1/30 s step, its clock never leaving 0 (CatchesUp).
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.ConvexHull(Diamond(0.530719f, 0.6328104f), new Vector3(0.9598997f, 0.07956105f, 0f), Quaternion.Identity));
        Quaternion turn = new Quaternion(0f, 0f, -0.0017327593f, 0.9999985f);
        world.AddCollider(ColliderDef.ConvexHull(Diamond(0.59729f, 0.606536f), new Vector3(-0.20241603f, 0f, 0f), turn));
        world.AddCollider(ColliderDef.ConvexHull(Diamond(0.70888895f, 0.36306733f), Vector3.Zero, Quaternion.Identity));
        var style = new CartoonStyle(0.49371672f, 3f, 0.8f, 0f, 8f, 0f).WithFriction(0f).WithNeverRest(true);
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.15456682f, 0.3905906f, 0.055555556f)),
            Position = new Vector3(0.22504772f, 0f, 0f),
            Velocity = new Vector3(0f, 1.2232244e-9f, 0f),
            Style = style,
        });

        (double leftAt, _, int most, int lagged) = TakeOffCount.Step(world, body, 1f / 30f, 12);

        Vector3 v = world.GetMotion(body).Velocity;
        Vector3 c = world.GetPose(body).Center;
        TestContext.Out.WriteLine($"left at {leftAt}; at most {most} events a step, lagging after {lagged}; {world.GetMode(body)} at {c}, v {v}, t = {world.Time}");
        Assert.Multiple(() =>
        {
            // Before: 258 events a step (129 in the first), lagging after all 12 steps, its clock at 0.
            Assert.That(lagged, Is.EqualTo(0), "steps that ended with the body behind world time");
            Assert.That(most, Is.LessThanOrEqualTo(3), "events in one step (impact, maximum squash, take-off)");
            Assert.That(leftAt, Is.EqualTo(0.0), "it leaves at once");
            Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.FreeSpace));
            // Left both faces at t = 0: along nA at the bounce floor it had, along nB at the bounce floor too, in the plane
            // of the two normals: v0 = 0.001 nA + b (nB - c nA), c = nA . nB, b = (-0.001 c + 0.001) / (1 - c^2); then it
            // falls freely from the overhang: v = v0 + g t.
            Vector3 nA = Vector3.Normalize(new Vector3(-0.6328104f, -0.530719f, 0f));
            Vector3 nB = Vector3.Transform(Vector3.Normalize(new Vector3(0.606536f, -0.59729f, 0f)), turn);
            float cn = Vector3.Dot(nA, nB);
            float b = (-0.001f * cn + 0.001f) / (1f - cn * cn);
            Vector3 v0 = 0.001f * nA + b * (nB - cn * nA);
            Assert.That(v.X, Is.EqualTo(v0.X).Within(1e-6f), "no speed across but its take-off's");
            Assert.That(v.Y, Is.EqualTo(v0.Y - 9.81 * world.Time).Within(1e-5), "falling freely since it left");
            Assert.That(Vector3.Dot(v0, nA), Is.EqualTo(0.001f).Within(1e-7f), "leaving nA at the bounce floor");
            Assert.That(Vector3.Dot(v0, nB), Is.EqualTo(0.001f).Within(1e-7f), "leaving nB at the bounce floor");
        });
    }

    /// <summary>The generated planar hulls: a diamond of half width <paramref name="a"/> and half height <paramref name="b"/>, its apexes at z = ±1.</summary>
    private static Vector3[] Diamond(float a, float b) =>
        [new(a, 0f, 0f), new(-a, 0f, 0f), new(0f, b, 0f), new(0f, -b, 0f), new(0f, 0f, 1f), new(0f, 0f, -1f), new(a / 2f, b / 2f, 0.5f)];
}
