using System;
using System.Numerics;
using NUnit.Framework;

namespace CartoonSim.Tests.World;

public class HandleTests
{
    [Test]
    public void DefaultHandle_IsRejected_WithParameterName()
    {
        var world = new CartoonWorld();
        Assert.That(() => world.GetPose(default), Throws.ArgumentException.With.Property("ParamName").EqualTo("body").And.Message.Contains("null"));
        Assert.That(world.IsValid(default(BodyId)), Is.False);
    }

    [Test]
    public void StaleHandle_IsRejected_EvenAfterSlotReuse()
    {
        var world = new CartoonWorld();
        BodyId first = world.CreateBody(new BodyDef { Position = new Vector3(1f, 0f, 0f) });
        world.DestroyBody(first);
        BodyId second = world.CreateBody(new BodyDef { Position = new Vector3(2f, 0f, 0f) });
        Assert.That(second.Index, Is.EqualTo(first.Index), "the slot is reused");
        Assert.That(world.IsValid(first), Is.False);
        Assert.That(() => world.GetPose(first), Throws.ArgumentException.With.Message.Contains("stale"));
        Assert.That(() => world.DestroyBody(first), Throws.ArgumentException);
        Assert.That(world.GetPose(second).Center, Is.EqualTo(new Vector3(2f, 0f, 0f)));
    }

    [Test]
    public void HandleFromAnotherWorld_IsRejected_WhenSlotNotLive()
    {
        var a = new CartoonWorld();
        var b = new CartoonWorld();
        a.CreateBody(new BodyDef());
        BodyId fromA = a.CreateBody(new BodyDef());
        Assert.That(b.IsValid(fromA), Is.False);
    }

    [Test]
    public void CreateBody_DuringPlay_IsSteppedFromCurrentTime()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero });
        world.Step(1f);
        BodyId body = world.CreateBody(new BodyDef { Velocity = new Vector3(1f, 0f, 0f) });
        world.Step(0.5f);
        Assert.That(world.GetMotion(body).Center.X, Is.EqualTo(0.5f).Within(1e-6f));
    }

    [Test]
    public void Bodies_EnumeratesOnlyLiveBodies()
    {
        var world = new CartoonWorld(new WorldDef { BodyCapacity = 2 });
        BodyId a = world.CreateBody(new BodyDef());
        BodyId b = world.CreateBody(new BodyDef());
        BodyId c = world.CreateBody(new BodyDef());
        world.DestroyBody(b);
        int count = 0;
        foreach (BodyId id in world.Bodies)
        {
            Assert.That(id == a || id == c, Is.True);
            count++;
        }

        Assert.That(count, Is.EqualTo(2));
        Assert.That(world.BodyCount, Is.EqualTo(2));
    }
}
