using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using CartoonSim.Tests.Snapshots;
using NUnit.Framework;

namespace CartoonSim.Tests.FreeFlight;

/// <summary>
/// A free body's clearance does not solve for the half-spaces its centre cannot near within twice the look-ahead
/// (<see cref="CartoonWorld.FarFromDrop"/>): their first drop time lies beyond the look-ahead, so they could not lower
/// it. The clearances, and so every state bit, are the ones solving for every plane gives.
/// </summary>
public class FarPlaneTests
{
    private const float Dt = 1f / 60f;

    [Test]
    public void FarFromDrop_IsTrue_WhenTheLargestDropOverTheHorizonIsUnderHalfTheGap()
    {
        // Approaching at 1 m/s under 9.81 m/s² along the normal, over 0.5 s: a drop of at most 0.5 + 9.81 x 0.125 =
        // 1.72625 m, half of a 3.4525 m gap.
        Assert.That(CartoonWorld.FarFromDrop(-1.0, -9.81, 3.4526, 0.5), Is.True);
        Assert.That(CartoonWorld.FarFromDrop(-1.0, -9.81, 3.4524, 0.5), Is.False);
        // Leaving the plane with gravity pulling away from it: no drop at all, any gap is far.
        Assert.That(CartoonWorld.FarFromDrop(3.0, 9.81, 1e-6, 0.5), Is.True);
        // Leaving it, but gravity pulls back: only the gravity term counts (9.81 x 0.125 = 1.22625 m).
        Assert.That(CartoonWorld.FarFromDrop(3.0, -9.81, 2.4526, 0.5), Is.True);
        Assert.That(CartoonWorld.FarFromDrop(3.0, -9.81, 2.4524, 0.5), Is.False);
    }

    [Test]
    public void FarFromDrop_IsFalse_WhenAnyInputIsNotANumber()
    {
        Assert.That(CartoonWorld.FarFromDrop(double.NaN, -9.81, 100.0, 0.5), Is.False);
        Assert.That(CartoonWorld.FarFromDrop(-1.0, double.NaN, 100.0, 0.5), Is.False);
        Assert.That(CartoonWorld.FarFromDrop(-1.0, -9.81, double.NaN, 0.5), Is.False);
        Assert.That(CartoonWorld.FarFromDrop(double.NegativeInfinity, -9.81, 100.0, 0.5), Is.False);
    }

    [Test]
    public void FarFromDrop_PutsTheComputedFirstDropBeyondHalfTheHorizon_ForRandomPlanes()
    {
        // What the clearance rests on: where a plane is skipped, the root it would have solved for (the same quadratic,
        // FirstTimeDrop's) is beyond the look-ahead (half the horizon), so it could not have lowered the clearance. Drawn
        // so that a third of the skipped planes lie within 10 % of the test's edge (the drop bound near half the gap).
        var random = new Random(10);
        int skipped = 0, nearEdge = 0;
        for (int k = 0; k < 200_000; k++)
        {
            double vn = (random.NextDouble() * 2.0 - 1.0) * Math.Pow(10.0, random.Next(-3, 3));
            double gn = (random.NextDouble() * 2.0 - 1.0) * 30.0 * (random.Next(4) == 0 ? 0.0 : 1.0);
            double horizon = random.Next(3) == 0 ? 0.5 : 2.0 * (8.0 / 60.0) * (0.5 + random.NextDouble());
            double drop = Math.Max(0.0, -vn) * horizon + (Math.Max(0.0, -gn) * 0.5 * horizon * horizon);
            double gap = random.Next(3) == 0 ? 2.0 * drop * (1.0 + 0.1 * random.NextDouble()) : Math.Pow(10.0, -6.0 + 8.0 * random.NextDouble());
            if (!CartoonWorld.FarFromDrop(vn, gn, gap, horizon))
            {
                continue;
            }

            skipped++;
            nearEdge += gap < 2.2 * drop ? 1 : 0;
            double root = Quadratic.FirstPositiveRoot(0.5 * gn, vn, gap);
            Assert.That(root, Is.GreaterThan(0.5 * horizon), $"vn {vn:R}, gn {gn:R}, gap {gap:R}, horizon {horizon:R}");
        }

        Assert.That(skipped, Is.GreaterThan(100_000));
        Assert.That(nearEdge, Is.GreaterThan(30_000));
    }

    [Test]
    public void SkipFarPlanes_LeavesEveryStateBitIdentical_InABoxOfBouncingBalls()
    {
        // The state hash holds every body's clearance (the free pass's hand-over), not only its motion.
        CartoonWorld skipping = BallsInBox(seed: 3);
        CartoonWorld solving = BallsInBox(seed: 3);
        solving.SkipFarPlanes = false;
        long clear = 0;
        for (int step = 0; step < 240; step++)
        {
            skipping.Step(Dt);
            solving.Step(Dt);
            Assert.That(skipping.ComputeStateHash(), Is.EqualTo(solving.ComputeStateHash()), $"state hash after step {step}");
            clear += skipping.CountClear(skipping.Time + Dt);
        }

        // The comparison means something only where clearances were made: most of the 400 balls fly clear.
        Assert.That(clear, Is.GreaterThan(240 * 200));
    }

    [Test]
    public void SkipFarPlanes_LeavesThePinnedScenesStateBitIdentical()
    {
        ulong skipping = PinnedScene.Run().ComputeStateHash();
        ulong solving = PinnedScene.Run(setup: w => w.SkipFarPlanes = false).ComputeStateHash();
        Assert.That(skipping, Is.EqualTo(solving));
    }

    private static CartoonWorld BallsInBox(int seed)
    {
        const float half = 8f;
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), BodyCapacity = 400 });
        foreach (Vector3 axis in (ReadOnlySpan<Vector3>)[Vector3.UnitX, Vector3.UnitY, Vector3.UnitZ])
        {
            world.AddCollider(ColliderDef.HalfSpace(axis, -half * axis));
            world.AddCollider(ColliderDef.HalfSpace(-axis, half * axis));
        }

        var random = new Random(seed);
        CartoonStyle style = CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f);
        for (int i = 0; i < 400; i++)
        {
            var position = new Vector3(Uniform(random, half - 1f), Uniform(random, half - 1f), Uniform(random, half - 1f));
            var velocity = new Vector3(Uniform(random, 5f), Uniform(random, 5f), Uniform(random, 5f));
            world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.5f), Position = position, Velocity = velocity, Style = style, Filter = new CollisionFilter(1u, uint.MaxValue, -1) });
        }

        return world;
    }

    private static float Uniform(Random random, float a) => (float)((random.NextDouble() * 2.0) - 1.0) * a;
}
