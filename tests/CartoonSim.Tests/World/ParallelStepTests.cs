using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.World;

public class ParallelStepTests
{
    private static CartoonWorld Scene(int workers)
    {
        var world = new CartoonWorld(new WorldDef { WorkerCount = workers, BodyCapacity = 6000 });
        world.AddCollider(ColliderDef.Floor());
        for (int k = 0; k < 20; k++)
        {
            world.AddCollider(ColliderDef.Box(new Vector3(-20f + 2f * k, 1f, 0f), new Vector3(0.5f, 0.2f, 8f), Quaternion.CreateFromAxisAngle(Vector3.UnitX, 0.1f * k)));
        }

        var random = new Random(7);
        ShapeDef[] shapes = { ShapeDef.Sphere(0.3f), ShapeDef.Box(new Vector3(0.3f, 0.2f, 0.2f)), ShapeDef.Cylinder(0.2f, 0.3f) };
        for (int i = 0; i < 5000; i++)
        {
            world.CreateBody(new BodyDef
            {
                Shape = shapes[i % shapes.Length],
                Position = new Vector3(random.NextSingle() * 40f - 20f, 1f + random.NextSingle() * 8f, random.NextSingle() * 16f - 8f),
                Velocity = new Vector3(random.NextSingle() * 6f - 3f, random.NextSingle() * 6f - 3f, random.NextSingle() * 6f - 3f),
                Style = i % 2 == 0 ? CartoonStyle.Figure1 : CartoonStyle.Soft,
                // The ranges of the per-body pass are under test: the bodies pass through each other (a dense crowd of
                // colliding bodies is one island, stepped on one thread; Bodies/BodyContactWorldTests checks islands).
                Filter = new CollisionFilter(1u, uint.MaxValue, -1),
            });
        }

        return world;
    }

    [Test]
    public void ParallelStep_GivesBitIdenticalPosesAndEvents_ToOneThread()
    {
        CartoonWorld one = Scene(1);
        CartoonWorld two = Scene(2);
        Assert.That(two.WorkerCount, Is.EqualTo(2));
        int events = 0;
        for (int step = 0; step < 180; step++)
        {
            one.Step(1f / 60f);
            two.Step(1f / 60f);
            Assert.That(two.Events.Length, Is.EqualTo(one.Events.Length), $"event count at step {step}");
            for (int e = 0; e < one.Events.Length; e++)
            {
                CartoonEvent a = one.Events[e], b = two.Events[e];
                Assert.That((b.Kind, b.Body.Index, b.Collider.Index, b.Time, b.Point, b.Normal, b.Speed, b.OtherBody.Index), Is.EqualTo((a.Kind, a.Body.Index, a.Collider.Index, a.Time, a.Point, a.Normal, a.Speed, a.OtherBody.Index)));
            }

            events += one.Events.Length;
        }

        var bodiesOne = new List<BodyId>();
        foreach (BodyId id in one.Bodies) bodiesOne.Add(id);
        int k = 0;
        foreach (BodyId id in two.Bodies)
        {
            BodyPose a = one.GetPose(bodiesOne[k++]), b = two.GetPose(id);
            Assert.That((b.Center, b.Orientation, b.Stretch, b.Mode), Is.EqualTo((a.Center, a.Orientation, a.Stretch, a.Mode)));
        }

        Assert.That(events, Is.GreaterThan(1000), "the scene exercises impacts, squashes and take-offs");
    }

    [Test]
    public void ParallelStep_AllocatesNothing()
    {
        CartoonWorld two = Scene(2);
        for (int k = 0; k < 600; k++)
        {
            two.Step(1f / 60f);
        }

        // Each thread's own allocations: this thread steps the first lane, pool threads the others (counted per
        // thread by the lanes themselves, so the runtime's background threads cannot blur the figure).
        long mainBefore = GC.GetAllocatedBytesForCurrentThread();
        long workersBefore = two.WorkerAllocatedBytes;
        for (int k = 0; k < 300; k++)
        {
            two.Step(1f / 60f);
        }

        long quietest = (GC.GetAllocatedBytesForCurrentThread() - mainBefore) + (two.WorkerAllocatedBytes - workersBefore);
        Assert.That(two.LastLaneCount, Is.EqualTo(2), "the steps really ran on two threads");
        Assert.That(quietest, Is.EqualTo(0));
    }

    [TestCase(0)]
    [TestCase(65)]
    public void WorkerCount_Throws_WhenOutOfRange(int workers) =>
        Assert.That(() => new CartoonWorld(new WorldDef { WorkerCount = workers }), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("def.WorkerCount"));
}
