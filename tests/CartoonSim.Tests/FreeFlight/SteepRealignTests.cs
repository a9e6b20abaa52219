using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.FreeFlight;

/// <summary>
/// Bodies bouncing straight up and down on a floor are steep paths, and each spends about half its flight near its apex,
/// where the vector free pass cannot rule out the steep window and hands the lane to the scalar rules. Those lanes keep
/// the pass's own alignment where the rules come to the plain align onto the new velocity, and a clear body among
/// colliding ones starts a mixed block instead of a scalar step when enough of the 16 from it are clear. Neither may
/// change a bit against the scalar step.
/// </summary>
public class SteepRealignTests
{
    private const float Dt = 1f / 60f;

    [TestCase(1)]
    [TestCase(2)]
    [TestCase(3)]
    public void SteepRealign_GivesTheScalarStepsBits_InAFloorDropOfVerticalBounces(int seed)
    {
        string[] names = ["scalar", "512", "512 without the kept align", "256"];
        var worlds = new CartoonWorld[names.Length];
        var bodies = new List<BodyId>[names.Length];
        for (int w = 0; w < names.Length; w++)
        {
            (worlds[w], bodies[w]) = VerticalDrop(seed);
        }

        worlds[0].FreeWidth = CartoonWorld.FreePassWidth.Scalar;
        worlds[1].FreeWidth = CartoonWorld.FreePassWidth.Vector512;
        worlds[2].FreeWidth = CartoonWorld.FreePassWidth.Vector512;
        worlds[2].RealignKeepsVectorAlign = false;
        worlds[3].FreeWidth = CartoonWorld.FreePassWidth.Vector256;
        for (int step = 0; step < 300; step++)
        {
            foreach (CartoonWorld world in worlds)
            {
                world.Step(Dt);
            }

            ulong hash = worlds[0].ComputeStateHash();
            for (int w = 1; w < worlds.Length; w++)
            {
                if (step % 10 == 9)
                {
                    Assert.That(FreePassTests.FirstDifference(worlds[0], bodies[0], worlds[w], bodies[w]), Is.Null, $"{names[w]} after step {step}");
                }

                Assert.That(worlds[w].ComputeStateHash(), Is.EqualTo(hash), $"{names[w]} state hash after step {step}");
            }
        }

        // The drop must really mix clear bodies among colliding ones and keep vector alignments near the apex (about
        // a dozen mixed blocks and as many kept lanes a step once the bounces spread).
        Assert.That(worlds[1].MixedBlockCount, Is.GreaterThan(300 * 4), "mixed blocks");
        Assert.That(worlds[1].KeptVectorAlignCount, Is.GreaterThan(300 * 4), "lanes that kept the vector alignment");
        Assert.That(worlds[2].KeptVectorAlignCount, Is.Zero);
    }

    /// <summary>
    /// 600 bodies (spheres, boxes, cylinders) dropped 0.5-4 m onto a floor, elastic, rest speed 0, each with a speed
    /// across gravity of exactly 0, within round-off of it (1e-7 m/s), 1 mm/s or 0.5 m/s: steep bounces all.
    /// </summary>
    private static (CartoonWorld World, List<BodyId> Bodies) VerticalDrop(int seed)
    {
        const int count = 600;
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), BodyCapacity = count });
        world.AddCollider(ColliderDef.Floor());
        CartoonStyle style = CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f);
        ShapeDef[] shapes = [ShapeDef.Sphere(0.4f), ShapeDef.Box(new Vector3(0.4f, 0.3f, 0.3f)), ShapeDef.Cylinder(0.3f, 0.4f)];
        float[] across = [0f, 1e-7f, 1e-3f, 0.5f];
        var random = new Random(seed);
        var bodies = new List<BodyId>();
        for (int i = 0; i < count; i++)
        {
            var position = new Vector3(1.2f * (i % 25), 0.5f + (3.5f * random.NextSingle()), 1.2f * (i / 25));
            float angle = 2f * MathF.PI * random.NextSingle();
            var velocity = new Vector3(MathF.Cos(angle), 0f, MathF.Sin(angle)) * across[random.Next(across.Length)];
            velocity.Y = 2f * random.NextSingle() - 1f;
            Quaternion orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, (MathF.PI / 2f) + (0.2f * (random.NextSingle() - 0.5f)));
            bodies.Add(world.CreateBody(new BodyDef { Shape = shapes[i % shapes.Length], Position = position, Velocity = velocity, Orientation = orientation, Style = style, Filter = new CollisionFilter(1u, uint.MaxValue, -1) }));
        }

        return (world, bodies);
    }
}
