using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.World;

public class AllocationTests
{
    [Test]
    public void Step_AllocatesNothing_InFreeFlight()
    {
        var world = new CartoonWorld(new WorldDef { BodyCapacity = 1000 });
        var random = new Random(1);
        for (int i = 0; i < 1000; i++)
        {
            world.CreateBody(new BodyDef { Velocity = new Vector3(random.NextSingle() * 10f, random.NextSingle() * 10f, random.NextSingle() * 10f) });
        }

        Assert.That(BytesPerSteps(world, 600), Is.EqualTo(0));
    }

    [Test]
    public void Step_AllocatesNothing_WhileBouncingOnAFloor()
    {
        var world = new CartoonWorld(new WorldDef { BodyCapacity = 100 });
        world.AddCollider(ColliderDef.Floor());
        for (int i = 0; i < 100; i++)
        {
            world.CreateBody(new BodyDef { Position = new Vector3(i, 2f + i % 7, 0f), Style = CartoonStyle.Figure1.WithRestitution(1f) });
        }

        Assert.That(BytesPerSteps(world, 600), Is.EqualTo(0));
    }

    internal static long BytesPerSteps(CartoonWorld world, int steps)
    {
        // Warm up: JIT, and let the event buffer reach its steady size.
        for (int k = 0; k < 120; k++)
        {
            world.Step(1f / 60f);
        }

        long before = GC.GetAllocatedBytesForCurrentThread();
        for (int k = 0; k < steps; k++)
        {
            world.Step(1f / 60f);
        }

        return GC.GetAllocatedBytesForCurrentThread() - before;
    }
}
