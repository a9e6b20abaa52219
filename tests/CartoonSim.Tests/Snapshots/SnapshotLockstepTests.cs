using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Snapshots;

/// <summary>Bitwise continuation in scenes the random worlds do not reach: driven bodies with queued reports, kinematic targets, and a crowd big enough for two lanes.</summary>
public class SnapshotLockstepTests
{
    /// <summary>Steps a and b alike (driving the driven body the same way) and returns the first difference.</summary>
    private static string? Continue(CartoonWorld a, CartoonWorld b, BodyId[] bodies, int steps)
    {
        if (a.ComputeStateHash() != b.ComputeStateHash())
        {
            return "hashes differ after the restore";
        }

        for (int k = 0; k < steps; k++)
        {
            float y = 1.2f + MathF.Sin(k * 0.05f);
            var position = new Vector3(-2.5f, MathF.Max(0.25f, y), 0f);
            var velocity = new Vector3(0f, y > 0.25f ? 0.05f * MathF.Cos(k * 0.05f) * 60f : 0f, 0f);
            foreach (CartoonWorld w in new[] { a, b })
            {
                w.Drive(bodies[5], position, velocity);
                if (k % 97 == 0)
                {
                    w.ReportImpact(bodies[5], new Vector3(-2.5f, 0f, 0f), Vector3.UnitY, new Vector3(0.1f, -2f, 0f));
                }
            }

            a.Step(1f / 60f);
            b.Step(1f / 60f);
            string? d = Lockstep.Difference(a, b, bodies);
            if (d is not null)
            {
                return $"step {k}: {d}";
            }

            if (k % 500 == 0 && a.ComputeStateHash() != b.ComputeStateHash())
            {
                return $"step {k}: hashes differ";
            }
        }

        return a.ComputeStateHash() == b.ComputeStateHash() ? null : "hashes differ at the end";
    }

    /// <summary>
    /// Seed 0XjPAbGXStg2 by hand: a ball thrown into a three-plane corner queues both walls while it squashes on the floor
    /// and serves them (its queue is empty again by step 100); snapshotted then, restored, and thrown at one wall, it
    /// queues one contact again. The served entries used to stay in the original's queue past its count (a restore
    /// starts them at zero), so the two worlds, moving alike, hashed apart from the step that contact was queued.
    /// </summary>
    [Test]
    public void RestoredWorld_HashesAsTheOriginal_WhenItQueuesOneContactAfterServingTwo([Values(1, 2)] int workers)
    {
        var original = new CartoonWorld(new WorldDef { WorkerCount = workers });
        original.AddCollider(ColliderDef.Floor());
        original.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(3f, 0f, 0f)));
        original.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitZ, new Vector3(0f, 0f, 3f)));
        BodyId ball = original.CreateBody(new BodyDef { Position = new Vector3(0f, 2f, 0f), Velocity = new Vector3(4.5f, 0f, 4.5f), Style = CartoonStyle.Figure1 });
        int mostQueued = 0;
        for (int k = 0; k < 120; k++)
        {
            original.Step(1f / 60f);
            mostQueued = Math.Max(mostQueued, original.GetPendingContactCount(ball));
        }

        Assert.That((mostQueued, original.GetPendingContactCount(ball)), Is.EqualTo((2, 0)), "two contacts queued at once, and served");
        byte[] snapshot = new byte[original.GetSnapshotSize()];
        original.WriteSnapshot(snapshot);
        CartoonWorld copy = CartoonWorld.FromSnapshot(snapshot, workers);
        int queuedSteps = 0;
        foreach (CartoonWorld w in new[] { original, copy })
        {
            w.SetPosition(ball, new Vector3(0f, 2f, 0f));
            w.SetVelocity(ball, new Vector3(4.5f, 0f, 0f));
        }

        for (int k = 0; k < 120; k++)
        {
            original.Step(1f / 60f);
            copy.Step(1f / 60f);
            queuedSteps += original.GetPendingContactCount(ball) == 1 ? 1 : 0;
            Assert.That(Lockstep.Difference(original, copy, [ball]), Is.Null, $"step {k} after the restore");
            Assert.That(copy.ComputeStateHash(), Is.EqualTo(original.ComputeStateHash()), $"step {k} after the restore");
        }

        Assert.That(queuedSteps, Is.GreaterThan(0), "the wall is queued while the ball squashes on the floor");
    }

    [Test]
    public void RestoredScene_WithDrivenBodiesAndKinematicTargets_ContinuesBitwise_ForTenThousandSteps([Values(1, 2)] int workers)
    {
        CartoonWorld original = SnapshotFormatTests.Scene(out BodyId[] bodies);
        byte[] snapshot = new byte[original.GetSnapshotSize()];
        original.WriteSnapshot(snapshot);
        CartoonWorld copy = CartoonWorld.FromSnapshot(snapshot, workers);
        Assert.That(Continue(original, copy, bodies, 10_000), Is.Null);
    }

    [Test]
    public void RestoreIntoTheSameWorld_RollsItBack_ToTheSameFuture()
    {
        CartoonWorld world = SnapshotFormatTests.Scene(out BodyId[] bodies);
        byte[] snapshot = new byte[world.GetSnapshotSize()];
        world.WriteSnapshot(snapshot);
        CartoonWorld reference = CartoonWorld.FromSnapshot(snapshot);

        // Play on, including structural changes, then roll back.
        for (int k = 0; k < 200; k++)
        {
            world.Step(1f / 60f);
        }

        world.DestroyBody(bodies[1]);
        world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.3f), Position = new Vector3(0f, 4f, 0f) });
        world.AddCollider(ColliderDef.Box(new Vector3(0f, 0.2f, 0f), new Vector3(0.5f, 0.2f, 0.5f)));
        world.Restore(snapshot);
        Assert.That(world.IsValid(bodies[1]), Is.True);
        Assert.That(Continue(reference, world, bodies, 2_000), Is.Null);
    }

    [Test]
    public void RollbackPastCreatedBodies_ThenCreatingOne_ContinuesLikeTheOriginal()
    {
        // The rolled-back bodies leave their slots (past the snapshot's high-water mark) with components of modes they
        // were in; a body created there afterwards must behave as in a world that never had them.
        CartoonWorld world = SnapshotFormatTests.Scene(out BodyId[] bodies);
        byte[] snapshot = new byte[world.GetSnapshotSize()];
        world.WriteSnapshot(snapshot);
        CartoonWorld reference = CartoonWorld.FromSnapshot(snapshot);
        for (int k = 0; k < 3; k++)
        {
            world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.2f), Position = new Vector3(-1f + k, 0.6f, 0f), Velocity = new Vector3(0.5f, -2f, 0f) });
        }

        for (int k = 0; k < 120; k++)
        {
            world.Step(1f / 60f);
        }

        world.Restore(snapshot);
        var def = new BodyDef { Shape = ShapeDef.Sphere(0.2f), Position = new Vector3(0.2f, 1.5f, 0f), Velocity = new Vector3(1f, 0f, 0f) };
        BodyId created = world.CreateBody(def);
        Assert.That(reference.CreateBody(def), Is.EqualTo(created), "the same slot and generation");
        Assert.That(Continue(reference, world, [.. bodies, created], 2_000), Is.Null);
    }

    [Test]
    [CancelAfter(240_000)]
    public void RestoredCrowd_SteppedInTwoLanes_ContinuesBitwise_ForTenThousandSteps()
    {
        // 1,100 bodies: more than two lanes' minimum (512 each), so the step really runs on two threads.
        var world = new CartoonWorld(new WorldDef { WorkerCount = 2, BodyCapacity = 2048 });
        world.AddCollider(ColliderDef.Floor());
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-20f, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(20f, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitZ, new Vector3(0f, 0f, -20f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitZ, new Vector3(0f, 0f, 20f)));
        ColliderDef sweeper = ColliderDef.Box(new Vector3(0f, 0.5f, 0f), new Vector3(6f, 0.4f, 0.3f));
        sweeper.IsKinematic = true;
        ColliderId sweep = world.AddCollider(sweeper);
        world.SetKinematicVelocity(sweep, Vector3.Zero, new Vector3(0f, 0.4f, 0f));
        var random = new Random(13);
        var bodies = new List<BodyId>();
        for (int k = 0; k < 1100; k++)
        {
            var at = new Vector3(random.NextSingle() * 36f - 18f, 1f + random.NextSingle() * 8f, random.NextSingle() * 36f - 18f);
            var v = new Vector3(random.NextSingle() * 4f - 2f, random.NextSingle() * 3f, random.NextSingle() * 4f - 2f);
            ShapeDef shape = (k % 3) switch { 0 => ShapeDef.Sphere(0.2f), 1 => ShapeDef.Box(new Vector3(0.2f, 0.15f, 0.1f)), _ => ShapeDef.Cylinder(0.12f, 0.2f) };
            // The crowd's bodies pass through each other (a shared negative group): resting side by side on the floor
            // they would form one large island, which the island loop steps too slowly for ten thousand steps (an open
            // limit, docs/reliability.md). The opt-out below still travels in every snapshot.
            CollisionFilter filter = new CollisionFilter(1u, uint.MaxValue, -1);
            bodies.Add(world.CreateBody(new BodyDef { Shape = shape, Position = at, Velocity = v, Style = k % 2 == 0 ? CartoonStyle.Soft : CartoonStyle.Stiff, Filter = filter }));
        }

        world.SetCollisionEnabled(bodies[0], bodies[10], false);

        for (int k = 0; k < 90; k++)
        {
            world.Step(1f / 60f);
        }

        byte[] snapshot = new byte[world.GetSnapshotSize()];
        world.WriteSnapshot(snapshot);
        CartoonWorld copy = CartoonWorld.FromSnapshot(snapshot, workerCount: 2);
        copy.Step(1f / 60f);
        world.Step(1f / 60f);
        Assert.That(world.LastLaneCount, Is.EqualTo(2));
        Assert.That(copy.LastLaneCount, Is.EqualTo(2));
        for (int k = 0; k < 10_000; k++)
        {
            world.Step(1f / 60f);
            copy.Step(1f / 60f);
            string? d = Lockstep.Difference(world, copy, bodies);
            if (d is not null || (k % 1000 == 0 && world.ComputeStateHash() != copy.ComputeStateHash()))
            {
                Assert.Fail($"step {k}: {d ?? "hashes differ"}");
            }
        }
    }
}
