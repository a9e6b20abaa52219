using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 20: a body that runs out of its event budget is never forced to rest deformed (or in mid-air).</summary>
public class ForcedRestTests
{
    [TestCase(1, 0.1f)]
    [TestCase(1, 0.5f)]
    [TestCase(2, 0.5f)]
    public void BodyOutOfEventBudget_IsNeverLeftDeformedAtRest(int budget, float dt)
    {
        // A fast ball between walls with a budget of one or two events per step, in long steps: it runs out in nearly
        // every step, usually in free flight between two wall hits.
        var scene = new Scene(new WorldDef { MaxEventsPerBodyPerStep = budget });
        scene.Add(ColliderDef.Floor());
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-1f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(1f, 0f, 0f)));
        BodyId ball = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(0.25f), Position = new Vector3(0f, 3f, 0f), Velocity = new Vector3(40f, 0f, 0f), Style = CartoonStyle.Figure1.WithRestitution(0.9f) });
        int rests = 0;
        double minGap = double.PositiveInfinity;
        for (int k = 0; k < (int)(20f / dt); k++)
        {
            scene.World.Step(dt);
            foreach (CartoonEvent e in scene.World.Events)
            {
                if (e.Kind == CartoonEventKind.CameToRest)
                {
                    rests++;
                    Assert.That(e.Collider.IsNull, Is.False, $"rest at {e.Time:F4} without a supporting collider");
                    Assert.That(e.Normal.Y, Is.GreaterThan(0.5f), "rest on a supporting (floor) surface");
                }
            }

            BodyPose pose = scene.World.GetPose(ball);
            if (pose.Mode == BodyMode.Rest)
            {
                Assert.That(pose.Stretch, Is.EqualTo(1f), $"deformed at rest at t {scene.World.Time:F3}");
                Assert.That(pose.Center.Y, Is.EqualTo(0.25f).Within(1e-3f), "at rest off the floor");
            }

            minGap = Math.Min(minGap, scene.MinGap(ball));
        }

        TestContext.Out.WriteLine($"budget {budget}, dt {dt}: {rests} rests, final {scene.World.GetPose(ball).Center} {scene.World.GetMode(ball)}, min gap {minGap:E3}");
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-1e-4));
    }
}
