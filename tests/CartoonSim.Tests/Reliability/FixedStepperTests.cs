using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 11: a kinematic target set before every sub-step moves the collider at its real speed.</summary>
public class FixedStepperTests
{
    [Test]
    public void BeforeStep_CallsEverySubscriber_BeforeEachSubStep()
    {
        var world = new CartoonWorld();
        var stepper = new FixedStepper(world, 1f / 120f);
        int first = 0, second = 0;
        long stepsSeenByFirst = -1;
        stepper.BeforeStep += w => { first++; stepsSeenByFirst = w.StepCount; };
        stepper.BeforeStep += _ => second++;
        int steps = stepper.Advance(1.0 / 60.0);
        Assert.That(steps, Is.EqualTo(2));
        Assert.That(first, Is.EqualTo(2));
        Assert.That(second, Is.EqualTo(2));
        Assert.That(stepsSeenByFirst, Is.EqualTo(1), "raised before the second step, after the first");
    }

    [Test]
    public void KinematicTargetPerSubStep_MovesColliderAtItsRealSpeed_InBothSubSteps()
    {
        // The game moves a paddle at 3 m/s; a 1/60 s frame is stepped in two 1/120 s sub-steps, each given its target.
        var world = new CartoonWorld();
        var def = ColliderDef.Box(Vector3.Zero, new Vector3(1f, 0.1f, 1f));
        def.IsKinematic = true;
        ColliderId paddle = world.AddCollider(def);
        var stepper = new FixedStepper(world, 1f / 120f);
        stepper.BeforeStep += w => w.MoveKinematic(paddle, new Vector3(3f * (float)(w.Time + stepper.StepSeconds), 0f, 0f));
        var speeds = new System.Collections.Generic.List<float>();
        var positions = new System.Collections.Generic.List<float>();
        stepper.Stepped += w =>
        {
            speeds.Add(w.GetColliderVelocity(paddle).X);
            positions.Add(w.GetColliderPosition(paddle).X);
        };
        for (int frame = 0; frame < 3; frame++)
        {
            stepper.Advance(1.0 / 60.0);
        }

        TestContext.Out.WriteLine($"sub-step speeds {string.Join(", ", speeds)}; positions {string.Join(", ", positions)}");
        Assert.That(speeds, Has.Count.EqualTo(6));
        Assert.That(speeds, Has.All.EqualTo(3f).Within(1e-3f));
        for (int k = 0; k < positions.Count; k++)
        {
            Assert.That(positions[k], Is.EqualTo(3f * (k + 1) / 120f).Within(1e-5f));
        }
    }
}
