using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Tests.Properties;
using NUnit.Framework;

namespace CartoonSim.Tests.Collision;

/// <summary>
/// The clearance proofs (a separating side of a still collider's bounds under the directional approach bound, and
/// conservative advancement over poses shared by every collider in reach) skip a second-surface search or a slot-turn
/// check only where it could find nothing: with them on and off, every step's state must be the same bits, and they
/// must actually stand for searches (a proof that never fires would pass the comparison too).
/// </summary>
public class ClearanceProofTests
{
    private const float Dt = 1f / 60f;

    [TestCase(DeformationMode.Planar)]
    [TestCase(DeformationMode.Volume)]
    public void ClearanceProofs_LeaveEveryStepBitIdentical_WhenBallsSquashOnARowOfBlocks(DeformationMode deformation)
    {
        CartoonWorld proved = Blocks(deformation);
        CartoonWorld searched = Blocks(deformation);
        searched.ClearanceProofs = false;
        for (int step = 0; step < 240; step++)
        {
            proved.Step(Dt);
            searched.Step(Dt);
            Assert.That(proved.ComputeStateHash(), Is.EqualTo(searched.ComputeStateHash()), $"state hash after step {step}");
        }

        TestContext.Out.WriteLine($"proofs stood for {proved.ProvedClearCount} searches and checks");
        Assert.That(searched.ProvedClearCount, Is.Zero);
        // 12 balls, each squashing on a block of a row (1 m blocks 0.1 m apart), some across a gap: the blocks beside
        // the one hit are searched at every event of each collision.
        Assert.That(proved.ProvedClearCount, Is.GreaterThan(100), "searches and checks a proof stood for");
    }

    [Test]
    public void ClearanceProofs_LeaveEveryStepBitIdentical_WhenBallsBounceInAClosedBox()
    {
        // The second-surface search of a ball squashing on one wall of a box against the five others: they are culled
        // by the collision's swept bound (with the proofs on) or by the search's looser displacement (off), proved
        // clear, or searched; near an edge or a corner the next wall is queued (pending pushes). Either way the same bits.
        CartoonWorld proved = BallsInABox();
        CartoonWorld searched = BallsInABox();
        searched.ClearanceProofs = false;
        for (int step = 0; step < 300; step++)
        {
            proved.Step(Dt);
            searched.Step(Dt);
            Assert.That(proved.ComputeStateHash(), Is.EqualTo(searched.ComputeStateHash()), $"state hash after step {step}");
        }

        TestContext.Out.WriteLine($"proofs stood for {proved.ProvedClearCount} searches and checks");
        Assert.That(searched.ProvedClearCount, Is.Zero);
        Assert.That(proved.ProvedClearCount, Is.GreaterThan(0), "searches a proof stood for");
    }

    [Test]
    public void ClearanceProofs_LeaveEveryStepBitIdentical_OverRandomWorlds()
    {
        long fired = 0;
        var gate = new object();
        PropertySeeds.Sample(WorldGen.World(), spec =>
        {
            var withProofs = new List<ulong>();
            var without = new List<ulong>();
            long count = 0;
            WorldRun.Run(spec, afterStep: (w, step, bodies) =>
            {
                withProofs.Add(w.ComputeStateHash());
                count = w.ProvedClearCount;
            });
            WorldRun.Run(spec, afterStep: (w, step, bodies) => without.Add(w.ComputeStateHash()), setup: w => w.ClearanceProofs = false);
            for (int k = 0; k < Math.Min(withProofs.Count, without.Count); k++)
            {
                if (withProofs[k] != without[k])
                {
                    throw new InvalidOperationException($"state hash differs after step {k}\n{spec}");
                }
            }

            if (withProofs.Count != without.Count)
            {
                throw new InvalidOperationException($"{withProofs.Count} against {without.Count} steps\n{spec}");
            }

            lock (gate)
            {
                fired += count;
            }
        }, 40, s => s.ToString());

        TestContext.Out.WriteLine($"proofs stood for {fired} searches and checks over the worlds");
        Assert.That(fired, Is.GreaterThan(0), "searches and checks a proof stood for over the worlds");
    }

    /// <summary>
    /// Sixty balls (radius 0.3 m, restitution 1, no rest) thrown at 3-9 m/s in every direction inside a closed 4 m box of
    /// six half-spaces, under gravity.
    /// </summary>
    private static CartoonWorld BallsInABox()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        const float Half = 2f;
        foreach (Vector3 n in new[] { Vector3.UnitX, -Vector3.UnitX, Vector3.UnitY, -Vector3.UnitY, Vector3.UnitZ, -Vector3.UnitZ })
        {
            world.AddCollider(ColliderDef.HalfSpace(n, -Half * n));
        }

        CartoonStyle style = CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f);
        var random = new Random(11);
        for (int i = 0; i < 60; i++)
        {
            var position = new Vector3(3f * random.NextSingle() - 1.5f, 3f * random.NextSingle() - 1.5f, 3f * random.NextSingle() - 1.5f);
            var direction = Vector3.Normalize(new Vector3(2f * random.NextSingle() - 1f, 2f * random.NextSingle() - 1f, 2f * random.NextSingle() - 1f) + new Vector3(1e-3f, 0f, 0f));
            world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.3f), Position = position, Velocity = (3f + 6f * random.NextSingle()) * direction, Style = style });
        }

        return world;
    }

    /// <summary>
    /// Twelve balls (radius 0.3 m, restitution 1) thrown down at 4-7 m/s, some sideways, onto a row of 1 m blocks 0.1 m
    /// apart; six land across a gap between two blocks, so that both are touched and one is queued (pending pushes).
    /// </summary>
    private static CartoonWorld Blocks(DeformationMode deformation)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = deformation });
        for (int b = 0; b < 14; b++)
        {
            world.AddCollider(ColliderDef.Box(new Vector3(1.1f * b, -0.2f, 0f), new Vector3(0.5f, 0.2f, 0.5f)));
        }

        CartoonStyle style = CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f);
        for (int i = 0; i < 12; i++)
        {
            // Even balls over a block's middle third, odd ones over the gap after it.
            float x = 1.1f * (i + 1) + (i % 2 == 0 ? 0.1f * (i % 3) : 0.55f);
            var velocity = new Vector3(0.5f * ((i % 5) - 2), -4f - 0.25f * i, 0f);
            world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.3f), Position = new Vector3(x, 1.5f + 0.1f * i, 0f), Velocity = velocity, Style = style, Filter = new CollisionFilter(1u, uint.MaxValue, -1) });
        }

        return world;
    }
}
