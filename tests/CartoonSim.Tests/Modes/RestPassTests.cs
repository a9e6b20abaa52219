using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Tests.FreeFlight;
using NUnit.Framework;

namespace CartoonSim.Tests.Modes;

/// <summary>
/// Bodies at rest on a static collider, with gravity pressing them on and no kinematic collider moving, are stepped by
/// the rest pass (the pose capture alone) instead of the per-body event loop. It must give the per-body path's bits
/// while they settle, while they rest, and when something lets them go (gravity turned, a support removed, a kinematic
/// collider set moving), on one worker and on two.
/// </summary>
public class RestPassTests
{
    private const float Dt = 1f / 60f;

    [Test]
    public void RestPass_GivesThePerBodyStepsBits_WhileBodiesSettleAndRest()
    {
        (CartoonWorld pass, List<BodyId> a, _) = Heap(seed: 1);
        (CartoonWorld perBody, List<BodyId> b, _) = Heap(seed: 1);
        perBody.RestPass = false;
        for (int step = 0; step < 900; step++)
        {
            FreePassTests.StepBoth(pass, a, perBody, b, step, Dt);
        }

        Assert.That(perBody.QuietRestCount, Is.Zero);
        // Most of the 240 bodies rest within the 15 s (the library's styles settle), on the floor and on the block.
        Assert.That(CountResting(pass, a), Is.GreaterThan(200), "bodies at rest after 15 s");
        Assert.That(pass.QuietRestCount, Is.GreaterThan(200 * 300), "bodies stepped by the rest pass");
    }

    [Test]
    public void RestPass_LetsBodiesGo_WhenGravityTurnsOffTheirSupport()
    {
        (CartoonWorld pass, List<BodyId> a, _) = Heap(seed: 2);
        (CartoonWorld perBody, List<BodyId> b, _) = Heap(seed: 2);
        perBody.RestPass = false;
        for (int step = 0; step < 900; step++)
        {
            FreePassTests.StepBoth(pass, a, perBody, b, step, Dt);
        }

        int resting = CountResting(pass, a);
        // Gravity 60 degrees off the floor's normal: past any preset's friction, so the hold test lets every rest go.
        var turned = new Vector3(9.81f * MathF.Sin(MathF.PI / 3f), -9.81f * MathF.Cos(MathF.PI / 3f), 0f);
        pass.Gravity = turned;
        perBody.Gravity = turned;
        long quiet = pass.QuietRestCount;
        for (int step = 900; step < 960; step++)
        {
            FreePassTests.StepBoth(pass, a, perBody, b, step, Dt);
        }

        Assert.That(resting, Is.GreaterThan(200));
        Assert.That(CountResting(pass, a), Is.LessThan(resting / 4), "bodies still at rest a second after gravity turned");
        Assert.That(pass.QuietRestCount - quiet, Is.LessThan(resting * 60 / 4), "rest-pass steps after gravity turned");
    }

    [Test]
    public void RestPass_StepsNoBody_WhileAKinematicColliderMoves_OrASupportIsGone()
    {
        (CartoonWorld pass, List<BodyId> a, Handles h) = Heap(seed: 3);
        (CartoonWorld perBody, List<BodyId> b, Handles hb) = Heap(seed: 3);
        perBody.RestPass = false;
        for (int step = 0; step < 900; step++)
        {
            FreePassTests.StepBoth(pass, a, perBody, b, step, Dt);
        }

        // The kinematic slab sweeps along the floor at 1 m/s for half a second: no body goes through the rest pass.
        pass.SetKinematicVelocity(h.Slab, new Vector3(1f, 0f, 0f), Vector3.Zero);
        perBody.SetKinematicVelocity(hb.Slab, new Vector3(1f, 0f, 0f), Vector3.Zero);
        long quiet = pass.QuietRestCount;
        for (int step = 900; step < 930; step++)
        {
            FreePassTests.StepBoth(pass, a, perBody, b, step, Dt);
        }

        Assert.That(pass.QuietRestCount, Is.EqualTo(quiet), "rest-pass steps while a kinematic collider moved");
        pass.SetKinematicVelocity(h.Slab, Vector3.Zero, Vector3.Zero);
        perBody.SetKinematicVelocity(hb.Slab, Vector3.Zero, Vector3.Zero);
        for (int step = 930; step < 990; step++)
        {
            FreePassTests.StepBoth(pass, a, perBody, b, step, Dt);
        }

        // The block the bodies on top rest on is removed: they fall (their support is gone) in both worlds alike.
        int onBlock = CountRestingAbove(pass, a, 0.9f);
        pass.RemoveCollider(h.Block);
        perBody.RemoveCollider(hb.Block);
        for (int step = 990; step < 1050; step++)
        {
            FreePassTests.StepBoth(pass, a, perBody, b, step, Dt);
        }

        Assert.That(onBlock, Is.GreaterThan(5), "bodies resting on the block before it was removed");
        Assert.That(CountRestingAbove(pass, a, 0.9f), Is.Zero, "bodies still resting up where the block was");
    }

    [Test]
    public void RestPass_GivesTheSameBits_OnOneAndTwoWorkers()
    {
        (CartoonWorld one, List<BodyId> a, _) = Heap(seed: 4, count: 1100);
        (CartoonWorld two, List<BodyId> b, _) = Heap(seed: 4, count: 1100, workers: 2);
        for (int step = 0; step < 600; step++)
        {
            FreePassTests.StepBoth(one, a, two, b, step, Dt);
        }

        Assert.That(two.LastLaneCount, Is.EqualTo(2));
        Assert.That(two.QuietRestCount, Is.GreaterThan(900 * 100), "bodies stepped by the rest pass on two workers");
    }

    private static int CountResting(CartoonWorld world, List<BodyId> bodies)
    {
        int n = 0;
        foreach (BodyId body in bodies)
        {
            n += world.GetMode(body) == BodyMode.Rest ? 1 : 0;
        }

        return n;
    }

    private static int CountRestingAbove(CartoonWorld world, List<BodyId> bodies, float height)
    {
        int n = 0;
        foreach (BodyId body in bodies)
        {
            n += world.GetMode(body) == BodyMode.Rest && world.GetMotion(body).Center.Y > height ? 1 : 0;
        }

        return n;
    }

    private readonly record struct Handles(ColliderId Block, ColliderId Slab);

    /// <summary>
    /// <paramref name="count"/> bodies (spheres, boxes and cylinders, the presets' styles in turn) dropped from rest, 1-4 m
    /// up, on a 16 m grid over a floor with a static 6 m block (1 m tall) in its middle and a still kinematic slab on
    /// the floor at one side; walls keep them in.
    /// </summary>
    private static (CartoonWorld World, List<BodyId> Bodies, Handles Colliders) Heap(int seed, int count = 240, int workers = 1)
    {
        const float half = 8f;
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), BodyCapacity = count, WorkerCount = workers });
        world.AddCollider(ColliderDef.Floor());
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-half, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(half, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitZ, new Vector3(0f, 0f, -half)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitZ, new Vector3(0f, 0f, half)));
        ColliderId block = world.AddCollider(ColliderDef.Box(new Vector3(0f, 0.5f, 0f), new Vector3(3f, 0.5f, 3f)));
        ColliderDef slab = ColliderDef.Box(new Vector3(-6f, 0.1f, 0f), new Vector3(1f, 0.1f, 6f));
        slab.IsKinematic = true;
        ColliderId kinematic = world.AddCollider(slab);
        CartoonStyle[] styles = [CartoonStyle.Figure1, CartoonStyle.Stiff, CartoonStyle.Soft, CartoonStyle.LightAndRigid, CartoonStyle.SoftAndHeavy, CartoonStyle.Rigid];
        ShapeDef[] shapes = [ShapeDef.Sphere(0.3f), ShapeDef.Box(new Vector3(0.3f, 0.25f, 0.25f)), ShapeDef.Cylinder(0.25f, 0.3f)];
        var random = new Random(seed);
        int side = (int)Math.Ceiling(Math.Sqrt(count));
        float pitch = 2f * (half - 0.5f) / side;
        var bodies = new List<BodyId>();
        for (int i = 0; i < count; i++)
        {
            var position = new Vector3(-half + 0.5f + pitch * (i % side + 0.5f), 1f + 3f * random.NextSingle() + (MathF.Abs(-half + 0.5f + pitch * (i % side + 0.5f)) < 3.5f ? 1.5f : 0f), -half + 0.5f + pitch * (i / side + 0.5f));
            bodies.Add(world.CreateBody(new BodyDef { Shape = shapes[i % shapes.Length], Position = position, Style = styles[i % styles.Length], Filter = new CollisionFilter(1u, uint.MaxValue, -1) }));
        }

        return (world, bodies, new Handles(block, kinematic));
    }
}
