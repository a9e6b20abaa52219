using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 6: bodies rest only on a surface that supports them against gravity, never on a wall.</summary>
public class WallRestTests
{
    [TestCase(0.05f)]
    [TestCase(0.3f)]
    public void SlowBall_FallsOffWall_WhenItTouchesItInMidAir(float approach)
    {
        // A ball 5 m up drifts slowly (under the 0.5 m/s rest speed) into a vertical wall: it must fall, not hang there.
        var scene = new Scene();
        scene.Add(ColliderDef.Floor());
        ColliderId wall = scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-0.52f, 0f, 0f)));
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0f, 5f, 0f), Velocity = new Vector3(-approach, 0f, 0f) });
        bool touchedWall = false;
        for (int k = 0; k < 60 * 30; k++)
        {
            scene.World.Step(1f / 60f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                touchedWall |= e.Collider == wall && e.Kind == CartoonEventKind.Impact;
                Assert.That(e.Kind == CartoonEventKind.CameToRest && e.Collider == wall, Is.False, $"came to rest on the wall at y {e.Point.Y}");
            }

            BodyPose pose = scene.World.GetPose(ball);
            if (pose.Mode == BodyMode.Rest)
            {
                Assert.That(pose.Center.Y, Is.EqualTo(0.5f).Within(1e-3f), $"at rest in mid-air at t {scene.World.Time:F3}");
            }
        }

        TestContext.Out.WriteLine($"approach {approach}: final {scene.World.GetPose(ball).Center} mode {scene.World.GetMode(ball)}");
        Assert.That(touchedWall, Is.True);
        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest), "the ball ends at rest on the floor within 30 s");
        Assert.That(scene.World.GetPose(ball).Center.Y, Is.EqualTo(0.5f).Within(1e-4f));
    }

    [Test]
    public void BallsInBox_RestOnlyOnTheFloor_After20Seconds()
    {
        // The ball-in-box benchmark: 30 balls thrown about a closed 4 m box, for 20 s.
        var scene = new Scene();
        scene.AddClosedBox(new Vector3(2f, 2f, 2f));
        var rng = new Random(11);
        var balls = new BodyId[30];
        for (int k = 0; k < balls.Length; k++)
        {
            var p = new Vector3((float)rng.NextDouble() * 2.4f - 1.2f, (float)rng.NextDouble() * 2.4f - 1.2f, (float)rng.NextDouble() * 2.4f - 1.2f);
            var v = new Vector3((float)rng.NextDouble() * 16f - 8f, (float)rng.NextDouble() * 16f - 8f, (float)rng.NextDouble() * 16f - 8f);
            balls[k] = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(0.3f), Position = p, Velocity = v });
        }

        int hanging = 0;
        float worst = 0f;
        for (int k = 0; k < 60 * 20; k++)
        {
            scene.World.Step(1f / 60f);
            foreach (BodyId b in balls)
            {
                BodyPose pose = scene.World.GetPose(b);
                if (pose.Mode == BodyMode.Rest && pose.Center.Y > -2f + 0.3f + 1e-3f)
                {
                    hanging++;
                    worst = MathF.Max(worst, pose.Center.Y + 1.7f);
                }
            }
        }

        TestContext.Out.WriteLine($"ball-steps at rest above the floor: {hanging} (highest {worst:F3} m above the resting height)");
        Assert.That(hanging, Is.Zero);
    }
}
