using System;
using System.Collections.Generic;
using System.Numerics;
using System.Threading.Tasks;
using CartoonSim.Colliders;
using CartoonSim.Model;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Driven;

/// <summary>
/// Driven bodies with hand-worked values. The ball is the default 0.5 m sphere (l = 1 m) with the Figure 1 style
/// (s_max 2, s_min 0.5, k_str 0.1, k_sq 1): at 10 m/s s = (0.1·10·2 + 1)/(0.1·10 + 1) = 1.5; a 10 m/s impact from s_in 1.5
/// squashes to s_mid = 1 - (1 - 0.5)·1.5/2 = 0.625 at t_mid = π l (s_in - s_mid)/(2 k_sq |v_in|) = π·0.875/20 = 0.137445 s;
/// taking off at 5 m/s, s_out = (0.5·2 + 1)/(0.5 + 1) = 4/3 and the stretch half lasts π (4/3 - 0.625)/(2·5) = 0.222529 s.
/// </summary>
public class DrivenBodyTests
{
    private const float TimeMid = 0.1374447f;
    private const float StretchHalf = 0.2225295f;
    private static readonly Vector3 Gravity = new(0f, -9.81f, 0f);

    private static (CartoonWorld World, BodyId Body) Ball(Vector3 position, Vector3 velocity)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Gravity });
        BodyId body = world.CreateDrivenBody(new DrivenBodyDef { Position = position, Velocity = velocity });
        return (world, body);
    }

    /// <summary>A ball that has just arrived at the floor at 10 m/s (drawn at s_in 1.5), hit, and left at 5 m/s.</summary>
    private static (CartoonWorld World, BodyId Body) BallThatHitTheFloor()
    {
        var (world, ball) = Ball(new Vector3(0f, 1f, 0f), new Vector3(0f, -10f, 0f));
        world.Drive(ball, new Vector3(0f, 0.5f, 0f), new Vector3(0f, -10f, 0f));
        world.Step(1f / 60f);
        world.ReportImpact(ball, Vector3.Zero, Vector3.UnitY, new Vector3(0f, -10f, 0f));
        world.Drive(ball, new Vector3(0f, 0.5f, 0f), new Vector3(0f, 5f, 0f));
        return (world, ball);
    }

    [Test]
    public void Stretch_IsTheFreeSpaceStretchOfTheHostSpeed_WhenDrivenAt10MetresPerSecond()
    {
        var (world, ball) = Ball(new Vector3(0f, 10f, 0f), Vector3.Zero);
        world.Drive(ball, new Vector3(3f, 9f, 0f), new Vector3(6f, -8f, 0f));
        world.Step(1f / 60f);

        BodyPose pose = world.GetPose(ball);
        Assert.That(pose.Stretch, Is.EqualTo(1.5f).Within(1e-6f));
        Assert.That(pose.Center, Is.EqualTo(new Vector3(3f, 9f, 0f)), "in free flight the drawn centre is the host's");
        Assert.That(MathF.Abs(Vector3.Dot(pose.PrincipalAxis, new Vector3(0.6f, -0.8f, 0f))), Is.EqualTo(1f).Within(1e-5f), "the axis lies along the velocity");
        Assert.That(pose.Mode, Is.EqualTo(BodyMode.FreeSpace));
    }

    [Test]
    public void Stretch_FollowsTheHostSpeed_StepByStep()
    {
        var (world, ball) = Ball(Vector3.Zero, Vector3.Zero);
        float[] speeds = { 0f, 1f, 4f, 25f, 2f };
        foreach (float speed in speeds)
        {
            world.Drive(ball, Vector3.Zero, new Vector3(speed, 0f, 0f));
            world.Step(1f / 60f);
            // s = (0.1 v·2 + 1)/(0.1 v + 1): 1, 1.0909, 1.2857, 1.7143, 1.1667.
            float expected = (0.2f * speed + 1f) / (0.1f * speed + 1f);
            Assert.That(world.GetPose(ball).Stretch, Is.EqualTo(expected).Within(1e-6f), $"speed {speed}");
        }
    }

    [Test]
    public void ReportedImpact_SquashesToStretchMid_AtTimeMid()
    {
        var (world, ball) = BallThatHitTheFloor();
        world.Step(TimeMid);

        BodyPose pose = world.GetPose(ball);
        Assert.That(world.TryGetCollision(ball, out CollisionInterpolation k), Is.True);
        Assert.That(k.StretchIn, Is.EqualTo(1.5f).Within(1e-6f));
        Assert.That(k.StretchMid, Is.EqualTo(0.625f).Within(1e-6f));
        Assert.That(k.TimeMid, Is.EqualTo(TimeMid).Within(1e-6f));
        Assert.That(pose.Stretch, Is.EqualTo(0.625f).Within(1e-5f));
        // Pinned to the contact point and touching the floor: the centre is half the squashed extent up.
        Assert.That(pose.Center.Y, Is.EqualTo(0.3125f).Within(1e-4f));
        Assert.That(pose.Mode, Is.EqualTo(BodyMode.Collision));
    }

    [Test]
    public void ReportedImpact_FollowsTheSquashSine_HalfwayToTimeMid()
    {
        var (world, ball) = BallThatHitTheFloor();
        world.Step(TimeMid / 2f);

        // s = s_in - (s_in - s_mid) sin(w_in t_mid / 2) = 1.5 - 0.875 sin(π/4) = 0.881282.
        Assert.That(world.GetPose(ball).Stretch, Is.EqualTo(0.881282f).Within(1e-5f));
        Assert.That(world.GetSquashPhase(ball), Is.EqualTo(SquashPhase.Squash));
    }

    [Test]
    public void DrawnCentre_ReturnsToTheHost_WithoutAJump()
    {
        var (world, ball) = BallThatHitTheFloor();
        Vector3 host = new(0f, 0.5f, 0f);
        Vector3 velocity = new(0f, 5f, 0f);
        const float dt = 1f / 60f;
        Vector3 drawnBefore = world.GetPose(ball).Center;
        float largestStep = 0f, largestOffset = 0f, largestHostStep = 0f;
        double takeOff = double.NaN;
        for (int k = 0; k < 40; k++)
        {
            world.Step(dt);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.TakeOff)
                {
                    takeOff = e.Time;
                }
            }

            Vector3 drawn = world.GetPose(ball).Center;
            largestStep = MathF.Max(largestStep, Vector3.Distance(drawn, drawnBefore));
            largestOffset = MathF.Max(largestOffset, Vector3.Distance(drawn, host));
            drawnBefore = drawn;
            Vector3 next = host + velocity * dt + 0.5f * Gravity * dt * dt;
            largestHostStep = MathF.Max(largestHostStep, Vector3.Distance(next, host));
            velocity += Gravity * dt;
            host = next;
            world.Drive(ball, host, velocity);
        }

        // The collision ends at t_out = t_mid + the stretch half after the impact (the first step's start).
        Assert.That(takeOff - (1.0 / 60.0), Is.EqualTo(TimeMid + StretchHalf).Within(1e-5));
        world.Step(dt);
        Assert.That(Vector3.Distance(world.GetPose(ball).Center, host), Is.LessThan(1e-5f), "after the collision the drawn centre is the host's");
        // The offset held at maximum squash (about 0.58 m here) is eased back over the stretch half with a smoothstep,
        // whose slope is at most 1.5: per frame the blend moves it by at most 1.5 dt / 0.2225 s of it (11 %), on top of the
        // host's own step and the pinned pose's (its stretch change, at most 0.5 m·0.708·w_out·dt = 0.042 m).
        float bound = largestHostStep + 0.042f + 1.5f * largestOffset * dt / StretchHalf;
        Assert.That(largestOffset, Is.GreaterThan(0.4f), "the drawn ball stayed on the floor while the host rose");
        Assert.That(largestStep, Is.LessThanOrEqualTo(bound));
        Assert.That(largestStep, Is.LessThan(0.4f * largestOffset), "no frame moves it by anything like the whole offset");
    }

    [Test]
    public void DrawnShape_NeverSinksBelowTheReportedFloor_ThroughTheCollision()
    {
        var (world, ball) = BallThatHitTheFloor();
        Vector3 host = new(0f, 0.5f, 0f);
        Vector3 velocity = new(0f, 5f, 0f);
        const float dt = 1f / 120f;
        float lowest = float.PositiveInfinity;
        for (int k = 0; k < 60; k++)
        {
            world.Step(dt);
            bool colliding = world.GetMode(ball) == BodyMode.Collision;
            if (colliding)
            {
                lowest = MathF.Min(lowest, DrawnShape.Lowest(world.GetPose(ball), ShapeDef.UnitSphere, Vector3.UnitY));
            }

            // Between step ends too (the step that applied the report starts from the pose drawn before anything was
            // reported, 25 cm deep here: the host put its stretched ball on the floor unannounced; it is pushed out).
            if (colliding)
            {
                for (int s = 1; s < 4; s++)
                {
                    BodyPose between = world.GetPose(ball, world.TimeAt(s / 4f));
                    lowest = MathF.Min(lowest, DrawnShape.Lowest(between, ShapeDef.UnitSphere, Vector3.UnitY));
                }
            }

            velocity += Gravity * dt;
            host += velocity * dt;
            world.Drive(ball, host, velocity);
        }

        Assert.That(lowest, Is.GreaterThanOrEqualTo(-1e-3f));
        Assert.That(lowest, Is.LessThan(1e-3f), "it touched the floor");
    }

    [Test]
    public void Events_ComeInThePapersOrder_ImpactMaxSquashTakeOff()
    {
        var (world, ball) = BallThatHitTheFloor();
        double impactTime = world.Time;
        var seen = new List<CartoonEvent>();
        Vector3 host = new(0f, 0.5f, 0f), velocity = new(0f, 5f, 0f);
        for (int k = 0; k < 30; k++)
        {
            world.Step(1f / 60f);
            seen.AddRange(world.Events.ToArray());
            velocity += Gravity / 60f;
            host += velocity / 60f;
            world.Drive(ball, host, velocity);
        }

        Assert.That(seen.ConvertAll(e => e.Kind), Is.EqualTo(new[] { CartoonEventKind.Impact, CartoonEventKind.MaxSquash, CartoonEventKind.TakeOff }));
        Assert.That(seen[0].Time, Is.EqualTo(impactTime));
        Assert.That(seen[0].Speed, Is.EqualTo(10f).Within(1e-5f), "the normal approach speed");
        Assert.That(seen[0].Normal, Is.EqualTo(Vector3.UnitY));
        Assert.That(seen[1].Time - impactTime, Is.EqualTo(TimeMid).Within(1e-6));
    }

    [Test]
    public void Body_ComesToRest_WhenTheHostRestsOnAReportedFloor_AndWakesWhenItMoves()
    {
        var (world, ball) = Ball(new Vector3(0f, 0.5f, 0f), Vector3.Zero);
        var kinds = new List<CartoonEventKind>();
        for (int k = 0; k < 10; k++)
        {
            world.ReportContact(ball, Vector3.Zero, Vector3.UnitY);
            world.Drive(ball, new Vector3(0f, 0.5f, 0f), Vector3.Zero);
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events)
            {
                kinds.Add(e.Kind);
            }
        }

        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.Rest));
        Assert.That(world.GetPose(ball).Stretch, Is.EqualTo(1f));
        world.Drive(ball, new Vector3(0.01f, 0.5f, 0f), new Vector3(1f, 0f, 0f));
        world.Step(1f / 60f);
        foreach (CartoonEvent e in world.Events)
        {
            kinds.Add(e.Kind);
        }

        Assert.That(kinds, Is.EqualTo(new[] { CartoonEventKind.CameToRest, CartoonEventKind.WokeUp }));
        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.FreeSpace));
    }

    [Test]
    public void HostPenetration_IsPushedOut_AndBlendsBackWhenTheContactEnds()
    {
        // A host engine that rests its ball 4 mm deep in the floor (Jitter2 does): the drawn ball sits on the floor.
        var (world, ball) = Ball(new Vector3(0f, 0.496f, 0f), Vector3.Zero);
        for (int k = 0; k < 5; k++)
        {
            world.ReportContact(ball, Vector3.Zero, Vector3.UnitY);
            world.Drive(ball, new Vector3(0f, 0.496f, 0f), Vector3.Zero);
            world.Step(1f / 60f);
        }

        Assert.That(world.GetPose(ball).Center.Y, Is.EqualTo(0.5f).Within(1e-5f));
        // The contact ends (no more reports): the 4 mm offset decays with time constant 0.05 s, never at once.
        world.Drive(ball, new Vector3(0f, 0.6f, 0f), new Vector3(0f, 1f, 0f));
        world.Step(1f / 60f);
        float offset = world.GetPose(ball).Center.Y - 0.6f;
        Assert.That(offset, Is.EqualTo(0.004f * MathF.Exp(-1f / 3f)).Within(2e-6f));
    }

    [Test]
    public void ShapeRotation_KeepsTheHostsOrientation_OfAnUndeformedBox()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Gravity });
        var shape = ShapeDef.Box(new Vector3(0.5f, 0.25f, 0.1f));
        Quaternion tilt = Quaternion.CreateFromAxisAngle(Vector3.Normalize(new Vector3(1f, 2f, 3f)), 0.7f);
        BodyId box = world.CreateDrivenBody(new DrivenBodyDef { Shape = shape, Position = new Vector3(1f, 2f, 3f), Orientation = tilt });
        world.Drive(box, new Vector3(1f, 2f, 3f), Vector3.Zero, tilt);
        world.Step(1f / 60f);

        // At rest speed s = 1: the drawn box is the host's rigid box, corner for corner.
        Matrix4x4 drawn = world.GetPose(box).Matrix;
        Matrix4x4 rigid = Matrix4x4.CreateFromQuaternion(tilt) * Matrix4x4.CreateTranslation(1f, 2f, 3f);
        var corner = new Vector3(0.5f, -0.25f, 0.1f);
        Assert.That(Vector3.Distance(Vector3.Transform(corner, drawn), Vector3.Transform(corner, rigid)), Is.LessThan(1e-5f));
    }

    [Test]
    public void ShapeRotation_IsTheIdentity_WhenTheHostsOrientationIsNotFollowed()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Gravity });
        BodyId body = world.CreateDrivenBody(new DrivenBodyDef { FollowOrientation = false, Velocity = new Vector3(3f, 0f, 0f) });
        world.Drive(body, Vector3.Zero, new Vector3(3f, 0f, 0f), Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 1f));
        world.Step(1f / 60f);

        BodyPose pose = world.GetPose(body);
        Assert.That(pose.ShapeRotation, Is.EqualTo(Quaternion.Identity));
        Assert.That(pose.PrincipalAxis.X, Is.EqualTo(1f).Within(1e-5f), "the rest shape's x lies along the travel");
    }

    [Test]
    public void GetPoseAtTime_BlendsFromTheStepsStartToItsEnd()
    {
        var (world, ball) = Ball(Vector3.Zero, Vector3.Zero);
        world.Drive(ball, Vector3.Zero, new Vector3(10f, 0f, 0f));
        world.Step(1f / 60f);
        world.Drive(ball, new Vector3(1f, 0f, 0f), new Vector3(10f, 0f, 0f));
        world.Step(1f / 60f);

        Assert.That(world.GetPose(ball, world.PreviousTime).Center, Is.EqualTo(Vector3.Zero));
        Assert.That(world.GetPose(ball, world.Time).Center, Is.EqualTo(new Vector3(1f, 0f, 0f)));
        Assert.That(world.GetPose(ball, world.TimeAt(0.25f)).Center.X, Is.EqualTo(0.25f).Within(1e-6f));
    }

    [Test]
    public void StrongestImpact_StartsTheCollision_WhateverOrderThreadsReportIn()
    {
        var results = new float[2];
        for (int run = 0; run < 2; run++)
        {
            var (world, ball) = Ball(new Vector3(0f, 0.5f, 0f), new Vector3(0f, -6f, 0f));
            world.Step(1f / 60f);
            // 64 reports from the thread pool, in whatever order it runs them; the 6 m/s one must win.
            Parallel.For(0, 64, k =>
            {
                float speed = k == 37 ? 6f : 1f + (k % 5) * 0.5f;
                world.ReportImpact(ball, new Vector3(0f, 0f, k * 1e-3f), Vector3.UnitY, new Vector3(0f, -speed, 0f));
            });
            Assert.That(world.QueuedReportCount, Is.EqualTo(64));
            world.Drive(ball, new Vector3(0f, 0.5f, 0f), new Vector3(0f, 3f, 0f));
            world.Step(1f / 60f);
            Assert.That(world.QueuedReportCount, Is.Zero);
            CartoonEvent impact = world.Events[0];
            Assert.That(impact.Kind, Is.EqualTo(CartoonEventKind.Impact));
            results[run] = impact.Speed;
        }

        Assert.That(results, Is.EqualTo(new[] { 6f, 6f }));
    }

    [Test]
    public void SlowReport_IsATouchingContact_NotAnImpact()
    {
        // A host that lets its resting ball fall into the floor for one step (-g dt = 0.16 m/s) reports that much; the
        // threshold is 1.5 g dt = 0.245 m/s at 60 Hz.
        var (world, ball) = Ball(new Vector3(0f, 0.5f, 0f), Vector3.Zero);
        world.ReportImpact(ball, Vector3.Zero, Vector3.UnitY, new Vector3(0f, -0.1635f, 0f));
        world.Step(1f / 60f);

        Assert.That(world.Events.ToArray(), Has.None.Matches<CartoonEvent>(e => e.Kind == CartoonEventKind.Impact));
        Assert.That(world.GetMode(ball), Is.Not.EqualTo(BodyMode.Collision));
    }

    [Test]
    public void CollidersSource_FindsTheImpact_WhenTheHostBouncesOffAFloorCollider()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Gravity });
        ColliderId floor = world.AddCollider(ColliderDef.Floor());
        BodyId ball = world.CreateDrivenBody(new DrivenBodyDef { Position = new Vector3(0f, 0.6f, 0f), Velocity = new Vector3(0f, -8f, 0f), ContactSource = ContactSource.Colliders });
        world.Drive(ball, new Vector3(0f, 0.5f, 0f), new Vector3(0f, -8f, 0f));
        world.Step(1f / 60f);
        world.Drive(ball, new Vector3(0f, 0.5f, 0f), new Vector3(0f, 4f, 0f));
        world.Step(1f / 60f);

        CartoonEvent impact = world.Events[0];
        Assert.That(impact.Kind, Is.EqualTo(CartoonEventKind.Impact));
        Assert.That(impact.Collider, Is.EqualTo(floor));
        Assert.That(impact.Speed, Is.EqualTo(8f).Within(1e-5f));
        Assert.That(impact.Normal.Y, Is.EqualTo(1f).Within(1e-6f));
        // s_in = s(8) = (1.6 + 1)/(0.8 + 1) = 1.4444; s_mid = 1 - 0.5·1.4444/2 = 0.63889.
        Assert.That(world.TryGetCollision(ball, out CollisionInterpolation k), Is.True);
        Assert.That(k.StretchMid, Is.EqualTo(0.638889f).Within(1e-5f));
    }

    [Test]
    public void WorldColliders_KeepTheStretchedShapeOut_BeforeTheHostReportsAnything()
    {
        // The host's rigid ball is 5 cm above the floor at 9 m/s: stretched to 1.47 along its travel, the drawn ball
        // would reach 18 cm into the floor; the world's floor collider keeps it out.
        var world = new CartoonWorld(new WorldDef { Gravity = Gravity });
        world.AddCollider(ColliderDef.Floor());
        BodyId ball = world.CreateDrivenBody(new DrivenBodyDef { Position = new Vector3(0f, 2f, 0f), Velocity = new Vector3(0f, -9f, 0f) });
        world.Drive(ball, new Vector3(0f, 0.55f, 0f), new Vector3(0f, -9f, 0f));
        world.Step(1f / 60f);

        Assert.That(DrawnShape.Lowest(world.GetPose(ball), ShapeDef.UnitSphere, Vector3.UnitY), Is.GreaterThanOrEqualTo(-1e-3f));
    }

    [Test]
    public void DestroyedBody_ItsQueuedReportsAreDropped()
    {
        var (world, ball) = Ball(new Vector3(0f, 0.5f, 0f), Vector3.Zero);
        world.ReportImpact(ball, Vector3.Zero, Vector3.UnitY, new Vector3(0f, -5f, 0f));
        world.DestroyBody(ball);
        BodyId other = world.CreateDrivenBody(new DrivenBodyDef { Position = new Vector3(0f, 3f, 0f) });
        world.Step(1f / 60f);

        Assert.That(world.Events.Length, Is.Zero, "the reused slot's new body gets nothing of the old one's report");
        Assert.That(world.GetMode(other), Is.EqualTo(BodyMode.FreeSpace));
    }
}
