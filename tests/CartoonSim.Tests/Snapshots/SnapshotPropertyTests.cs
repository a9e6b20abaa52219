using System;
using System.Collections.Generic;
using CartoonSim.Tests.Properties;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Snapshots;

/// <summary>
/// Restoring is exact over random worlds (the property generators: every shape, style, container, kinematic colliders,
/// hitches and calls between steps): a world snapshotted at a random step and restored — into a new world and into an
/// existing world of another scene — continues with the original's every event, every pose and its state hash, bit for
/// bit, for 10,000 steps (the hash every step: a field the snapshot carries lossily may part the hashes for a few steps
/// only). The worlds are fixed seeds (<see cref="PropertySeeds"/>: the same every CI run; <c>CARTOONSIM_EXPLORE=1</c>
/// draws fresh ones), and worlds that once failed are replayed from their seeds.
/// These worlds are small, so "2 workers" steps them in one lane (a world splits only from 1,024 bodies); the two-lane
/// case is <see cref="SnapshotLockstepTests.RestoredCrowd_SteppedInTwoLanes_ContinuesBitwise_ForTenThousandSteps"/>.
/// A world here can take minutes: some random worlds raise thousands of events per step for all 10,000 steps.
/// </summary>
public class SnapshotPropertyTests
{
    private const int ContinuedSteps = 10_000;

    /// <summary>A random world and where in its run the snapshot is taken (a fraction of its steps).</summary>
    private static readonly Gen<(WorldSpec Spec, double At)> Worlds = WorldGen.World(120).Select(Gen.Double[0.0, 1.0]);

    [TestCase(1)]
    [TestCase(2)]
    [CancelAfter(600_000)]
    public void RestoredWorld_ContinuesBitwiseLikeTheOriginal_ForTenThousandSteps(int workers) =>
        PropertySeeds.Sample(Worlds, t => RestoredWorldContinuesBitwise(t, workers), workers == 1 ? 8 : 4, Print);

    [TestCase(1, "0XjPAbGXStg2", Description = "Found by a random run of 2026-12-24 (3D, no gravity, a closed 3.1 m box of thin boxes around a small box, three cylinders; snapshot at step 74): the state hashes of the original and the restored world differed from step 81 on and off, first seen at step 5574, while every pose and event agreed. A body's pending-contact queue kept served entries past its count, and the snapshot stores the queue only while contacts are queued: the restored world had zeros there. Served and cleared entries are now zeroed (PendingContactsTests).")]
    [TestCase(2, "0XjPAbGXStg2", Description = "As above, with 2 workers.")]
    public void RestoredWorld_ContinuesBitwiseLikeTheOriginal_ForItsRegressionSeed(int workers, string seed) =>
        Worlds.Sample(t => RestoredWorldContinuesBitwise(t, workers), seed: seed, iter: 1, threads: 1, print: Print);

    private static string Print((WorldSpec Spec, double At) t) => $"at {t.At}: {t.Spec}";

    private static void RestoredWorldContinuesBitwise((WorldSpec Spec, double At) t, int workers)
    {
        (WorldSpec spec, double at) = t;
        var bodies = new List<BodyId>();
        var colliders = new List<ColliderId>();
        CartoonWorld original = Lockstep.Build(spec, workers, bodies, colliders);
        int snapshotStep = (int)(at * spec.Steps.Length);
        for (int step = 0; step < snapshotStep; step++)
        {
            Lockstep.ApplyActions(spec, step, bodies, colliders, original);
            original.Step(spec.Steps[step]);
        }

        byte[] snapshot = new byte[original.GetSnapshotSize()];
        original.WriteSnapshot(snapshot);

        // Into a fresh world, and into a world that holds another scene (more bodies, other colliders).
        CartoonWorld fresh = CartoonWorld.FromSnapshot(snapshot, workers);
        var otherBodies = new List<BodyId>();
        CartoonWorld reused = Lockstep.Build(spec with { Bodies = [.. spec.Bodies, .. spec.Bodies] }, workers, otherBodies, new List<ColliderId>());
        reused.Step(0.1f);
        reused.Restore(snapshot);
        if (reused.ComputeStateHash() != original.ComputeStateHash())
        {
            throw new InvalidOperationException($"restored into an existing world, the state hash differs (snapshot at step {snapshotStep})\n{spec}");
        }

        string? problem = Lockstep.Compare(spec, snapshotStep, ContinuedSteps, original, fresh, bodies, colliders, hashEvery: 1);
        if (problem is not null)
        {
            throw new InvalidOperationException($"snapshot at step {snapshotStep}, {workers} workers: {problem}\n{spec}");
        }
    }
}
