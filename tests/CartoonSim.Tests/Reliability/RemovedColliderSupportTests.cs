using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A removed collider supports nothing (model.md, "Decision (removed collider)"): a body resting or sliding on it goes
/// on in free space with the velocity it has; a body colliding with it finishes its collision against the plane where it
/// was, moving on as it last moved, and then leaves in free space; a plane queued against it holds the body out until
/// that collision ends and is never served; a take-off lift off it ends where it holds the body. The pose goes on
/// without a jump.
/// </summary>
public class RemovedColliderSupportTests
{
    private const float Dt = 1f / 60f;

    // Soak world 4cZH5iuGZiP2, cut down: a box collider the game added under a body was removed while the body squashed
    // on it; the collision, planned to end in a slide, slid on the frozen frame, came to rest on it and hung there, on no
    // collider, from t = 2.90 s. Here a ball with restitution 0 squashes on a box; the box is removed mid-collision.
    [Test]
    public void BallSquashingOnABox_FallsToTheFloor_WhenTheBoxIsRemovedDuringItsCollision()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        ColliderId floor = scene.Add(ColliderDef.Floor());
        ColliderId box = scene.Add(ColliderDef.Box(new Vector3(0f, 0.9f, 0f), new Vector3(0.5f, 0.1f, 0.5f)));
        var style = CartoonStyle.Soft.WithRestitution(0f).WithRates(0.1f, 0.2f);
        BodyId ball = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(0.25f), Position = new Vector3(0f, 1.6f, 0f), Style = style });
        StepIntoCollision(scene.World, ball, Dt);
        scene.World.Step(Dt);
        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Collision), "the collision is too short for the test");
        scene.World.RemoveCollider(box);

        bool restedOnNothing = false;
        for (int k = 0; k < 360; k++)
        {
            scene.World.Step(Dt);
            BodyMode mode = scene.World.GetMode(ball);
            if ((mode == BodyMode.Rest || mode == BodyMode.Slide) && scene.World.SupportOf(ball).IsNull)
            {
                restedOnNothing = true;
            }
        }

        Assert.Multiple(() =>
        {
            Assert.That(restedOnNothing, Is.False, "rested or slid on the removed box's frozen frame");
            Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest));
            Assert.That(scene.World.SupportOf(ball), Is.EqualTo(floor));
            Assert.That(scene.World.GetPose(ball).Center.Y, Is.EqualTo(0.25f).Within(1e-3f), "not on the floor");
        });
    }

    // The slide the soak world's collision was planned to end in: a clay ball (restitution 0) lands on a box at 3 m/s
    // across and 1 m/s down, so its collision ends in a slide. With the box removed while it squashes, the collision
    // still ends when it would have, but the body flies on at the speed the slide would have started with (measured in
    // a twin world where the box stays: the SlideStarted speed) and falls; it never slides on the box's plane.
    [Test]
    public void BallLandingAcrossABox_FliesOnAtItsSlideSpeed_WhenTheBoxIsRemovedDuringItsCollision()
    {
        (CartoonWorld kept, BodyId keptBall, _) = LandingAcrossABox();
        (CartoonWorld world, BodyId ball, ColliderId box) = LandingAcrossABox();
        StepIntoCollision(kept, keptBall, Dt);
        StepIntoCollision(world, ball, Dt);
        world.RemoveCollider(box);

        float slideSpeed = float.NaN, takeOffSpeed = float.NaN;
        double slideTime = double.NaN, takeOffTime = double.NaN;
        bool slidOnNothing = false;
        for (int k = 0; k < 120 && (float.IsNaN(slideSpeed) || float.IsNaN(takeOffSpeed)); k++)
        {
            kept.Step(Dt);
            world.Step(Dt);
            foreach (CartoonEvent e in kept.Events)
            {
                if (e.Kind == CartoonEventKind.SlideStarted && float.IsNaN(slideSpeed))
                {
                    (slideSpeed, slideTime) = (e.Speed, e.Time);
                }
            }

            foreach (CartoonEvent e in world.Events)
            {
                slidOnNothing |= e.Kind is CartoonEventKind.SlideStarted or CartoonEventKind.CameToRest;
                if (e.Kind == CartoonEventKind.TakeOff && float.IsNaN(takeOffSpeed))
                {
                    (takeOffSpeed, takeOffTime) = (e.Speed, e.Time);
                }
            }
        }

        TestContext.Out.WriteLine($"kept: slide at {slideTime} s, {slideSpeed} m/s; removed: take-off at {takeOffTime} s, {takeOffSpeed} m/s");
        Assert.Multiple(() =>
        {
            Assert.That(slidOnNothing, Is.False, "slid or rested on the removed box's plane");
            Assert.That(slideSpeed, Is.GreaterThan(1f), "setup: with the box kept the collision ends in a slide");
            Assert.That(takeOffTime, Is.EqualTo(slideTime).Within(1e-9), "the collision ends when it would have");
            Assert.That(takeOffSpeed, Is.EqualTo(slideSpeed).Within(1e-5f), "the take-off speed is the slide's");
            Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.FreeSpace));
        });

        // Then it falls, keeping its speed across: 0.25 s later it is g t^2 / 2 lower and v t further on.
        Vector3 at = world.GetPose(ball).Center;
        double t0 = world.Time;
        for (int k = 0; k < 15; k++)
        {
            world.Step(Dt);
        }

        float t = (float)(world.Time - t0);
        Vector3 moved = world.GetPose(ball).Center - at;
        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.FreeSpace));
        Assert.That(moved.X, Is.EqualTo(slideSpeed * t).Within(0.02f * slideSpeed * t), "carried on across at the slide speed");
        Assert.That(moved.Y, Is.LessThan(-0.5f * 9.81f * t * t + 0.02f), "falls (it was on its way down from the take-off)");
    }

    // Until its collision ends, a body whose collider was removed moves exactly as if the collider were still there:
    // against a static box, and against a platform rising at a constant 1 m/s (the frame moves on at the platform's
    // velocity; frozen still, as it was, it stopped the body rising at once, a jump in velocity of 1 m/s).
    [TestCase(false)]
    [TestCase(true)]
    public void SquashingBall_MovesAsIfItsColliderWereThere_UntilTheCollisionEnds_WhenTheColliderIsRemoved(bool rising)
    {
        (CartoonWorld kept, BodyId keptBall, _) = SquashingOnAPlatform(rising);
        (CartoonWorld world, BodyId ball, ColliderId platform) = SquashingOnAPlatform(rising);
        StepIntoCollision(kept, keptBall, Dt / 4f);
        StepIntoCollision(world, ball, Dt / 4f);
        world.RemoveCollider(platform);

        int compared = 0;
        double worst = 0.0;
        while (kept.GetMode(keptBall) == BodyMode.Collision)
        {
            kept.Step(Dt / 4f);
            world.Step(Dt / 4f);
            if (kept.GetMode(keptBall) != BodyMode.Collision)
            {
                break;
            }

            Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.Collision), $"step {compared}");
            BodyPose a = kept.GetPose(keptBall), b = world.GetPose(ball);
            worst = Math.Max(worst, (a.Center - b.Center).Length());
            Assert.That(b.Stretch, Is.EqualTo(a.Stretch).Within(1e-6f), $"step {compared}: the squash");
            compared++;
        }

        TestContext.Out.WriteLine($"{compared} steps compared, centres at most {worst} m apart");
        Assert.Multiple(() =>
        {
            Assert.That(compared, Is.GreaterThan(4), "setup: the collision runs on for some steps");
            Assert.That(worst, Is.LessThan(1e-5), "the centre against the removed collider's plane");
        });
    }

    // A clay ball (restitution 0) that comes to rest on a rising platform in the twin world: with the platform removed
    // while it squashes, the collision ends as planned and the ball leaves with the platform's velocity, 1 m/s up (rising
    // 1/2 v^2 / g = 5.1 cm more), rather than from still.
    [Test]
    public void BallSquashingOnARisingPlatform_LeavesAtThePlatformsVelocity_WhenThePlatformIsRemoved()
    {
        (CartoonWorld world, BodyId ball, ColliderId platform) = SquashingOnAPlatform(rising: true);
        StepIntoCollision(world, ball, Dt / 4f);
        world.RemoveCollider(platform);
        float? leaving = null;
        for (int k = 0; k < 1200 && leaving is null; k++)
        {
            world.Step(Dt / 4f);
            foreach (CartoonEvent e in world.Events)
            {
                Assert.That(e.Kind, Is.Not.EqualTo(CartoonEventKind.CameToRest), "rested on the removed platform");
                if (e.Kind == CartoonEventKind.TakeOff)
                {
                    leaving = e.Speed;
                }
            }
        }

        Assert.That(leaving, Is.EqualTo(1f).Within(1e-4f), "take-off speed: the platform's");
    }

    // A ball resting on a platform carried sideways at 1 m/s: removed, the platform no longer carries it, and the ball
    // flies on at the velocity it was carried at (0.5 s later it is 0.5 m further on and g t^2 / 2 lower). It stopped dead
    // and fell straight down.
    [Test]
    public void RestingBall_FliesOnAtItsPlatformsVelocity_WhenTheMovingPlatformIsRemoved()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        var def = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(3f, 0.25f, 3f));
        def.IsKinematic = true;
        ColliderId platform = scene.Add(def);
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0f, 0.52f, 0f) });
        for (int k = 0; k < 600 && scene.World.GetMode(ball) != BodyMode.Rest; k++)
        {
            scene.World.Step(Dt);
        }

        scene.World.SetKinematicVelocity(platform, new Vector3(1f, 0f, 0f), Vector3.Zero);
        for (int k = 0; k < 30; k++)
        {
            scene.World.Step(Dt);
        }

        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest), "setup: carried at rest");
        Vector3 start = scene.World.GetPose(ball).Center;
        scene.World.RemoveCollider(platform);
        for (int k = 0; k < 30; k++)
        {
            scene.World.Step(Dt);
        }

        Vector3 moved = scene.World.GetPose(ball).Center - start;
        Assert.Multiple(() =>
        {
            Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.FreeSpace));
            Assert.That(moved.X, Is.EqualTo(0.5f).Within(1e-3f), "carried on across at 1 m/s");
            Assert.That(moved.Y, Is.EqualTo(-0.5f * 9.81f * 0.25f).Within(1e-3f), "free fall g t^2 / 2");
        });
    }

    // A ball sliding along a box: removed, the box no longer holds it, and the ball flies on at its sliding velocity from
    // the next step's start and falls (0.25 s later it is g t^2 / 2 lower); it never rests or slides on the box's plane.
    // (A guard: a slide already left a removed support.)
    [Test]
    public void SlidingBall_FallsAtOnce_WhenItsBoxIsRemoved()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        ColliderId box = scene.Add(ColliderDef.Box(new Vector3(0f, -0.5f, 0f), new Vector3(20f, 0.5f, 1f)));
        BodyId ball = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Sphere(0.2f),
            Position = new Vector3(0f, 0.3f, 0f),
            Velocity = new Vector3(4f, -1f, 0f),
            Style = new CartoonStyle(0f, 1.5f, 0.7f, 0.1f, 1f, 0.1f),
        });
        for (int k = 0; k < 120 && scene.World.GetMode(ball) != BodyMode.Slide; k++)
        {
            scene.World.Step(Dt);
        }

        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Slide), "setup: the ball slides on the box");
        BodyMotion before = scene.World.GetMotion(ball);
        scene.World.RemoveCollider(box);
        for (int k = 0; k < 15; k++)
        {
            scene.World.Step(Dt);
            Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.FreeSpace), $"step {k}");
        }

        Vector3 moved = scene.World.GetPose(ball).Center - before.Center;
        Assert.Multiple(() =>
        {
            Assert.That(moved.X, Is.EqualTo(before.Velocity.X * 0.25f).Within(1e-3f), "carried on across at its sliding speed");
            Assert.That(moved.Y, Is.EqualTo(-0.5f * 9.81f * 0.25f * 0.25f).Within(1e-3f), "free fall g t^2 / 2");
        });
    }

    // A soft ball squashing on the floor 0.3 m from a wall widens into the wall's plane, which it has queued, and is pushed
    // out of it along the floor. The wall removed, its plane goes on holding the ball out until the collision ends, exactly
    // as the wall did; dropped at once, the ball jumped 1 cm back towards the wall in a millisecond. Then it is never
    // served: every impact after it is the floor's.
    [Test]
    public void BallSquashingBesideAWall_MovesAsIfTheWallWereThere_UntilTheCollisionEnds_WhenTheWallIsRemoved()
    {
        (CartoonWorld kept, BodyId keptBall, _) = SquashingBesideAWall();
        (CartoonWorld world, BodyId ball, ColliderId wall) = SquashingBesideAWall();
        float pushed = world.GetPose(ball).Center.X;
        Assert.That(pushed, Is.LessThan(-1e-3f), "setup: the queued wall pushes the ball along the floor");
        world.RemoveCollider(wall);

        int compared = 0;
        double worst = 0.0;
        while (true)
        {
            kept.Step(1f / 960f);
            world.Step(1f / 960f);
            if (kept.GetMode(keptBall) != BodyMode.Collision)
            {
                break;
            }

            BodyPose a = kept.GetPose(keptBall), b = world.GetPose(ball);
            worst = Math.Max(worst, (a.Center - b.Center).Length());
            compared++;
        }

        TestContext.Out.WriteLine($"pushed {pushed} m off the axis; {compared} steps compared, centres at most {worst} m apart");
        Assert.Multiple(() =>
        {
            Assert.That(compared, Is.GreaterThan(10), "setup: the collision runs on for some steps");
            Assert.That(worst, Is.LessThan(1e-5), "the centre held out of the removed wall's plane");
        });

        int floorImpacts = 0;
        for (int k = 0; k < 240; k++)
        {
            world.Step(Dt);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact)
                {
                    Assert.That(e.Collider.IsNull, Is.False, $"a collision with the removed wall's plane at {e.Time} s");
                    floorImpacts++;
                }
            }
        }

        Assert.That(floorImpacts, Is.GreaterThan(0), "the ball bounces on the floor again");
    }

    // A clay ball (Figure 1 style, restitution 0) thrown up to meet a ceiling at 0.3 m/s leaves it at the bounce floor
    // (1 mm/s); falling faster, it stretches along its fall, its top growing up into the ceiling, and the take-off lift
    // holds it out of the ceiling's plane (touching it) for tens of milliseconds. The ceiling removed 40 ms after the
    // take-off, the lift has nothing to hold it off: the ball flies on from where the lift holds it, moving in the next
    // millisecond along its ballistic path from there. (The lift switched off alone, it dropped back onto its unlifted
    // path, 0.65 mm lower at once.)
    [Test]
    public void LiftedBall_FliesOnFromWhereItIsHeld_WhenTheCeilingItLeftIsRemoved()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        ColliderId ceiling = scene.Add(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, 2f, 0f)));
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Sphere(0.25f),
            Position = Vector3.Zero,
            Velocity = new Vector3(0f, MathF.Sqrt(0.3f * 0.3f + 2f * 9.81f * 1.75f), 0f),
            Style = CartoonStyle.Figure1.WithRestitution(0f),
        });
        int tookOffAt = -1;
        for (int k = 0; k < 4000; k++)
        {
            scene.World.Step(1e-3f);
            if (tookOffAt < 0 && scene.Count(body, CartoonEventKind.TakeOff) > 0)
            {
                tookOffAt = k;
            }

            if (tookOffAt >= 0 && k >= tookOffAt + 40)
            {
                break;
            }
        }

        Assert.That(tookOffAt >= 0 && scene.World.IsLifted(body) && scene.Gap(body, 0) < 1e-4, Is.True, "setup: the lift holds the ball against the ceiling's plane");
        BodyMotion before = scene.World.GetMotion(body);
        scene.World.RemoveCollider(ceiling);
        Assert.That(scene.World.IsLifted(body), Is.False, "still lifted off the removed ceiling");
        scene.World.Step(1e-3f);
        // Ballistic from where it was held: v t + g t^2 / 2 (0.40 mm down).
        Vector3 moved = scene.World.GetMotion(body).Center - before.Center;
        Vector3 ballistic = before.Velocity * 1e-3f + new Vector3(0f, -0.5f * 9.81f * 1e-6f, 0f);
        TestContext.Out.WriteLine($"speed {before.Velocity.Length()} m/s, moved {moved} m in 1 ms (ballistic {ballistic})");
        Assert.That((moved - ballistic).Length(), Is.LessThan(1e-6f), "jumped in the millisecond after the removal");
    }

    private static void StepIntoCollision(CartoonWorld world, BodyId ball, float dt)
    {
        for (int steps = 0; world.GetMode(ball) != BodyMode.Collision; steps++)
        {
            Assert.That(steps, Is.LessThan(2000), "setup: the ball never collided");
            world.Step(dt);
        }
    }

    private static (CartoonWorld World, BodyId Ball, ColliderId Box) LandingAcrossABox()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        world.AddCollider(ColliderDef.Floor(-2f));
        ColliderId box = world.AddCollider(ColliderDef.Box(new Vector3(0f, -0.5f, 0f), new Vector3(20f, 0.5f, 1f)));
        BodyId ball = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Sphere(0.2f),
            Position = new Vector3(0f, 0.3f, 0f),
            Velocity = new Vector3(3f, -1f, 0f),
            Style = new CartoonStyle(0f, 1.5f, 0.7f, 0.1f, 1f, 0.1f),
        });
        return (world, ball, box);
    }

    private static (CartoonWorld World, BodyId Ball, ColliderId Platform) SquashingOnAPlatform(bool rising)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        world.AddCollider(ColliderDef.Floor(-3f));
        var def = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(3f, 0.25f, 3f));
        def.IsKinematic = rising;
        ColliderId platform = world.AddCollider(def);
        if (rising)
        {
            world.SetKinematicVelocity(platform, new Vector3(0f, 1f, 0f), Vector3.Zero);
        }

        var style = CartoonStyle.Soft.WithRestitution(0f).WithRates(0.1f, 0.2f);
        BodyId ball = world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.25f), Position = new Vector3(0f, 0.8f, 0f), Style = style });
        return (world, ball, platform);
    }

    /// <summary>A soft ball squashing on the floor beside a wall, stepped until the wall it has queued pushes it 1 mm along the floor.</summary>
    private static (CartoonWorld World, BodyId Ball, ColliderId Wall) SquashingBesideAWall()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        world.AddCollider(ColliderDef.Floor());
        ColliderId wall = world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(0.3f, 0f, 0f)));
        BodyId ball = world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.25f), Position = new Vector3(0f, 1f, 0f), Style = CartoonStyle.Soft });
        for (int steps = 0; world.GetPendingContactCount(ball) == 0 || world.GetPose(ball).Center.X > -1e-3f; steps++)
        {
            Assert.That(steps, Is.LessThan(2000), "setup: the wall never pushed the ball");
            world.Step(1f / 960f);
        }

        return (world, ball, wall);
    }
}
