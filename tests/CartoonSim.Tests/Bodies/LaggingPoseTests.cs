using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

[TestFixture]
public sealed class LaggingPoseTests
{
    /// <summary>
    /// Regression (the 200-body crowd, body 75 at step 114, once a free body that ends the step at its own clock took its
    /// free path's pose there: a box just off the floor, hit from above at 3.3 m/s as its budget ran out, stood turned
    /// 17 degrees onto its new velocity, 2.1 cm in the floor). A stretchy ball (r = 0.15 m) at rest on the floor, and two
    /// balls created 1 cm into it from above its level, moving at 8 m/s along x (as in
    /// PairContactTests.PairContact_KeepsAFreedBallOutOfTheFloor_WhenItEndsTheStepAtTheGrazingPushes), with a budget of
    /// 2 events a step: the resting ball wakes, squashes against the first ball and the floor, is freed with its axis
    /// held upright, and meets the second ball as its budget runs out, leaving at (2.54, 0, -2.95) m/s. Its path's pose
    /// there is stretched to s = 1.28 along the held upright axis, its bottom 0.15 (1.28 - 1) = 4.2 cm below the floor
    /// (nothing searched that pose); the pose it holds (s = 1, as it was freed) touches the floor. Held at its clock it
    /// keeps that pose.
    /// </summary>
    [Test]
    public void LaggingPose_KeepsAFreedBallOutOfTheFloor_WhenItsPathStretchesItIntoTheFloor()
    {
        CartoonWorld w = GrazedRestingBall.Build(2, out ColliderId floor, out BodyId rest);
        w.Step(1f / 60f);

        Assert.That(w.GetMode(rest), Is.EqualTo(BodyMode.FreeSpace), "freed by the hits");
        Assert.That(w.BodyClock(rest), Is.LessThan(w.Time), "the freed ball ends the step at the instant of the hits (lagging)");
        Vector3 v = w.GetMotion(rest).Velocity;
        Assert.That(v.X, Is.EqualTo(2.54f).Within(0.01f), "leaving along x (m/s)");
        Assert.That(v.Z, Is.EqualTo(-2.95f).Within(0.01f), "leaving along -z (m/s)");
        Assert.That(w.SignedDistance(rest, floor, out _), Is.GreaterThanOrEqualTo(-1e-4f), "the freed ball's depth in the floor at the step's end (m)");
    }

    /// <summary>
    /// Regression (the 200-body crowd with the lagging-pose rule on main 2945f2f, bodies 34 and 104 at step 114: a ball
    /// held at its own clock after a push, its axis held, took its path's stretch there, 1.07604 to 1.08370 along that
    /// axis, and ended the step 0.69 mm inside a squashing box its search had met only at the pose it held). No gravity,
    /// Figure 1 balls (r = 0.1 m), one event a step each: ball A drifts at 0.1 m/s along -x with its axis held along x
    /// (s = 1.0099); ball B, created 1 mm into it from -z, strikes it at 4 m/s at the step's start, which spends A's
    /// budget there: A leaves at 3.0 m/s, its path's pose stretched along the held axis to s = 1.232, its end
    /// 0.1 (1.232 - 1.0099) = 2.2 cm further out than the pose it holds. Ball C, 2.7 cm beyond A along +x, closes at
    /// 0.5 m/s; its search meets A as A holds its pose and it is still closing after, so at the step's end it stands
    /// 2.2 cm from the held pose and 0.59 mm inside the path's. Held at its clock, A keeps the pose its searches met.
    /// </summary>
    [Test]
    public void LaggingPose_KeepsAHeldBallOutOfABodyClosingOnIt_WhenItsPathStretchesItTowardThatBody()
    {
        const float r = 0.1f;
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, BodyContacts = true, EventCapacity = 4096, MaxEventsPerBodyPerStep = 1 });
        BodyId a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = Vector3.Zero, Velocity = new Vector3(-0.1f, 0f, 0f), Style = CartoonStyle.Figure1 });
        BodyId c = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(2f * r + 0.027f, 0f, 0f), Velocity = new Vector3(-0.5f, 0f, 0f), Style = CartoonStyle.Figure1 });
        Assert.That(w.HoldTurnNow(a), Is.True, "A's axis held");
        Assert.That(w.GetPose(a).Stretch, Is.EqualTo(1.0099f).Within(1e-4f), "A's stretch at 0.1 m/s");
        w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(0f, 0f, -2f * r + 0.001f), Velocity = new Vector3(0f, 0f, 4f), Style = CartoonStyle.Figure1 });
        w.Step(1f / 60f);

        Assert.That(w.BodyClock(a), Is.LessThan(w.Time), "A ends the step at the instant of the strike (lagging)");
        Assert.That(w.HoldsAxis(a), Is.True, "A's axis still held");
        Assert.That(w.GetMotion(a).Velocity.Z, Is.EqualTo(3.00f).Within(0.01f), "A leaves along z (m/s)");
        Assert.That(w.SignedDistance(a, c), Is.GreaterThanOrEqualTo(-1e-4f), "A's depth in C at the step's end (m)");
    }
}
