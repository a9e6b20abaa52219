using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Benchmarks.Floor;
using CartoonSim.Benchmarks.Scenes;
using CartoonSim.Scenes;
using NUnit.Framework;

namespace CartoonSim.Benchmarks.Tests;

/// <summary>
/// The floor kernels do the same work as CartoonSim's free flight: after many steps their centre, velocity, stretch,
/// orientation and forward sign agree with <see cref="CartoonWorld.GetPose(BodyId)"/> / <see cref="CartoonWorld.GetMotion"/>
/// of the same scene.
/// </summary>
[TestFixture]
public sealed class FreeFlightFloorTests
{
    private const float Dt = 1f / 60f;

    /// <summary>The agreement the floor claims: 1e-5 relative on every compared quantity.</summary>
    private const double Tolerance = 1e-5;

    // 63 x 16 + 13: the 16-wide path runs 63 blocks, one 8-wide block and a scalar tail of 5; the 8-wide path 127 blocks and 5.
    private const int Bodies = 1_021;

    private static IEnumerable<SimdWidth> Widths => [SimdWidth.Vector512, SimdWidth.Vector256, SimdWidth.Scalar];

    [Test]
    public void FreeFlightSoA_MatchesCartoonWorld_After600Steps([ValueSource(nameof(Widths))] SimdWidth width)
    {
        SceneDef scene = BenchScenes.FreeFlight(Bodies, seed: 1);
        var floor = new FreeFlightSoA(scene, width);
        SceneInstance instance = scene.CreateWorld();

        Run(600, floor.Step, instance.World.Step);

        Errors errors = Compare(instance, i => floor[i]);
        TestContext.Out.WriteLine($"{width}: {errors}");
        errors.AssertWithin(Tolerance);
        Assert.That(floor.Time, Is.EqualTo(instance.World.Time));
    }

    [Test]
    public void FreeFlightAoS_MatchesCartoonWorld_After600Steps()
    {
        SceneDef scene = BenchScenes.FreeFlight(Bodies, seed: 1);
        var floor = new FreeFlightAoS(scene);
        SceneInstance instance = scene.CreateWorld();

        Run(600, floor.Step, instance.World.Step);

        Errors errors = Compare(instance, i => floor[i]);
        TestContext.Out.WriteLine($"AoS: {errors}");
        errors.AssertWithin(Tolerance);
    }

    [Test]
    public void FreeFlightSoA_MatchesCartoonWorld_AfterRebaseAt30Seconds([ValueSource(nameof(Widths))] SimdWidth width)
    {
        SceneDef scene = BenchScenes.FreeFlight(100, seed: 3);
        var floor = new FreeFlightSoA(scene, width);
        SceneInstance instance = scene.CreateWorld();

        // 40 s: every segment is re-based once (after 30 s), then evaluated 10 s from its new origin.
        Run(2_400, floor.Step, instance.World.Step);

        Assert.That(floor[0].OriginTime, Is.GreaterThan(30.0).And.LessThan(30.1));
        Errors errors = Compare(instance, i => floor[i]);
        TestContext.Out.WriteLine($"{width} after 40 s: {errors}");
        errors.AssertWithin(Tolerance);
    }

    [Test]
    public void FreeFlightSoA_HoldsOrientation_WhenBodyIsAtRestWithoutGravity([ValueSource(nameof(Widths))] SimdWidth width)
    {
        // No gravity: resting bodies stay below the hold speed, so the kernel's masked lanes must keep their pose.
        var tilted = Quaternion.Normalize(new Quaternion(0.1f, 0.2f, 0.3f, 0.9f));
        var bodies = new List<SceneBody>();
        for (int i = 0; i < 37; i++)
        {
            Vector3 velocity = i % 3 == 0 ? Vector3.Zero : new Vector3(i - 18, 0.5f * i, -2f);
            bodies.Add(new SceneBody(SceneShape.Sphere(0.5f), new Vector3(i, 0f, 0f), velocity, tilted, CartoonStyle.Figure1, i));
        }

        var scene = BenchScenes.Apart(new SceneDef("hold", Vector3.Zero, DeformationMode.Volume, bodies, []));
        var floor = new FreeFlightSoA(scene, width);
        SceneInstance instance = scene.CreateWorld();

        Run(120, floor.Step, instance.World.Step);

        FreeFlightBody resting = floor[3];
        Assert.That(new Quaternion(resting.QX, resting.QY, resting.QZ, resting.QW), Is.EqualTo(tilted));
        Assert.That(resting.Stretch, Is.EqualTo(1f));
        Errors errors = Compare(instance, i => floor[i]);
        TestContext.Out.WriteLine($"{width} hold: {errors}");
        errors.AssertWithin(Tolerance);
    }

    [Test]
    public void FloorKernels_MatchCartoonWorld_ThroughSteepApexes([ValueSource(nameof(Widths))] SimdWidth width)
    {
        // Steep throws (vertical, just either side of the steep speed, up to twice it) passing their apex: the floor
        // must lean their axes as CartoonSim's steep-path rule does, and must not where the rule does not.
        var random = new Random(4);
        float steep = 9.81f / (2f * MathF.PI);   // the core's steep speed: |g| / MaxApexTurnRate, one turn a second
        var bodies = new List<SceneBody>();
        for (int i = 0; i < 101; i++)
        {
            float across = (i % 4) switch { 0 => 0f, 1 => steep * 0.999f, 2 => steep * 1.001f, _ => steep * 2f * random.NextSingle() };
            float angle = random.NextSingle() * 2f * MathF.PI;
            var velocity = new Vector3(across * MathF.Cos(angle), 2f + 8f * random.NextSingle(), across * MathF.Sin(angle));
            var orientation = Quaternion.Normalize(new Quaternion(random.NextSingle(), random.NextSingle(), random.NextSingle(), 1f));
            bodies.Add(new SceneBody(SceneShape.Sphere(0.5f), new Vector3(i, 0f, 0f), velocity, orientation, CartoonStyle.Figure1, i));
        }

        var scene = BenchScenes.Apart(new SceneDef("steep", new Vector3(0f, -9.81f, 0f), DeformationMode.Volume, bodies, []));
        var soa = new FreeFlightSoA(scene, width);
        var aos = new FreeFlightAoS(scene);
        SceneInstance instance = scene.CreateWorld();
        int leaning = 0;
        for (int k = 0; k < 150; k++)
        {
            soa.Step(Dt);
            aos.Step(Dt);
            instance.World.Step(Dt);
            for (int i = 0; i < soa.Count; i++)
            {
                FreeFlightBody b = soa[i];
                var v = new Vector3(b.VX, b.VY, b.VZ);
                Vector3 axis = Vector3.Transform(Vector3.UnitX, new Quaternion(b.QX, b.QY, b.QZ, b.QW));
                leaning += v.Length() > 0.05f && MathF.Abs(Vector3.Dot(Vector3.Normalize(v), axis)) < MathF.Cos(1e-3f) ? 1 : 0;
            }
        }

        Errors errors = Compare(instance, i => soa[i]);
        TestContext.Out.WriteLine($"{width} steep: {errors}, {leaning} leaning body-steps");
        errors.AssertWithin(Tolerance);
        Compare(instance, i => aos[i]).AssertWithin(Tolerance);
        Assert.That(leaning, Is.GreaterThan(300), "body-steps leaning off the velocity (the steep rule at work)");
    }

    [Test]
    public void FreeFlightSoA_VectorPathsEqualScalarPathBitForBit_After600Steps([Values(SimdWidth.Vector512, SimdWidth.Vector256)] SimdWidth width)
    {
        // Same operations in the same order lane by lane, no fused multiply-add: the results must be identical.
        SceneDef scene = BenchScenes.FreeFlight(Bodies, seed: 2);
        var vector = new FreeFlightSoA(scene, width);
        var scalar = new FreeFlightSoA(scene, SimdWidth.Scalar);

        Run(600, vector.Step, scalar.Step);

        int differing = 0;
        for (int i = 0; i < Bodies; i++)
        {
            if (!vector[i].Equals(scalar[i]))
            {
                differing++;
            }
        }

        Assert.That(differing, Is.Zero, $"{differing} of {Bodies} bodies differ between {width} and scalar");
    }

    [Test]
    public void FreeFlightSoA_ResolvesAutoToVector512_WhenHardwareAcceleratesIt()
    {
        var floor = new FreeFlightSoA(BenchScenes.FreeFlight(4, seed: 1));

        Assert.That(floor.Width, Is.EqualTo(System.Runtime.Intrinsics.Vector512.IsHardwareAccelerated ? SimdWidth.Vector512 : SimdWidth.Vector256));
    }

    [Test]
    public void FreeFlightSoA_Throws_WhenWidthIsUndefined()
    {
        Assert.That(() => new FreeFlightSoA(BenchScenes.FreeFlight(4, seed: 1), (SimdWidth)9),
            Throws.TypeOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("width"));
    }

    [Test]
    public void FloorKernels_AllocateNothing_WhenStepped()
    {
        SceneDef scene = BenchScenes.FreeFlight(Bodies, seed: 1);
        var soa = new FreeFlightSoA(scene);
        var aos = new FreeFlightAoS(scene);
        soa.Step(Dt);
        aos.Step(Dt);

        long before = GC.GetAllocatedBytesForCurrentThread();
        for (int k = 0; k < 100; k++)
        {
            soa.Step(Dt);
            aos.Step(Dt);
        }

        Assert.That(GC.GetAllocatedBytesForCurrentThread() - before, Is.Zero);
    }

    private static void Run(int steps, Action<float> floor, Action<float> world)
    {
        for (int k = 0; k < steps; k++)
        {
            floor(Dt);
            world(Dt);
        }
    }

    private static Errors Compare(SceneInstance instance, Func<int, FreeFlightBody> floor)
    {
        var errors = default(Errors);
        for (int i = 0; i < instance.Bodies.Count; i++)
        {
            BodyId id = instance.Bodies[i];
            BodyPose pose = instance.World.GetPose(id);
            BodyMotion motion = instance.World.GetMotion(id);
            BodyDeformation deformation = instance.World.GetDeformation(id);
            FreeFlightBody b = floor(i);
            Assert.That(pose.Mode, Is.EqualTo(BodyMode.FreeSpace));
            errors.Center = Math.Max(errors.Center, Relative(b.CenterX, b.CenterY, b.CenterZ, pose.Center));
            errors.Velocity = Math.Max(errors.Velocity, Relative(b.VX, b.VY, b.VZ, motion.Velocity));
            errors.Stretch = Math.Max(errors.Stretch, Math.Abs(b.Stretch - pose.Stretch) / pose.Stretch);
            Quaternion q = pose.Orientation;
            double dq = Math.Sqrt(Sq(b.QX - q.X) + Sq(b.QY - q.Y) + Sq(b.QZ - q.Z) + Sq(b.QW - q.W));
            errors.Orientation = Math.Max(errors.Orientation, dq);
            if (b.Sign != deformation.ForwardSign)
            {
                errors.SignMismatches++;
            }
        }

        return errors;
    }

    private static double Relative(double x, double y, double z, Vector3 expected)
    {
        double d = Math.Sqrt(Sq(x - expected.X) + Sq(y - expected.Y) + Sq(z - expected.Z));
        double scale = Math.Sqrt(Sq(expected.X) + Sq(expected.Y) + Sq(expected.Z));
        return scale > 0 ? d / scale : d;
    }

    private static double Sq(double v) => v * v;

    /// <summary>Largest relative differences over all bodies (orientation: |q_floor - q_world|, both unit).</summary>
    private struct Errors
    {
        public double Center, Velocity, Stretch, Orientation;
        public int SignMismatches;

        public readonly void AssertWithin(double tolerance)
        {
            using (Assert.EnterMultipleScope())
            {
                Assert.That(Center, Is.LessThanOrEqualTo(tolerance), "centre");
                Assert.That(Velocity, Is.LessThanOrEqualTo(tolerance), "velocity");
                Assert.That(Stretch, Is.LessThanOrEqualTo(tolerance), "stretch");
                Assert.That(Orientation, Is.LessThanOrEqualTo(tolerance), "orientation");
                Assert.That(SignMismatches, Is.Zero, "forward sign");
            }
        }

        public override readonly string ToString() =>
            FormattableString.Invariant($"max relative error centre {Center:E2}, velocity {Velocity:E2}, stretch {Stretch:E2}, orientation {Orientation:E2}, forward-sign mismatches {SignMismatches}");
    }
}
