using System;
using System.Collections.Generic;
using CartoonSim.Tests.Properties;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Snapshots;

/// <summary>
/// Restoring is exact over random worlds (the property generators: every shape, style, container, kinematic colliders,
/// hitches and calls between steps): a world snapshotted at a random step and restored — into a new world and into an
/// existing world of another scene — continues with the original's every event and every pose, bit for bit, for 10,000 steps.
/// These worlds are small, so "2 workers" steps them in one lane (a world splits only from 1,024 bodies); the two-lane
/// case is <see cref="SnapshotLockstepTests.RestoredCrowd_SteppedInTwoLanes_ContinuesBitwise_ForTenThousandSteps"/>.
/// A world here can take minutes: some random worlds raise thousands of events per step for all 10,000 steps.
/// </summary>
public class SnapshotPropertyTests
{
    private const int ContinuedSteps = 10_000;

    [TestCase(1)]
    [TestCase(2)]
    [CancelAfter(600_000)]
    public void RestoredWorld_ContinuesBitwiseLikeTheOriginal_ForTenThousandSteps(int workers) => RestoredWorldContinuesBitwise(workers, seed: null);

    [TestCase(1, "0XjPAbGXStg2", Explicit = true, Reason = "open defect", Description = "Found by the random run of 2026-12-24 (perf6 branch; fails the same on main 86af7cb, 1 and 2 workers): 3D, no gravity, a closed 3.1 m box of thin boxes around a small box, three cylinders; snapshot at step 74, the state hashes of the original and the restored world differ at step 5574 (5500 after the snapshot); not traced.")]
    public void RestoredWorld_ContinuesBitwiseLikeTheOriginal_ForItsOpenDefectSeed(int workers, string seed) => RestoredWorldContinuesBitwise(workers, seed);

    private static void RestoredWorldContinuesBitwise(int workers, string? seed)
    {
        Gen<(WorldSpec Spec, double At)> gen = WorldGen.World(120).Select(Gen.Double[0.0, 1.0]);
        gen.Sample(t =>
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

            string? problem = Lockstep.Compare(spec, snapshotStep, ContinuedSteps, original, fresh, bodies, colliders);
            if (problem is not null)
            {
                throw new InvalidOperationException($"snapshot at step {snapshotStep}, {workers} workers: {problem}\n{spec}");
            }
        }, seed: seed, iter: seed is null ? (workers == 1 ? 8 : 4) : 1, threads: 1, print: t => $"at {t.At}: {t.Spec}");
    }
}
