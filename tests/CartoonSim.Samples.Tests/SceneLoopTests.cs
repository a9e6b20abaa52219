using System;
using System.Numerics;
using CartoonSim.Demo.Headless;
using CartoonSim.Demo.Interactive;
using CartoonSim.Scenes;
using NUnit.Framework;

namespace CartoonSim.Samples.Tests;

public sealed class SceneLoopTests
{
    private const float Dt = 1f / 60f;

    [Test]
    public void Observe_RestartsHoldSecondsAfterTheBallRests_WhenFigure1Settles()
    {
        SceneInstance figure1 = SceneLibrary.Figure1().CreateWorld();
        var loop = new SceneLoop(holdSeconds: 1.5, maxSeconds: 60);
        double? restEvent = null, restart = null;
        for (int i = 0; i < 60 * 60 && restart is null; i++)
        {
            figure1.World.Step(Dt);
            foreach (CartoonEvent e in figure1.World.Events)
            {
                restEvent ??= e.Kind == CartoonEventKind.CameToRest ? figure1.World.Time : null;
            }

            if (loop.Observe([figure1.World], Dt))
            {
                restart = figure1.World.Time;
            }
        }

        TestContext.Out.WriteLine($"rest event at {restEvent:F3} s, restart at {restart:F3} s");
        Assert.That(restEvent, Is.Not.Null.And.LessThan(20), "Figure 1 comes to rest");
        Assert.That(restart, Is.EqualTo(restEvent!.Value + 1.5).Within(Dt + 1e-6), "1.5 s after the step that brought it to rest");
    }

    [Test]
    public void Observe_RestartsAtMaxSeconds_WhenTheBallNeverRests()
    {
        // Restitution 1 and no rest speed: the ball bounces for ever.
        SceneDef bouncing = FigureRecipes.Drop(CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f), 10f, SceneLibrary.EarthGravity);
        SceneInstance scene = bouncing.CreateWorld();
        var loop = new SceneLoop(holdSeconds: 1.5, maxSeconds: 12);
        double? restart = null;
        for (int i = 0; i < 60 * 20 && restart is null; i++)
        {
            scene.World.Step(Dt);
            restart = loop.Observe([scene.World], Dt) ? scene.World.Time : null;
        }

        Assert.That(restart, Is.EqualTo(12.0).Within(Dt + 1e-6));
        Assert.That(loop.RestedFor, Is.Zero, "it never rested");
    }

    [Test]
    public void Observe_WaitsAgain_WhenABodyWakesBeforeTheHoldEnds()
    {
        SceneInstance figure1 = SceneLibrary.Figure1().CreateWorld();
        var loop = new SceneLoop(holdSeconds: 1.0, maxSeconds: 60);
        BodyId ball = figure1.Bodies[0];
        while (figure1.World.GetMode(ball) != BodyMode.Rest)
        {
            figure1.World.Step(Dt);
            Assert.That(loop.Observe([figure1.World], Dt), Is.False);
        }

        for (int i = 0; i < 30; i++)
        {
            figure1.World.Step(Dt);
            Assert.That(loop.Observe([figure1.World], Dt), Is.False, "half the hold");
        }

        figure1.World.SetVelocity(ball, new Vector3(0, 3, 0)); // kicked: flying again
        figure1.World.Step(Dt);
        Assert.That(loop.Observe([figure1.World], Dt), Is.False);
        Assert.That(loop.RestedFor, Is.Zero, "the count starts again");
    }

    [TestCase(-1.0, 30.0, "holdSeconds")]
    [TestCase(double.NaN, 30.0, "holdSeconds")]
    [TestCase(1.0, 0.0, "maxSeconds")]
    [TestCase(1.0, double.PositiveInfinity, "maxSeconds")]
    public void Constructor_RejectsBadDurations(double hold, double max, string parameter) =>
        Assert.That(() => new SceneLoop(hold, max), Throws.TypeOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo(parameter));
}
