using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Snapshots;

/// <summary>Bitwise continuation of a world whose bodies collide with each other (<see cref="WorldDef.BodyContacts"/>).</summary>
public class BodyContactLockstepTests
{
    /// <summary>
    /// 8 bodies thrown about a closed 8 m box in zero gravity, one pair switched off; snapshotted mid-run while pairs
    /// are squashing. Zero gravity keeps every body bouncing (no pile, so no dense island).
    /// </summary>
    private static CartoonWorld Box(out BodyId[] bodies)
    {
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, BodyContacts = true, BodyCapacity = 32, EventCapacity = 1024 });
        const float h = 4f;
        w.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -h, 0f)));
        w.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, h, 0f)));
        w.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-h, 0f, 0f)));
        w.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(h, 0f, 0f)));
        w.AddCollider(ColliderDef.HalfSpace(Vector3.UnitZ, new Vector3(0f, 0f, -h)));
        w.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitZ, new Vector3(0f, 0f, h)));
        var random = new Random(7);
        bodies = new BodyId[8];
        for (int i = 0; i < bodies.Length; i++)
        {
            // A 2 x 2 x 2 grid 2 m apart: no two bodies (reach 0.52 m) start overlapping.
            var p = new Vector3(-1f + (2f * (i % 2)), -1f + (2f * (i / 2 % 2)), -1f + (2f * (i / 4)));
            var v = new Vector3((float)(random.NextDouble() * 8 - 4), (float)(random.NextDouble() * 8 - 4), (float)(random.NextDouble() * 8 - 4));
            ShapeDef shape = i % 3 == 0 ? ShapeDef.Box(new Vector3(0.3f)) : ShapeDef.Sphere(0.4f);
            bodies[i] = w.CreateBody(new BodyDef { Shape = shape, Position = p, Velocity = v, Style = CartoonStyle.Figure1.WithRestitution(0.9f) });
        }

        w.SetCollisionEnabled(bodies[0], bodies[1], false);
        return w;
    }

    [Test]
    public void RestoredBodyContactWorld_ContinuesBitwise_OnOneAndTwoWorkers([Values(1, 2)] int workers)
    {
        CartoonWorld original = Box(out BodyId[] bodies);
        int bodyImpacts = 0;
        for (int k = 0; k < 90; k++)
        {
            original.Step(1f / 60f);
            foreach (CartoonEvent e in original.Events)
            {
                bodyImpacts += e.Kind == CartoonEventKind.Impact && !e.OtherBody.IsNull ? 1 : 0;
            }
        }

        Assert.That(bodyImpacts, Is.GreaterThan(0), "bodies met each other before the snapshot");
        byte[] snapshot = new byte[original.GetSnapshotSize()];
        original.WriteSnapshot(snapshot);
        CartoonWorld copy = CartoonWorld.FromSnapshot(snapshot, workers);
        Assert.That(copy.ComputeStateHash(), Is.EqualTo(original.ComputeStateHash()));
        int later = 0;
        for (int k = 0; k < 600; k++)
        {
            original.Step(1f / 60f);
            copy.Step(1f / 60f);
            string? d = Lockstep.Difference(original, copy, bodies);
            Assert.That(d, Is.Null, $"step {k}");
            foreach (CartoonEvent e in original.Events)
            {
                later += e.Kind == CartoonEventKind.Impact && !e.OtherBody.IsNull ? 1 : 0;
            }
        }

        Assert.That(later, Is.GreaterThan(0), "bodies met each other after the restore too");
        Assert.That(copy.ComputeStateHash(), Is.EqualTo(original.ComputeStateHash()));
        Assert.That(copy.IsCollisionEnabled(bodies[0], bodies[1]), Is.False, "the pair's opt-out was restored");
    }
}
