using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Tests.Snapshots;
using NUnit.Framework;

namespace CartoonSim.Tests.FreeFlight;

/// <summary>
/// A free body's clearance bounds its extent by the stretch it can reach over the look-ahead (the stretch follows the
/// speed, whose largest value along the parabola is at an end), not by s_max: a ball flying within a metre of a wall is
/// handed to the free pass, and no body handed over may move by a different bit than the full prediction moves it.
/// </summary>
public class FreeExtentTests
{
    private const float Dt = 1f / 60f;

    [Test]
    public void Clearance_HandsANearWallBallToTheFreePass_WhenItsStretchCannotReachTheWall()
    {
        // After one step the 0.5 m Figure 1 ball (s_max 2, k 0.1) flies at (0, -0.1635, 3) m/s; a quarter second on
        // (the look-ahead) at (0, -2.616, 3), speed 3.980: stretch (0.398 x 2 + 1) / 1.398 = 1.2847, extent
        // 0.5 x 1.2847 x 1.001 = 0.6430 m, under the 0.66 m to the wall (the s_max bound was 1.0 m). Parallel to the
        // wall and across gravity its centre never nears it: clear for the whole look-ahead, to the bit.
        CartoonWorld world = BallBesideWall(0.66f);
        world.Step(Dt);
        double lookAhead = world.Time + 0.25;
        Assert.That(world.CountClear(lookAhead), Is.EqualTo(1), "clear for the look-ahead");
        Assert.That(world.CountClear(Math.BitIncrement(lookAhead)), Is.Zero, "not past it");
    }

    [Test]
    public void Clearance_KeepsABallOffTheFreePass_WhenItsStretchMayReachTheWall()
    {
        // The same ball 0.64 m from the wall: the 0.6430 m its stretch may reach over the look-ahead is past the wall.
        CartoonWorld world = BallBesideWall(0.64f);
        world.Step(Dt);
        Assert.That(world.CountClear(world.Time + Dt), Is.Zero);
    }

    [Test]
    public void TightFreeExtent_LeavesEveryBodysMotionBitIdentical_InABoxOfBouncingBalls()
    {
        (CartoonWorld tight, List<BodyId> a) = BallsInBox(seed: 6);
        (CartoonWorld loose, List<BodyId> b) = BallsInBox(seed: 6);
        loose.TightFreeExtent = false;
        long tightClear = 0, looseClear = 0;
        for (int step = 0; step < 240; step++)
        {
            tight.Step(Dt);
            loose.Step(Dt);
            Assert.That(FreePassTests.FirstDifference(tight, a, loose, b), Is.Null, $"after step {step}");
            tightClear += tight.CountClear(tight.Time + Dt);
            looseClear += loose.CountClear(loose.Time + Dt);
        }

        TestContext.Out.WriteLine($"clear body-steps: tight {tightClear}, loose {looseClear} of {240 * a.Count}");
        // The comparison means something only where the tight extent hands over bodies the loose one kept back.
        Assert.That(tightClear - looseClear, Is.GreaterThan(240 * 10), "body-steps handed to the free pass by the tight extent only");
    }

    [Test]
    public void TightFreeExtent_LeavesThePinnedScenesMotionBitIdentical()
    {
        // The pinned scene's hash holds every body's clearance, which the tight extent lengthens: its motion must not
        // change by a bit.
        CartoonWorld tight = PinnedScene.Run();
        CartoonWorld loose = PinnedScene.Run(setup: w => w.TightFreeExtent = false);
        Assert.That(FreePassTests.FirstDifference(tight, Bodies(tight), loose, Bodies(loose)), Is.Null);
    }

    private static List<BodyId> Bodies(CartoonWorld world)
    {
        var bodies = new BodyId[world.BodyCount];
        world.CopyBodies(bodies);
        return [.. bodies];
    }

    private static CartoonWorld BallBesideWall(float distance)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, Vector3.Zero));
        world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.5f), Position = new Vector3(distance, 5f, 0f), Velocity = new Vector3(0f, 0f, 3f), Style = CartoonStyle.Figure1 });
        return world;
    }

    private static (CartoonWorld World, List<BodyId> Bodies) BallsInBox(int seed)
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
        var bodies = new List<BodyId>();
        for (int i = 0; i < 400; i++)
        {
            var position = new Vector3(Uniform(random, half - 1f), Uniform(random, half - 1f), Uniform(random, half - 1f));
            var velocity = new Vector3(Uniform(random, 5f), Uniform(random, 5f), Uniform(random, 5f));
            bodies.Add(world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.5f), Position = position, Velocity = velocity, Style = style, Filter = new CollisionFilter(1u, uint.MaxValue, -1) }));
        }

        return (world, bodies);
    }

    private static float Uniform(Random random, float a) => (float)((random.NextDouble() * 2.0) - 1.0) * a;
}
