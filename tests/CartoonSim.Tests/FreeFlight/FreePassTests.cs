using System;
using System.Collections.Generic;
using System.Globalization;
using System.Numerics;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.FreeFlight;

/// <summary>
/// The free pass advances clear bodies 16 (Vector512) or 8 (Vector256) at a time; every width must give the scalar
/// free step's results bit for bit, for every body and step, including the pose captured at the step start (seen
/// through <see cref="CartoonWorld.GetPose(BodyId, double)"/> inside the step).
/// </summary>
public class FreePassTests
{
    [Test]
    [CancelAfter(240_000)]
    public void FreePass_EqualsTheScalarStepBitForBit_AtEveryWidth()
    {
        long clear = 0, compared = 0;
        var gate = new object();
        FreeWorldGen.World(400).Sample(spec =>
        {
            (long c, long n) = CompareWidths(spec);
            lock (gate)
            {
                clear += c;
                compared += n;
            }
        }, iter: 150, print: spec => spec.ToString());
        // The comparison means something only if most bodies really took the free pass.
        Assert.That(clear, Is.GreaterThan(compared / 2), $"{clear} of {compared} body-steps were clear");
    }

    [Test]
    [CancelAfter(240_000)]
    public void FreePass_EqualsTheScalarStepBitForBit_ForSteepThrows()
    {
        // Every body a steep throw (vertical, at the edge of the steep speed, or up to twice it) passing its apex in
        // the run, under every gravity of the generator: the lanes the steep-path rule leans must all be redone.
        long clear = 0, compared = 0;
        var gate = new object();
        FreeWorldGen.SteepWorld(400).Sample(spec =>
        {
            (long c, long n) = CompareWidths(spec);
            lock (gate)
            {
                clear += c;
                compared += n;
            }
        }, iter: 60, print: spec => spec.ToString());
        Assert.That(clear, Is.GreaterThan(compared / 2), $"{clear} of {compared} body-steps were clear");
    }

    [Test]
    public void FreePass_EqualsTheScalarStep_ThroughApexHoldAndRebase()
    {
        // One world per branch, many bodies each, so every vector block holds lanes that take the branch.
        var specs = new[]
        {
            new FreeWorldSpec(new Vector3(0f, -9.81f, 0f), 1000, 11, false, 1f / 60f, 120, 0.0, 0f),
            new FreeWorldSpec(Vector3.Zero, 1000, 12, false, 1f / 60f, 30, 0.1, 0f),
            new FreeWorldSpec(new Vector3(3f, -9.81f, 1f), 1000, 13, true, 0.5f, 80, 0.2, 250_000f),
            new FreeWorldSpec(new Vector3(0f, -9.81f, 0f), 1000, 14, false, 1f / 60f, 120, 0.0, 0f, FlightKind.Steep),
            new FreeWorldSpec(new Vector3(2f, -7f, 5f), 1000, 15, false, 1f / 240f, 200, 0.1, 3e5f, FlightKind.Steep),
        };
        foreach (FreeWorldSpec spec in specs)
        {
            (long clear, long compared) = CompareWidths(spec);
            Assert.That(clear, Is.GreaterThan(compared / 2), spec.ToString());
        }
    }

    [Test]
    public void FreePass_TakesTheApexSteepAndRebaseBranches_InTheBranchWorlds()
    {
        // The branch worlds above are only a test of the rare branches if those branches happen in them.
        var apex = new FreeWorldSpec(new Vector3(0f, -9.81f, 0f), 1000, 11, false, 1f / 60f, 120, 0.0, 0f);
        (CartoonWorld world, List<BodyId> bodies) = apex.Build();
        var signs = new Dictionary<BodyId, float>();
        foreach (BodyId b in bodies)
        {
            signs[b] = world.GetDeformation(b).ForwardSign;
        }

        int flips = 0, rebased = 0;
        for (int s = 0; s < apex.Steps; s++)
        {
            world.Step(apex.Dt);
            foreach (BodyId b in bodies)
            {
                float sign = world.GetDeformation(b).ForwardSign;
                flips += sign != signs[b] ? 1 : 0;
                signs[b] = sign;
                // A segment re-based in this step starts at the step end: the pose before it comes from the capture.
                rebased += world.SegmentStart(b) == world.Time ? 1 : 0;
            }
        }

        Assert.That(flips, Is.GreaterThan(50), "apex flips");
        Assert.That(rebased, Is.GreaterThan(50), "re-based segments");

        // The steep world leans its bodies' axes off their velocity near the apex (the steep-path rule at work).
        var steep = new FreeWorldSpec(new Vector3(0f, -9.81f, 0f), 1000, 14, false, 1f / 60f, 120, 0.0, 0f, FlightKind.Steep);
        (CartoonWorld steepWorld, List<BodyId> steepBodies) = steep.Build();
        int leaning = 0;
        for (int s = 0; s < steep.Steps; s++)
        {
            steepWorld.Step(steep.Dt);
            foreach (BodyId b in steepBodies)
            {
                leaning += FreeWorldGen.Leans(steepWorld, b) ? 1 : 0;
            }
        }

        Assert.That(leaning, Is.GreaterThan(1000), "body-steps leaning off the velocity");
    }

    /// <summary>Steps the spec's world at every width side by side; throws at the first bit that differs. Returns (clear body-steps, body-steps).</summary>
    internal static (long Clear, long Compared) CompareWidths(FreeWorldSpec spec)
    {
        CartoonWorld.FreePassWidth[] widths = [CartoonWorld.FreePassWidth.Scalar, CartoonWorld.FreePassWidth.Vector256, CartoonWorld.FreePassWidth.Vector512];
        var worlds = new CartoonWorld[widths.Length];
        var bodies = new List<BodyId>[widths.Length];
        for (int w = 0; w < widths.Length; w++)
        {
            (worlds[w], bodies[w]) = spec.Build();
            worlds[w].FreeWidth = widths[w];
        }

        long clear = 0, compared = 0;
        for (int step = 0; step < spec.Steps; step++)
        {
            clear += worlds[0].CountClear(worlds[0].Time + spec.Dt);
            compared += bodies[0].Count;
            foreach (CartoonWorld world in worlds)
            {
                world.Step(spec.Dt);
            }

            for (int w = 1; w < worlds.Length; w++)
            {
                string? difference = FirstDifference(worlds[0], bodies[0], worlds[w], bodies[w]);
                if (difference is not null)
                {
                    throw new InvalidOperationException($"{widths[w]} differs from scalar after step {step}: {difference}\n{spec}");
                }
            }
        }

        return (clear, compared);
    }
    /// <summary>Steps two worlds one step of <paramref name="dt"/> and asserts they agree: every tenth step pose by pose, every step by state hash.</summary>
    internal static void StepBoth(CartoonWorld x, List<BodyId> a, CartoonWorld y, List<BodyId> b, int step, float dt)
    {
        x.Step(dt);
        y.Step(dt);
        if (step % 10 == 9)
        {
            Assert.That(FirstDifference(x, a, y, b), Is.Null, $"after step {step}");
        }

        Assert.That(x.ComputeStateHash(), Is.EqualTo(y.ComputeStateHash()), $"state hash after step {step}");
    }


    /// <summary>The first state bit in which two worlds with the same bodies differ, or null.</summary>
    internal static string? FirstDifference(CartoonWorld a, List<BodyId> bodiesA, CartoonWorld b, List<BodyId> bodiesB)
    {
        double[] times = [a.PreviousTime, a.TimeAt(0.25f), a.TimeAt(0.5f), a.TimeAt(0.999f), a.Time];
        Span<ulong> x = stackalloc ulong[Fingerprint.Length];
        Span<ulong> y = stackalloc ulong[Fingerprint.Length];
        for (int i = 0; i < bodiesA.Count; i++)
        {
            BodyId body = bodiesA[i];
            foreach (double time in times)
            {
                Fingerprint.Of(a, body, time, x);
                Fingerprint.Of(b, bodiesB[i], time, y);
                for (int k = 0; k < x.Length; k++)
                {
                    if (x[k] != y[k])
                    {
                        return string.Create(CultureInfo.InvariantCulture, $"{body} at t={time}: {Fingerprint.Names[k]} {x[k]:X} vs {y[k]:X}");
                    }
                }
            }
        }

        return null;
    }
}

/// <summary>Every bit of a body's state a step writes and a renderer reads, as integers.</summary>
internal static class Fingerprint
{
    public static readonly string[] Names =
    [
        "centre.x", "centre.y", "centre.z", "velocity", "velocity.z", "stretch/sign", "q.xy", "q.zw", "segment start",
        "pose centre.xy", "pose centre.z/stretch", "pose q.xy", "pose q.zw", "pose mode",
        "captured centre.x", "captured centre.y", "captured centre.z", "captured q.xy", "captured q.zw", "captured stretch/mode",
    ];

    public static int Length => Names.Length;

    public static void Of(CartoonWorld world, BodyId body, double time, Span<ulong> bits)
    {
        var c = world.ExactCenter(body);
        BodyMotion motion = world.GetMotion(body);
        BodyDeformation d = world.GetDeformation(body);
        BodyPose p = world.GetPose(body, time);
        bits[0] = (ulong)BitConverter.DoubleToInt64Bits(c.X);
        bits[1] = (ulong)BitConverter.DoubleToInt64Bits(c.Y);
        bits[2] = (ulong)BitConverter.DoubleToInt64Bits(c.Z);
        bits[3] = Pair(motion.Velocity.X, motion.Velocity.Y);
        bits[4] = Pair(motion.Velocity.Z, 0f);
        bits[5] = Pair(d.Stretch, d.ForwardSign);
        bits[6] = Pair(d.Orientation.X, d.Orientation.Y);
        bits[7] = Pair(d.Orientation.Z, d.Orientation.W);
        bits[8] = (ulong)BitConverter.DoubleToInt64Bits(world.SegmentStart(body));
        bits[9] = Pair(p.Center.X, p.Center.Y);
        bits[10] = Pair(p.Center.Z, p.Stretch);
        bits[11] = Pair(p.Orientation.X, p.Orientation.Y);
        bits[12] = Pair(p.Orientation.Z, p.Orientation.W);
        bits[13] = (ulong)p.Mode;
        CartoonSim.World.PoseSample captured = world.PreviousOf(body);
        bits[14] = (ulong)BitConverter.DoubleToInt64Bits(captured.Center.X);
        bits[15] = (ulong)BitConverter.DoubleToInt64Bits(captured.Center.Y);
        bits[16] = (ulong)BitConverter.DoubleToInt64Bits(captured.Center.Z);
        bits[17] = Pair(captured.Orientation.X, captured.Orientation.Y);
        bits[18] = Pair(captured.Orientation.Z, captured.Orientation.W);
        bits[19] = Pair(captured.Stretch, (float)captured.Mode);
    }

    private static ulong Pair(float a, float b) => ((ulong)(uint)BitConverter.SingleToInt32Bits(a) << 32) | (uint)BitConverter.SingleToInt32Bits(b);
}

/// <summary>The free pass splits into blocks wherever a lane's range starts: one and two workers must agree bit for bit.</summary>
public class FreePassParallelTests
{
    [Test]
    [CancelAfter(240_000)]
    public void FreePass_GivesTheSameBits_OnOneAndTwoWorkers()
    {
        Gen.Select(FreeWorldGen.World(400), Gen.Int[1100, 3000], (spec, bodies) => spec with { Bodies = bodies, Steps = Math.Min(spec.Steps, 12) }).Sample(spec =>
        {
            (CartoonWorld one, List<BodyId> bodiesOne) = spec.Build(workers: 1);
            (CartoonWorld two, List<BodyId> bodiesTwo) = spec.Build(workers: 2);
            for (int step = 0; step < spec.Steps; step++)
            {
                one.Step(spec.Dt);
                two.Step(spec.Dt);
                if (two.LastLaneCount != 2)
                {
                    throw new InvalidOperationException($"the step ran on {two.LastLaneCount} lane(s)\n{spec}");
                }

                string? difference = FreePassTests.FirstDifference(one, bodiesOne, two, bodiesTwo);
                if (difference is not null)
                {
                    throw new InvalidOperationException($"two workers differ from one after step {step}: {difference}\n{spec}");
                }
            }
        }, iter: 25, print: spec => spec.ToString());
    }

    [Test]
    public void FreePass_AllocatesNothing_OnTwoWorkers()
    {
        var spec = new FreeWorldSpec(new Vector3(0f, -9.81f, 0f), 4000, 5, false, 1f / 60f, 0, 0.05, 0f);
        (CartoonWorld world, _) = spec.Build(workers: 2);
        for (int k = 0; k < 120; k++)
        {
            world.Step(1f / 60f);
        }

        long mainBefore = GC.GetAllocatedBytesForCurrentThread();
        long workersBefore = world.WorkerAllocatedBytes;
        for (int k = 0; k < 300; k++)
        {
            world.Step(1f / 60f);
        }

        // Measured before any assertion (the assertions allocate on this thread).
        long allocated = (GC.GetAllocatedBytesForCurrentThread() - mainBefore) + (world.WorkerAllocatedBytes - workersBefore);
        Assert.That(world.LastLaneCount, Is.EqualTo(2), "the steps really ran on two threads");
        Assert.That(world.CountClear(world.Time + 1f / 60f), Is.GreaterThan(world.BodyCount / 2), "most bodies take the free pass");
        Assert.That(allocated, Is.EqualTo(0));
    }
}
