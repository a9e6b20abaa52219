using System;
using System.Numerics;
using System.Threading;
using System.Threading.Tasks;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 16: every per-body loop inside Step is bounded.</summary>
public class BoundedStepTests
{
    // NUnit's Timeout cannot abort a thread on .NET: the steps run on a task the test waits for (at most 20 s), and
    // CancelAfter bounds the test itself.
    [Test]
    [CancelAfter(30_000)]
    public void Step_Returns_WhenSlowKinematicColliderPushesRestingRigidBody(CancellationToken cancel)
    {
        // A rigid (s_min = 1) ball at rest on the floor, pushed by a kinematic wall moving at 0.1 m/s (under its 0.5 m/s
        // rest speed): each step must return, with a bounded number of events, and the wall must not enter the ball.
        var scene = new Scene();
        scene.Add(ColliderDef.Floor());
        var wallDef = ColliderDef.Box(new Vector3(-1.0f, 1f, 0f), new Vector3(0.5f, 1f, 1f));
        wallDef.IsKinematic = true;
        ColliderId wall = scene.Add(wallDef);
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0f, 0.5f, 0f), Style = CartoonStyle.Rigid });
        for (int k = 0; k < 120 && scene.World.GetMode(ball) != BodyMode.Rest; k++)
        {
            scene.World.Step(1f / 60f);
        }

        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest), "setup");
        int mostEvents = 0, done = 0;
        double minWall = double.PositiveInfinity;
        var run = Task.Run(() =>
        {
            for (int k = 1; k <= 300; k++)
            {
                scene.World.MoveKinematic(wall, new Vector3(-1.0f + 0.1f * k / 60f, 1f, 0f));
                scene.World.Step(1f / 60f);
                mostEvents = Math.Max(mostEvents, scene.World.Events.Length);
                minWall = Math.Min(minWall, scene.Gap(ball, 1));
                done = k;
            }
        });
        bool returned = run.Wait(TimeSpan.FromSeconds(20), cancel);
        Assert.That(returned, Is.True, $"Step did not return: {done} of 300 steps done in 20 s");

        TestContext.Out.WriteLine($"most events in one step {mostEvents}; min wall gap {minWall:E3} m; ball {scene.World.GetPose(ball).Center} {scene.World.GetMode(ball)}");
        Assert.That(mostEvents, Is.LessThanOrEqualTo(64 * 8), "bounded events per step");
        Assert.That(minWall, Is.GreaterThanOrEqualTo(-1e-4));
        Assert.That(scene.World.GetPose(ball).Center.X, Is.GreaterThan(0.4f), "the wall pushed the ball");
    }
}
