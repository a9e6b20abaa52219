using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 17: SetStyle never produces NaN, and a new free shape is pushed out of what it touches.</summary>
public class SetStyleTests
{
    [Test]
    public void SetStyle_KeepsStateFinite_WhenPendingContactTakesOverWithLowerMaxStretch()
    {
        // A stretchy ball (s_max 3) thrown into a floor-wall corner queues the wall while squashing on the floor; its style
        // then drops to s_max 1, s_min 0.1 mid-collision (s_in above the new s_max), before the pending contact takes over.
        var scene = new Scene();
        scene.Add(ColliderDef.Floor());
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(0.75f, 0f, 0f)));
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0f, 1.2f, 0f), Velocity = new Vector3(2f, -12f, 0f), Style = CartoonStyle.Figure1.WithLimits(3f, 0.3f) });
        bool changed = false;
        double minGap = double.PositiveInfinity;
        for (int k = 0; k < 600; k++)
        {
            scene.World.Step(1f / 120f);
            if (!changed && scene.World.GetPendingContactCount(ball) > 0)
            {
                scene.World.SetStyle(ball, CartoonStyle.Figure1.WithLimits(1f, 0.1f));
                changed = true;
            }

            BodyPose pose = scene.World.GetPose(ball);
            Assert.That(float.IsFinite(pose.Center.X) && float.IsFinite(pose.Center.Y) && float.IsFinite(pose.Center.Z), Is.True, $"step {k}: centre {pose.Center}");
            Assert.That(pose.Stretch, Is.GreaterThan(0f).And.LessThanOrEqualTo(3.001f), $"step {k}");
            minGap = Math.Min(minGap, scene.MinGap(ball));
        }

        TestContext.Out.WriteLine($"style changed with a pending contact: {changed}; min gap {minGap:E3} m; final {scene.World.GetPose(ball).Center} {scene.World.GetMode(ball)}");
        Assert.That(changed, Is.True, "setup: a pending contact was queued");
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-1e-4));
    }

    [Test]
    public void SetStyle_PushesFreeBodyOut_WhenItsNewShapeReachesTheFloor()
    {
        // No gravity: a ball flies along x at 10 m/s just above the floor, stretched along x (so thinner in y). A rigid
        // style makes it round at once: 0.5 m tall, deeper than its thin free pose was above the floor.
        var scene = new Scene(new WorldDef { Gravity = Vector3.Zero });
        scene.Add(ColliderDef.Floor());
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0f, 0.45f, 0f), Velocity = new Vector3(10f, 0f, 0f) });
        Assert.That(scene.MinGap(ball), Is.GreaterThan(0.0), "setup: the stretched ball clears the floor");
        scene.World.SetStyle(ball, CartoonStyle.Rigid);
        scene.World.Step(1f / 60f);
        double gap = scene.MinGap(ball);
        TestContext.Out.WriteLine($"gap after the style change and one step {gap:E3} m; centre {scene.World.GetPose(ball).Center}");
        Assert.That(gap, Is.GreaterThanOrEqualTo(-1e-4));
    }
}
