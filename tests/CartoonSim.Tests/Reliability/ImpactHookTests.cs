using System;
using System.Collections.Concurrent;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 13: Step steps every body exactly once whatever the impact hook throws, and reports it all.</summary>
public class ImpactHookTests
{
    private sealed class Throwing : IImpactResponse
    {
        public int Calls;
        public readonly ConcurrentDictionary<int, int> Workers = new();

        public void OnImpact(CartoonWorld world, in CartoonEvent impact, int worker, ref Vector3 velocityOut)
        {
            System.Threading.Interlocked.Increment(ref Calls);
            Workers.AddOrUpdate(worker, 1, (_, n) => n + 1);
            velocityOut = new Vector3(0f, 50f, 0f);
            throw new InvalidOperationException($"hook failure {impact.Body}");
        }
    }

    private static CartoonWorld Balls(int count, int workers, out BodyId[] balls)
    {
        // Every ball hits the floor in the same (first) step: each starts 1 mm above it, falling at 1 m/s.
        var world = new CartoonWorld(new WorldDef { WorkerCount = workers, BodyCapacity = count });
        world.AddCollider(ColliderDef.Floor());
        balls = new BodyId[count];
        for (int k = 0; k < count; k++)
        {
            balls[k] = world.CreateBody(new BodyDef { Position = new Vector3(2f * k, 0.501f, 0f), Velocity = new Vector3(0f, -3f, 0f) });
        }

        return world;
    }

    [TestCase(2, 1)]
    [TestCase(2048, 2)]
    public void Step_StepsEveryBodyOnce_AndAggregatesEveryHookException(int count, int workers)
    {
        CartoonWorld reference = Balls(count, workers, out BodyId[] referenceBalls);
        CartoonWorld world = Balls(count, workers, out BodyId[] balls);
        var hook = new Throwing();
        world.ImpactResponse = hook;
        var failure = Assert.Throws<AggregateException>(() => world.Step(1f / 60f));
        reference.Step(1f / 60f);

        TestContext.Out.WriteLine($"{count} bodies on {workers} worker(s): {hook.Calls} hook calls, {failure!.InnerExceptions.Count} attached, workers seen {string.Join(",", hook.Workers.Keys)}");
        Assert.That(hook.Calls, Is.EqualTo(count), "one call per impact");
        Assert.That(failure.InnerExceptions, Has.Count.GreaterThanOrEqualTo(Math.Min(count, 2)));
        Assert.That(failure.InnerExceptions, Has.All.TypeOf<InvalidOperationException>());
        Assert.That(world.Time, Is.EqualTo((double)(1f / 60f)), "the clock advanced");
        Assert.That(world.StepCount, Is.EqualTo(1));
        for (int k = 0; k < count; k++)
        {
            // A throwing hook keeps the default bounce: every body is exactly where the world without a hook puts it.
            Assert.That(world.GetPose(balls[k]).Center, Is.EqualTo(reference.GetPose(referenceBalls[k]).Center), $"body {k}");
            Assert.That(world.GetMode(balls[k]), Is.EqualTo(BodyMode.Collision), $"body {k}");
        }

        if (workers > 1)
        {
            Assert.That(hook.Workers.Keys, Is.SubsetOf(new[] { 0, 1 }));
            Assert.That(hook.Workers.Keys, Has.Count.EqualTo(2), "both lanes ran the hook, each with its worker index");
        }

        // The next step runs normally once the hook is removed.
        world.ImpactResponse = null;
        world.Step(1f / 60f);
        reference.Step(1f / 60f);
        Assert.That(world.GetPose(balls[0]).Center, Is.EqualTo(reference.GetPose(referenceBalls[0]).Center));
    }
}
