using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.FreeFlight;

/// <summary>
/// In a box of colliders a fifth of the balls are near a wall at any step, so most blocks of 16 mix clear bodies with
/// others: the clear ones take one mixed block of the free pass, the others their own step after it, and a free body
/// whose clearance only ran out is proved clear again without a prediction. Neither may change a bit.
/// </summary>
public class MixedBlockTests
{
    [Test]
    public void MixedBlocks_GiveTheScalarStepsBits_InABoxOfBouncingBalls()
    {
        CartoonWorld.FreePassWidth[] widths = [CartoonWorld.FreePassWidth.Scalar, CartoonWorld.FreePassWidth.Vector256, CartoonWorld.FreePassWidth.Vector512];
        var worlds = new CartoonWorld[widths.Length];
        var bodies = new List<BodyId>[widths.Length];
        for (int w = 0; w < widths.Length; w++)
        {
            (worlds[w], bodies[w]) = BallsInBox(seed: 3);
            worlds[w].FreeWidth = widths[w];
        }

        for (int step = 0; step < 240; step++)
        {
            foreach (CartoonWorld world in worlds)
            {
                world.Step(1f / 60f);
            }

            for (int w = 1; w < worlds.Length; w++)
            {
                string? difference = FreePassTests.FirstDifference(worlds[0], bodies[0], worlds[w], bodies[w]);
                Assert.That(difference, Is.Null, $"{widths[w]} after step {step}");
                Assert.That(worlds[w].ComputeStateHash(), Is.EqualTo(worlds[0].ComputeStateHash()), $"{widths[w]} state hash after step {step}");
            }
        }

        // Only the widest pass has mixed blocks, and the box must really make them (most blocks hold a colliding ball).
        Assert.That(worlds[0].MixedBlockCount, Is.Zero);
        Assert.That(worlds[1].MixedBlockCount, Is.Zero);
        Assert.That(worlds[2].MixedBlockCount, Is.GreaterThan(240 * 10), "mixed blocks over 240 steps of 800 balls");
    }

    [Test]
    public void RenewedClearances_GiveTheBitsOfAFullPrediction_InABoxOfBouncingBalls()
    {
        (CartoonWorld renewing, List<BodyId> a) = BallsInBox(seed: 4);
        (CartoonWorld predicting, List<BodyId> b) = BallsInBox(seed: 4);
        predicting.RenewClearances = false;
        for (int step = 0; step < 240; step++)
        {
            renewing.Step(1f / 60f);
            predicting.Step(1f / 60f);
            Assert.That(FreePassTests.FirstDifference(predicting, b, renewing, a), Is.Null, $"after step {step}");
            Assert.That(renewing.ComputeStateHash(), Is.EqualTo(predicting.ComputeStateHash()), $"state hash after step {step}");
        }

        Assert.That(predicting.RenewedClearanceCount, Is.Zero);
        // About one free ball in 15 runs out of its quarter-second look-ahead each step.
        Assert.That(renewing.RenewedClearanceCount, Is.GreaterThan(240 * 10), "renewed clearances over 240 steps of 800 balls");
    }

    [Test]
    public void MixedBlocks_GiveTheSameBits_OnOneAndTwoWorkers()
    {
        // 1,100 balls: two lanes of 550, so the second lane's blocks start off the first's grid of 16.
        (CartoonWorld one, List<BodyId> a) = BallsInBox(seed: 5, count: 1100);
        (CartoonWorld two, List<BodyId> b) = BallsInBox(seed: 5, count: 1100, workers: 2);
        for (int step = 0; step < 120; step++)
        {
            one.Step(1f / 60f);
            two.Step(1f / 60f);
            Assert.That(FreePassTests.FirstDifference(one, a, two, b), Is.Null, $"after step {step}");
        }

        Assert.That(two.LastLaneCount, Is.EqualTo(2));
        Assert.That(two.MixedBlockCount, Is.GreaterThan(120 * 10));
    }

    [Test]
    public void MixedBlocks_StepSteadyDrivenBodiesOnce_AmongBouncingBalls()
    {
        // Every third body is driven by a host in slow steady flight near the box's middle (the driven pass takes its
        // runs): a block mixing clear balls, driven bodies and colliding balls must step each body exactly once.
        var worlds = new CartoonWorld[2];
        var bodies = new List<BodyId>[2];
        for (int w = 0; w < 2; w++)
        {
            (worlds[w], bodies[w]) = BallsInBox(seed: 6, driveEvery: 3);
            worlds[w].FreeWidth = w == 0 ? CartoonWorld.FreePassWidth.Scalar : CartoonWorld.FreePassWidth.Vector512;
        }

        for (int step = 0; step < 180; step++)
        {
            for (int w = 0; w < 2; w++)
            {
                for (int k = 0; k < bodies[w].Count; k += 3)
                {
                    // The host's body drifts at 0.1 m/s along x from its start (2.4 cm/s^2 would not matter).
                    float time = (step + 1) / 60f;
                    worlds[w].Drive(bodies[w][k], DrivenStart(k) + new Vector3(0.1f * time, 0f, 0f), new Vector3(0.1f, 0f, 0f));
                }

                worlds[w].Step(1f / 60f);
            }

            Assert.That(FreePassTests.FirstDifference(worlds[0], bodies[0], worlds[1], bodies[1]), Is.Null, $"after step {step}");
            Assert.That(worlds[1].ComputeStateHash(), Is.EqualTo(worlds[0].ComputeStateHash()), $"state hash after step {step}");
        }

        Assert.That(worlds[1].MixedBlockCount, Is.GreaterThan(180 * 5));
        for (int k = 0; k < bodies[1].Count; k += 3)
        {
            // Stepped once a step: the driven body is where its host put it.
            Assert.That(worlds[1].GetMotion(bodies[1][k]).Center.X, Is.EqualTo(DrivenStart(k).X + (0.1f * 3f)).Within(1e-4f));
        }
    }

    /// <summary>Where the host's body <paramref name="k"/> starts: on a 2 m grid around the box's middle.</summary>
    private static Vector3 DrivenStart(int k) => new(((k / 3) % 4) - 1.5f, (((k / 3) / 4) % 4) - 1.5f, (((k / 3) / 16) % 4) - 1.5f);

    /// <summary><paramref name="count"/> elastic 0.5 m balls thrown about a closed 16 m box under gravity, passing through each other.</summary>
    /// <remarks>With <paramref name="driveEvery"/> every such body is a driven one (small, 0.1 m: the grid of starts is 1 m apart) instead.</remarks>
    private static (CartoonWorld World, List<BodyId> Bodies) BallsInBox(int seed, int count = 800, int workers = 1, int driveEvery = 0)
    {
        const float half = 8f;
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), BodyCapacity = count, WorkerCount = workers });
        foreach (Vector3 axis in (ReadOnlySpan<Vector3>)[Vector3.UnitX, Vector3.UnitY, Vector3.UnitZ])
        {
            world.AddCollider(ColliderDef.HalfSpace(axis, -half * axis));
            world.AddCollider(ColliderDef.HalfSpace(-axis, half * axis));
        }

        var random = new Random(seed);
        CartoonStyle style = CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f);
        var bodies = new List<BodyId>();
        for (int i = 0; i < count; i++)
        {
            var position = new Vector3(Uniform(random, half - 1f), Uniform(random, half - 1f), Uniform(random, half - 1f));
            var velocity = new Vector3(Uniform(random, 8f), Uniform(random, 8f), Uniform(random, 8f));
            if (driveEvery > 0 && i % driveEvery == 0)
            {
                bodies.Add(world.CreateDrivenBody(new DrivenBodyDef { Shape = ShapeDef.Sphere(0.1f), Position = DrivenStart(i), Velocity = new Vector3(0.1f, 0f, 0f), Style = style, Filter = new CollisionFilter(1u, uint.MaxValue, -1) }));
                continue;
            }

            bodies.Add(world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.5f), Position = position, Velocity = velocity, Style = style, Filter = new CollisionFilter(1u, uint.MaxValue, -1) }));
        }

        return (world, bodies);
    }

    private static float Uniform(Random random, float half) => (2f * random.NextSingle() - 1f) * half;
}
