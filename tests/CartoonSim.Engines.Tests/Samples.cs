using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Engines.Tests;

/// <summary>Poses and points shared by the engine tests.</summary>
internal static class Samples
{
    public const float Tolerance = 1e-5f;

    /// <summary>
    /// Poses the core really produces, with stretch != 1: fast free flight in random directions (stretched, turned
    /// along the velocity) in 3D and planar worlds, and balls squashing on a floor.
    /// </summary>
    public static List<BodyPose> StretchedPoses(int seed)
    {
        var random = new Random(seed);
        var poses = new List<BodyPose>();
        foreach (DeformationMode mode in new[] { DeformationMode.Volume, DeformationMode.Planar })
        {
            var world = new CartoonWorld(new WorldDef { Deformation = mode });
            var flying = new List<BodyId>();
            for (int i = 0; i < 8; i++)
            {
                Vector3 velocity = RandomDirection(random, mode) * (5f + 40f * random.NextSingle());
                Vector3 position = new(Signed(random) * 50f, 100f + Signed(random) * 50f, mode == DeformationMode.Planar ? 0f : Signed(random) * 50f);
                flying.Add(world.CreateBody(new BodyDef { Position = position, Velocity = velocity, Orientation = mode == DeformationMode.Planar ? Quaternion.Identity : RandomRotation(random) }));
            }

            world.Step(1f / 60f);
            foreach (BodyId body in flying)
            {
                poses.Add(world.GetPose(body));
                poses.Add(world.GetPose(body, world.PreviousTime + (world.Time - world.PreviousTime) * random.NextDouble()));
            }
        }

        // Squashed: a ball dropped fast onto a tilted floor is mid-collision a few steps later.
        var floorWorld = new CartoonWorld();
        floorWorld.AddCollider(ColliderDef.HalfSpace(Vector3.Normalize(new Vector3(0.2f, 1f, 0.1f)), Vector3.Zero));
        BodyId ball = floorWorld.CreateBody(new BodyDef { Position = new Vector3(0f, 1.2f, 0f), Velocity = new Vector3(3f, -20f, 1f) });
        for (int k = 0; k < 30; k++)
        {
            floorWorld.Step(1f / 120f);
            poses.Add(floorWorld.GetPose(ball));
        }

        poses.RemoveAll(p => MathF.Abs(p.Stretch - 1f) < 0.02f);
        Assert.That(poses.Exists(p => p.Stretch < 0.98f), Is.True, "no squashed pose among the samples");
        Assert.That(poses.Exists(p => p.Stretch > 1.02f), Is.True, "no stretched pose among the samples");
        return poses;
    }

    /// <summary>Rest-shape points: the axes' ends and random points in a 2 m cube.</summary>
    public static Vector3[] RestPoints(int seed)
    {
        var random = new Random(seed);
        var points = new List<Vector3> { Vector3.Zero, Vector3.UnitX, Vector3.UnitY, Vector3.UnitZ, -Vector3.One };
        for (int i = 0; i < 24; i++)
        {
            points.Add(new Vector3(Signed(random), Signed(random), Signed(random)));
        }

        return points.ToArray();
    }

    public static Quaternion RandomRotation(Random random)
    {
        var q = new Quaternion(Signed(random), Signed(random), Signed(random), Signed(random));
        return q.Length() < 1e-3f ? Quaternion.Identity : Quaternion.Normalize(q);
    }

    public static Vector3 RandomDirection(Random random, DeformationMode mode)
    {
        while (true)
        {
            var v = new Vector3(Signed(random), Signed(random), mode == DeformationMode.Planar ? 0f : Signed(random));
            if (v.Length() > 0.1f)
            {
                return Vector3.Normalize(v);
            }
        }
    }

    public static float Signed(Random random) => random.NextSingle() * 2f - 1f;

    /// <summary>A world with a ball thrown over a floor, stepped <paramref name="steps"/> times, ready for interpolation.</summary>
    public static (CartoonWorld World, BodyId Ball, BodyId Other) ThrownBalls(int steps)
    {
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());
        BodyId ball = world.CreateBody(new BodyDef { Position = new Vector3(0f, 3f, 0f), Velocity = new Vector3(6f, 4f, -2f) });
        BodyId other = world.CreateBody(new BodyDef { Position = new Vector3(2f, 5f, 1f), Velocity = new Vector3(-3f, 0f, 8f) });
        for (int k = 0; k < steps; k++)
        {
            world.Step(1f / 30f);
        }

        return (world, ball, other);
    }

    public static void AssertClose(Vector3 actual, Vector3 expected, string what)
    {
        float tolerance = Tolerance * MathF.Max(1f, expected.Length());
        Assert.That(Vector3.Distance(actual, expected), Is.LessThanOrEqualTo(tolerance), $"{what}: {actual} != {expected}");
    }

    public static void AssertClose(Matrix4x4 actual, Matrix4x4 expected, string what)
    {
        foreach (Vector3 p in RestPoints(7))
        {
            AssertClose(Vector3.Transform(p, actual), Vector3.Transform(p, expected), what);
        }

        Assert.That(actual.M14, Is.Zero, what);
        Assert.That(actual.M24, Is.Zero, what);
        Assert.That(actual.M34, Is.Zero, what);
        Assert.That(actual.M44, Is.EqualTo(1f), what);
    }
}
