using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 14: events raised between steps are delivered; handles of another world are rejected.</summary>
public class EventDeliveryTests
{
    [Test]
    public void WakeBySetVelocity_IsDeliveredOnce_FirstInTheNextStep()
    {
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());
        BodyId ball = world.CreateBody(new BodyDef { Position = new Vector3(0f, 0.5f, 0f) });
        for (int k = 0; k < 600 && world.GetMode(ball) != BodyMode.Rest; k++)
        {
            world.Step(1f / 60f);
        }

        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.Rest), "setup");
        world.SetVelocity(ball, new Vector3(0f, 3f, 0f));
        double wokeAt = world.Time;
        world.Step(1f / 60f);
        ReadOnlySpan<CartoonEvent> events = world.Events;
        Assert.That(events.Length, Is.GreaterThanOrEqualTo(1));
        Assert.That(events[0].Kind, Is.EqualTo(CartoonEventKind.WokeUp));
        Assert.That(events[0].Body, Is.EqualTo(ball));
        Assert.That(events[0].Time, Is.EqualTo(wokeAt));
        Assert.That(events[0].Speed, Is.EqualTo(3f));
        int wakes = 0;
        foreach (CartoonEvent e in events)
        {
            wakes += e.Kind == CartoonEventKind.WokeUp ? 1 : 0;
        }

        Assert.That(wakes, Is.EqualTo(1));
        world.Step(1f / 60f);
        foreach (CartoonEvent e in world.Events)
        {
            Assert.That(e.Kind, Is.Not.EqualTo(CartoonEventKind.WokeUp), "delivered exactly once");
        }
    }

    [Test]
    public void ForeignBodyHandle_IsRejected_ByAnotherWorld()
    {
        var a = new CartoonWorld();
        var b = new CartoonWorld();
        BodyId inA = a.CreateBody(new BodyDef());
        b.CreateBody(new BodyDef { Position = new Vector3(5f, 0f, 0f) });
        Assert.That(b.IsValid(inA), Is.False);
        var e = Assert.Throws<ArgumentException>(() => b.GetPose(inA));
        Assert.That(e!.ParamName, Is.EqualTo("body"));
        Assert.Throws<ArgumentException>(() => b.SetVelocity(inA, Vector3.UnitX));
        Assert.Throws<ArgumentException>(() => b.DestroyBody(inA));
        Assert.That(b.BodyCount, Is.EqualTo(1));
    }

    [Test]
    public void ForeignColliderHandle_IsRejected_ByAnotherWorld()
    {
        var a = new CartoonWorld();
        var b = new CartoonWorld();
        ColliderId inA = a.AddCollider(ColliderDef.Floor());
        b.AddCollider(ColliderDef.Floor(5f));
        Assert.That(b.IsValid(inA), Is.False);
        var e = Assert.Throws<ArgumentException>(() => b.RemoveCollider(inA));
        Assert.That(e!.ParamName, Is.EqualTo("collider"));
        Assert.Throws<ArgumentException>(() => b.GetColliderPosition(inA));
        Assert.That(b.ColliderCount, Is.EqualTo(1));
    }
}
