using System;
using System.Linq;
using System.Numerics;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Properties;

/// <summary>
/// The pose-continuity invariant of the random worlds (<see cref="Invariant.PoseContinuity"/>): its bound worked out by
/// hand, and a run where a body is moved with no call in the plan, which it must report.
/// </summary>
public class PoseContinuityTests
{
    // r 0.5, s_max 1.2, s_min 0.5: the squash widens a volume body by 1 / sqrt(0.5) = 1.41421, a planar one by 2.
    private static readonly CartoonStyle Style = new(0.5f, 1.2f, 0.5f, 0.1f, 1.0f, 0.5f);

    [Test]
    public void PoseJumpBound_AddsMotionGravityAndReaches_WhenWorkedOutByHand()
    {
        Assert.Multiple(() =>
        {
            // (max(1, 2) + 0.5) x 0.1 + 10 x 0.1^2 + 2.5 x 0.4 + 0.05 = 0.25 + 0.1 + 1 + 0.05.
            Assert.That(WorldRun.PoseJumpBound(1f, 2f, 0.5f, 10f, 0.1f, 0.4f), Is.EqualTo(1.4f).Within(1e-6f));
            // 0.25 x max(1.2, 1 / sqrt(0.5)) and 0.25 x max(1.2, 1 / 0.5).
            Assert.That(WorldRun.DeformedReach(ShapeDef.Sphere(0.25f), Style, DeformationMode.Volume), Is.EqualTo(0.3535534f).Within(1e-6f));
            Assert.That(WorldRun.DeformedReach(ShapeDef.Sphere(0.25f), Style, DeformationMode.Planar), Is.EqualTo(0.5f).Within(1e-6f));
        });
    }

    // A 0.25 m sphere dropped from 5 m over a floor, 30 steps of 1/60 s (it falls 1.2 m, touching nothing). After step 10
    // (speed 9.81 x 11 / 60 = 1.80 m/s) the bound is 1.80 / 60 + 9.81 / 3600 + 2.5 x 0.35355 + 0.05 = 0.9664 m.
    [TestCase(2f, true)]
    [TestCase(0.8f, false)]
    public void PoseContinuity_ReportsTheBody_WhenItsCentreJumpsWithNoCall(float jump, bool reported)
    {
        var spec = new WorldSpec(
            DeformationMode.Volume,
            new Vector3(0f, -9.81f, 0f),
            Vector3.Zero,
            [new ColliderSpec(ColliderSpecKind.HalfSpace, Vector3.Zero, Quaternion.Identity, Vector3.UnitY, Vector3.Zero, null, false, Vector3.Zero, Vector3.Zero, false)],
            [new BodySpec(ShapeDef.Sphere(0.25f), new Vector3(0f, 5f, 0f), Vector3.Zero, Quaternion.Identity, Style)],
            Enumerable.Repeat(1f / 60f, 30).ToArray(),
            [],
            new Vector3(-10f),
            new Vector3(10f),
            false);

        // The jump comes from outside the plan (no call in the spec), as a teleport inside a step would look.
        RunReport report = WorldRun.Run(spec, afterStep: (w, step, bodies) =>
        {
            if (step == 10)
            {
                w.SetPosition(bodies[0], w.GetMotion(bodies[0]).Center + new Vector3(jump, 0f, 0f));
            }
        });

        Assert.Multiple(() =>
        {
            // One check a step but the first.
            Assert.That(report.Checks[(int)Invariant.PoseContinuity], Is.EqualTo(29));
            Assert.That(report.Violations, reported ? Has.Count.EqualTo(1).And.One.StartsWith("PoseContinuity:").And.One.Contains("allowed 0.966") : Is.Empty);
        });
    }
}
