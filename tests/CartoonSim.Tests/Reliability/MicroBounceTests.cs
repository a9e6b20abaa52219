using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 5: every bouncing body settles in finite time, unless it opts into never resting.</summary>
public class MicroBounceTests
{
    private static (Scene Scene, BodyId Ball) Drop(CartoonStyle style)
    {
        var scene = new Scene();
        scene.Add(ColliderDef.Floor());
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0f, 1.5f, 0f), Style = style });
        return (scene, ball);
    }

    [Test]
    public void BallWithRestSpeedZero_ComesToRestUndeformed_WithinTenSeconds()
    {
        (Scene scene, BodyId ball) = Drop(CartoonStyle.Figure1.WithRestSpeed(0f));
        double restAt = double.NaN;
        float slowestTakeOff = float.PositiveInfinity;
        for (int k = 0; k < 600 && double.IsNaN(restAt); k++)
        {
            scene.World.Step(1f / 60f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                if (e.Kind == CartoonEventKind.CameToRest)
                {
                    restAt = e.Time;
                }

                if (e.Kind == CartoonEventKind.TakeOff)
                {
                    slowestTakeOff = MathF.Min(slowestTakeOff, e.Speed);
                }
            }
        }

        TestContext.Out.WriteLine($"came to rest at {restAt} s; slowest take-off {slowestTakeOff} m/s; mode {scene.World.GetMode(ball)}");
        Assert.That(restAt, Is.LessThan(10.0), "settles in finite time");

        // Once at rest it stays there, round (s = 1), with no further impacts or squashes for 5 s.
        int events = 0;
        for (int k = 0; k < 300; k++)
        {
            scene.World.Step(1f / 60f);
            events += scene.World.Events.Length;
            Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest));
            Assert.That(scene.World.GetPose(ball).Stretch, Is.EqualTo(1f));
        }

        Assert.That(events, Is.Zero);
        Assert.That(scene.World.GetPose(ball).Center.Y, Is.EqualTo(0.5f).Within(1e-4f));
    }

    [Test]
    public void Settling_EndsOnlyBouncesTooLowToSee_WhenRestSpeedIsZero()
    {
        // Every bounce the default rule keeps rises at least max(1 mm, 1% of the 1 m extent) = 1 cm: v >= sqrt(2 g 0.01).
        // The energy correction takes off the centre's rise during the collision, so allow 10% below it.
        (Scene scene, BodyId ball) = Drop(CartoonStyle.Figure1.WithRestSpeed(0f));
        float slowest = float.PositiveInfinity;
        for (int k = 0; k < 600; k++)
        {
            scene.World.Step(1f / 60f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                if (e.Kind == CartoonEventKind.TakeOff)
                {
                    slowest = MathF.Min(slowest, e.Speed);
                }
            }
        }

        float visible = MathF.Sqrt(2f * 9.81f * 0.01f);
        TestContext.Out.WriteLine($"slowest take-off {slowest} m/s, visible-bounce speed {visible} m/s");
        Assert.That(slowest, Is.GreaterThanOrEqualTo(0.9f * visible));
    }

    [Test]
    public void NeverRestStyle_KeepsBouncing_BelowTheVisibleHeight()
    {
        // The explicit opt-in: bounces continue below the visibility rule, and only the 1 mm/s numerical floor ends them.
        // A bounce under the visible-bounce speed squashes only as deep as its approach and is as short (docs/model.md,
        // "Decision (the depth of a slow contact)"), so the halving bounces run down to the floor within the 10 s: the
        // ball may rest only once its last take-off was too slow to bounce again at r = 0.5 (2 mm/s, with the energy
        // correction's margin).
        (Scene scene, BodyId ball) = Drop(CartoonStyle.Figure1.WithRestSpeed(0f).WithNeverRest(true));
        float slowest = float.PositiveInfinity;
        float lastTakeOff = float.PositiveInfinity;
        int impacts = 0;
        int belowVisible = 0;
        float visible = MathF.Sqrt(2f * 9.81f * 0.01f);
        for (int k = 0; k < 600; k++)
        {
            scene.World.Step(1f / 60f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                impacts += e.Kind == CartoonEventKind.Impact ? 1 : 0;
                if (e.Kind == CartoonEventKind.TakeOff)
                {
                    slowest = MathF.Min(slowest, e.Speed);
                    lastTakeOff = e.Speed;
                    belowVisible += e.Speed < visible ? 1 : 0;
                }
            }

            if (scene.World.GetMode(ball) is BodyMode.Rest or BodyMode.Slide)
            {
                Assert.That(lastTakeOff, Is.LessThan(2.5e-3f), $"step {k}: settled after a take-off that would bounce again");
            }
        }

        TestContext.Out.WriteLine($"never-rest: impacts {impacts}, slowest take-off {slowest} m/s, {belowVisible} below the visible speed, mode {scene.World.GetMode(ball)}");
        // The default rule settles instead of taking off below sqrt(2 g 1 cm) = 0.443 m/s; never-rest keeps bouncing
        // below it: from there to the 2 mm/s floor the take-off speed halves at least 7 times (0.443 / 2^7 = 3.5 mm/s).
        Assert.That(slowest, Is.LessThan(visible), "bounces below the visible height");
        Assert.That(belowVisible, Is.GreaterThanOrEqualTo(7));
    }
}
