using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 21: finite but huge values are rejected (naming the parameter and the limit) or saturated; never NaN.</summary>
public class LimitTests
{
    private static void AssertFinite(CartoonWorld world, BodyId body)
    {
        BodyMotion m = world.GetMotion(body);
        Assert.That(float.IsFinite(m.Center.X + m.Center.Y + m.Center.Z), Is.True, $"centre {m.Center}");
        Assert.That(float.IsFinite(m.Velocity.X + m.Velocity.Y + m.Velocity.Z), Is.True, $"velocity {m.Velocity}");
        Assert.That(float.IsFinite(world.GetPose(body).Stretch), Is.True);
    }

    [Test]
    public void AddVelocity_IsRejected_WhenTheSumWouldExceedMaxSpeed()
    {
        var world = new CartoonWorld();
        BodyId ball = world.CreateBody(new BodyDef { Velocity = new Vector3(9e4f, 0f, 0f) });
        var e = Assert.Throws<ArgumentOutOfRangeException>(() => world.AddVelocity(ball, new Vector3(9e4f, 0f, 0f)));
        Assert.That(e!.ParamName, Is.EqualTo("deltaVelocity"));
        Assert.That(world.GetMotion(ball).Velocity, Is.EqualTo(new Vector3(9e4f, 0f, 0f)), "unchanged");
        Assert.Throws<ArgumentOutOfRangeException>(() => world.AddVelocity(ball, new Vector3(3e38f, 0f, 0f)));
        world.AddVelocity(ball, new Vector3(1e4f, 0f, 0f));
        Assert.That(world.GetMotion(ball).Velocity.X, Is.EqualTo(CartoonWorld.MaxSpeed));
        world.Step(1f);
        AssertFinite(world, ball);
    }

    [TestCase(1e20f)]
    [TestCase(1.0001e5f)]
    public void Velocity_IsRejected_AboveMaxSpeed(float speed)
    {
        var world = new CartoonWorld();
        var ce = Assert.Throws<ArgumentOutOfRangeException>(() => world.CreateBody(new BodyDef { Velocity = new Vector3(0f, speed, 0f) }));
        Assert.That(ce!.ParamName, Does.Contain("Velocity"));
        Assert.That(world.BodyCount, Is.Zero);
        BodyId ball = world.CreateBody(new BodyDef());
        var se = Assert.Throws<ArgumentOutOfRangeException>(() => world.SetVelocity(ball, new Vector3(speed, 0f, 0f)));
        Assert.That(se!.ParamName, Is.EqualTo("velocity"));
        Assert.That(se.Message, Does.Contain("100000"));
    }

    [Test]
    public void FastestAllowedBall_StaysFinite_InAClosedBox()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -CartoonWorld.MaxGravity, 0f) });
        world.AddCollider(ColliderDef.Floor(-2f));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, 2f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-2f, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(2f, 0f, 0f)));
        BodyId ball = world.CreateBody(new BodyDef { Velocity = Vector3.Normalize(new Vector3(1f, 0.7f, 0f)) * CartoonWorld.MaxSpeed, Style = CartoonStyle.Figure1.WithRestitution(1f) });
        for (int k = 0; k < 60; k++)
        {
            world.Step(1f / 60f);
            AssertFinite(world, ball);
            Assert.That(MathF.Abs(world.GetPose(ball).Center.X), Is.LessThan(2f));
            Assert.That(MathF.Abs(world.GetPose(ball).Center.Y), Is.LessThan(2f));
        }

    }

    [TestCase(1e20f)]
    [TestCase(1.01e4f)]
    public void Gravity_IsRejected_AboveMaxGravity(float g)
    {
        var world = new CartoonWorld();
        var e = Assert.Throws<ArgumentOutOfRangeException>(() => world.Gravity = new Vector3(0f, -g, 0f));
        Assert.That(e!.ParamName, Is.EqualTo("value"));
        Assert.That(world.Gravity, Is.EqualTo(new Vector3(0f, -9.81f, 0f)), "unchanged");
        var d = Assert.Throws<ArgumentOutOfRangeException>(() => _ = new CartoonWorld(new WorldDef { Gravity = new Vector3(g, 0f, 0f) }));
        Assert.That(d!.ParamName, Is.EqualTo("def.Gravity"));
    }

    private sealed class HugeResponse : IImpactResponse
    {
        public int Calls;

        public void OnImpact(CartoonWorld world, in CartoonEvent impact, int worker, ref Vector3 velocityOut)
        {
            Calls++;
            velocityOut = new Vector3(0f, 1e30f, 0f);
        }
    }

    [Test]
    public void HookReturningHugeVelocity_KeepsTheDefaultBounce()
    {
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());
        var reference = new CartoonWorld();
        reference.AddCollider(ColliderDef.Floor());
        BodyId ball = world.CreateBody(new BodyDef { Position = new Vector3(0f, 2f, 0f) });
        BodyId referenceBall = reference.CreateBody(new BodyDef { Position = new Vector3(0f, 2f, 0f) });
        var hook = new HugeResponse();
        world.ImpactResponse = hook;
        for (int k = 0; k < 180; k++)
        {
            world.Step(1f / 60f);
            reference.Step(1f / 60f);
            AssertFinite(world, ball);
        }

        Assert.That(hook.Calls, Is.GreaterThan(0));
        Assert.That(world.GetPose(ball).Center, Is.EqualTo(reference.GetPose(referenceBall).Center));
    }

    [Test]
    public void EpsilonStep_AfterMoveKinematic_IsRejected_AndLeavesTheWorldUnchanged()
    {
        var world = new CartoonWorld();
        var def = ColliderDef.Box(Vector3.Zero, new Vector3(1f, 0.1f, 1f));
        def.IsKinematic = true;
        ColliderId paddle = world.AddCollider(def);
        BodyId ball = world.CreateBody(new BodyDef { Position = new Vector3(0f, 3f, 0f) });
        world.MoveKinematic(paddle, new Vector3(1f, 0f, 0f));
        var e = Assert.Throws<ArgumentOutOfRangeException>(() => world.Step(float.Epsilon));
        Assert.That(e!.ParamName, Is.EqualTo("dt"));
        Assert.That(world.Time, Is.Zero);
        Assert.That(world.GetColliderPosition(paddle), Is.EqualTo(Vector3.Zero));
        world.Step(1f / 60f);
        Assert.That(world.GetColliderPosition(paddle), Is.EqualTo(new Vector3(1f, 0f, 0f)));
        Assert.That(world.GetColliderVelocity(paddle).X, Is.EqualTo(60f).Within(1e-3f));
        AssertFinite(world, ball);
    }
}
