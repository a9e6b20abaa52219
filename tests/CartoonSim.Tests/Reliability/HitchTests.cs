using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 9: a long step gives the motion that many short steps give; a body is never frozen by a hitch.</summary>
public class HitchTests
{
    private static (Scene Scene, BodyId Ball) Shaft()
    {
        // A 0.25 m ball at 300 m/s between walls 2 m apart, 50 m above the floor: ~100 wall hits in the first second,
        // more than the default budget of 64 events per step (gravity is off during the collisions).
        var scene = new Scene();
        scene.Add(ColliderDef.Floor());
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-1f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(1f, 0f, 0f)));
        BodyId ball = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Sphere(0.25f),
            Position = new Vector3(0f, 50f, 0f),
            Velocity = new Vector3(300f, 0f, 0f),
            Style = CartoonStyle.Figure1.WithRestitution(1f),
        });
        return (scene, ball);
    }

    [Test]
    public void OneSecondStep_MatchesSixtyShortSteps_BetweenTwoWalls()
    {
        (Scene longScene, BodyId longBall) = Shaft();
        (Scene shortScene, BodyId shortBall) = Shaft();
        longScene.World.Step(1f);
        int impacts = longScene.Count(longBall, CartoonEventKind.Impact);
        for (int k = 0; k < 60; k++)
        {
            shortScene.World.Step(1f / 60f);
        }

        Vector3 a = longScene.World.GetPose(longBall).Center;
        Vector3 b = shortScene.World.GetPose(shortBall).Center;
        TestContext.Out.WriteLine($"one 1 s step: {impacts} impacts, centre {a}, mode {longScene.World.GetMode(longBall)}; 60 steps: centre {b}; distance {(a - b).Length():E3} m");
        Assert.That((a - b).Length(), Is.LessThanOrEqualTo(1e-3f));
        Assert.That(impacts, Is.GreaterThan(64), "more impacts than the per-step budget of a 1/60 s step");
    }

    [Test]
    public void LongStep_NeverPutsBallToRestInMidAir_BetweenTwoWalls()
    {
        // After the 1 s hitch the ball goes on exactly as it would have after 60 short steps, and keeps falling.
        (Scene scene, BodyId ball) = Shaft();
        (Scene reference, BodyId referenceBall) = Shaft();
        scene.World.Step(1f);
        for (int k = 0; k < 60; k++)
        {
            reference.World.Step(1f / 60f);
        }

        float y1 = scene.World.GetPose(ball).Center.Y;
        float worst = 0f;
        for (int k = 0; k < 60; k++)
        {
            Assert.That(scene.World.GetMode(ball), Is.Not.EqualTo(BodyMode.Rest), $"at rest in mid-air at y {scene.World.GetPose(ball).Center.Y}");
            scene.World.Step(1f / 60f);
            reference.World.Step(1f / 60f);
            worst = MathF.Max(worst, (scene.World.GetPose(ball).Center - reference.World.GetPose(referenceBall).Center).Length());
        }

        float y2 = scene.World.GetPose(ball).Center.Y;
        TestContext.Out.WriteLine($"y after the 1 s step {y1}, 1 s later {y2}; largest distance from the short-step run {worst:E3} m");
        Assert.That(worst, Is.LessThanOrEqualTo(1e-3f));
        Assert.That(y1 - y2, Is.GreaterThan(1f), "still falling");
    }
}
