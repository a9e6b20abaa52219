using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 10: kinematic colliders carry their contacts with their actual motion.</summary>
public class KinematicColliderTests
{
    private const float Dt = 1f / 60f;

    [Test]
    public void MovingWall_NeverPenetratesSquashingBall_WhenItClosesIn()
    {
        // A ball squashes on the floor while a kinematic wall, touched by the squash (a pending contact), closes in at
        // 2 m/s and stops with its face 0.3 m from the ball's axis: the wall must push the ball, not enter it.
        var scene = new Scene();
        scene.Add(ColliderDef.Floor());
        var wallDef = ColliderDef.Box(new Vector3(1.25f, 2f, 0f), new Vector3(0.5f, 2f, 2f));
        wallDef.IsKinematic = true;
        ColliderId wall = scene.Add(wallDef);
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0f, 0.6f, 0f), Velocity = new Vector3(0f, -8f, 0f) });
        double minWall = double.PositiveInfinity;
        float x = 1.25f;
        for (int k = 0; k < 180; k++)
        {
            x = MathF.Max(0.8f, x - 2f * Dt);
            scene.World.MoveKinematic(wall, new Vector3(x, 2f, 0f));
            scene.World.Step(Dt);
            minWall = Math.Min(minWall, scene.Gap(ball, 1));
        }

        TestContext.Out.WriteLine($"min gap to the moving wall {minWall:E3} m; ball ends at {scene.World.GetPose(ball).Center}");
        Assert.That(minWall, Is.GreaterThanOrEqualTo(-1e-4));
    }

    [Test]
    public void PaddleChangingSpeed_NeverPenetratesBall_DuringTheCollision()
    {
        // A ball lands on a kinematic paddle rising at 1 m/s; during the collision the paddle speeds up to 4 m/s.
        var scene = new Scene();
        var paddleDef = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(2f, 0.25f, 2f));
        paddleDef.IsKinematic = true;
        ColliderId paddle = scene.Add(paddleDef);
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0f, 1.5f, 0f), Style = CartoonStyle.Soft });
        double minGap = double.PositiveInfinity;
        float y = -0.25f;
        bool hit = false;
        for (int k = 0; k < 90; k++)
        {
            float speed = hit && scene.World.GetMode(ball) == BodyMode.Collision ? 4f : 1f;
            y += speed * Dt;
            scene.World.MoveKinematic(paddle, new Vector3(0f, y, 0f));
            scene.World.Step(Dt);
            hit |= scene.Count(ball, CartoonEventKind.Impact) > 0;
            minGap = Math.Min(minGap, scene.Gap(ball, 0));
        }

        TestContext.Out.WriteLine($"hit {hit}, min gap to the paddle {minGap:E3} m");
        Assert.That(hit, Is.True);
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-1e-4));
    }

    private static (Scene Scene, BodyId Ball, ColliderId Platform) RestingOnPlatform()
    {
        var scene = new Scene();
        var platformDef = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(3f, 0.25f, 3f));
        platformDef.IsKinematic = true;
        ColliderId platform = scene.Add(platformDef);
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0f, 0.52f, 0f) });
        for (int k = 0; k < 600 && scene.World.GetMode(ball) != BodyMode.Rest; k++)
        {
            scene.World.Step(Dt);
        }

        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest), "setup: the ball rests on the platform");
        return (scene, ball, platform);
    }

    [Test]
    public void RestingBall_IsCarriedSideways_ByItsMovingPlatform()
    {
        (Scene scene, BodyId ball, ColliderId platform) = RestingOnPlatform();
        Vector3 start = scene.World.GetPose(ball).Center;
        for (int k = 1; k <= 120; k++)
        {
            scene.World.MoveKinematic(platform, new Vector3(1f * k * Dt, -0.25f, 0f));
            scene.World.Step(Dt);
            double gap = scene.Gap(ball, 0);
            Assert.That(gap, Is.InRange(-1e-4, 1e-3), $"step {k}: the ball must stay on the platform");
        }

        Vector3 end = scene.World.GetPose(ball).Center;
        TestContext.Out.WriteLine($"platform moved 2 m in x; ball moved {end - start}, mode {scene.World.GetMode(ball)}");
        Assert.That(end.X - start.X, Is.EqualTo(2f).Within(1e-3f));
    }

    [Test]
    public void RestingBall_FollowsItsPlatformDown_WhenItSinksSlowly()
    {
        (Scene scene, BodyId ball, ColliderId platform) = RestingOnPlatform();
        for (int k = 1; k <= 60; k++)
        {
            scene.World.MoveKinematic(platform, new Vector3(0f, -0.25f - 0.5f * k * Dt, 0f));
            scene.World.Step(Dt);
            double gap = scene.Gap(ball, 0);
            // Sinking at 0.5 m/s, slower than the ball would fall, the platform keeps the ball on it: never inside it,
            // never hanging above it by more than the 1.4 mm a ball starting to fall from rest lags in 1/60 s.
            Assert.That(gap, Is.InRange(-1e-4, 0.5 * 9.81 * Dt * Dt + 1e-4), $"step {k}");
        }

        TestContext.Out.WriteLine($"ball at {scene.World.GetPose(ball).Center} after the platform sank 0.5 m, mode {scene.World.GetMode(ball)}");
    }

    [Test]
    public void RestingBall_Falls_WhenItsPlatformDropsAway()
    {
        // The platform drops at 20 m/s, far faster than the ball can fall: the ball falls freely from rest.
        (Scene scene, BodyId ball, ColliderId platform) = RestingOnPlatform();
        float y0 = scene.World.GetPose(ball).Center.Y;
        for (int k = 1; k <= 30; k++)
        {
            scene.World.MoveKinematic(platform, new Vector3(0f, -0.25f - 20f * k * Dt, 0f));
            scene.World.Step(Dt);
        }

        float fall = y0 - scene.World.GetPose(ball).Center.Y;
        TestContext.Out.WriteLine($"ball fell {fall} m in 0.5 s, mode {scene.World.GetMode(ball)}");
        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.FreeSpace));
        Assert.That(fall, Is.EqualTo(0.5f * 9.81f * 0.25f).Within(1e-3f), "free fall g t^2 / 2 from rest");
    }

    [Test]
    public void RestingBall_Falls_WhenItsPlatformIsRemoved()
    {
        (Scene scene, BodyId ball, ColliderId platform) = RestingOnPlatform();
        float y0 = scene.World.GetPose(ball).Center.Y;
        scene.World.RemoveCollider(platform);
        for (int k = 1; k <= 30; k++)
        {
            scene.World.Step(Dt);
        }

        float fall = y0 - scene.World.GetPose(ball).Center.Y;
        TestContext.Out.WriteLine($"ball fell {fall} m in 0.5 s, mode {scene.World.GetMode(ball)}");
        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.FreeSpace));
        Assert.That(fall, Is.EqualTo(0.5f * 9.81f * 0.25f).Within(1e-3f), "free fall g t^2 / 2 from rest");
    }

    [Test]
    public void TiltingPaddle_NeverPenetratesRestingBall_AndReportsItsPoseMidStep()
    {
        // A flipper-like paddle turns about z at 0.5 rad/s under a resting ball for 0.5 s.
        (Scene scene, BodyId ball, ColliderId platform) = RestingOnPlatform();
        scene.World.SetKinematicVelocity(platform, Vector3.Zero, new Vector3(0f, 0f, 0.5f));
        double minGap = double.PositiveInfinity;
        for (int k = 0; k < 30; k++)
        {
            scene.World.Step(Dt);
            minGap = Math.Min(minGap, scene.Gap(ball, 0));
        }

        ColliderPose end = scene.World.GetColliderPose(platform);
        ColliderPose mid = scene.World.GetColliderPose(platform, scene.World.TimeAt(0.5f));
        float expectedMid = 0.5f * (30 - 0.5f) * Dt;
        float angleEnd = 2f * MathF.Asin(end.Orientation.Z);
        float angleMid = 2f * MathF.Asin(mid.Orientation.Z);
        TestContext.Out.WriteLine($"min gap {minGap:E3} m; paddle angle at the end {angleEnd} rad, half-way through the last step {angleMid} rad; ball {scene.World.GetPose(ball).Center} {scene.World.GetMode(ball)}");
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-1e-4));
        Assert.That(angleEnd, Is.EqualTo(0.25f).Within(1e-5f));
        Assert.That(angleMid, Is.EqualTo(expectedMid).Within(1e-5f));
    }
}
