using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 2: the rigid preset (s_min = 1) must not teleport through its zero-squash collision.</summary>
public class RigidStyleTests
{
    private static readonly Quaternion Tilt = Quaternion.Normalize(Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 0.5f) * Quaternion.CreateFromAxisAngle(Vector3.UnitX, 0.3f));

    private static (Scene Scene, BodyId Box) Drop(float height)
    {
        var scene = new Scene();
        scene.Add(ColliderDef.Floor());
        BodyId box = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.5f, 0.3f, 0.4f)),
            Position = new Vector3(0f, height, 0f),
            Orientation = Tilt,
            Velocity = new Vector3(1f, 0f, 0f),
            Style = CartoonStyle.Rigid,
        });
        return (scene, box);
    }

    [Test]
    public void RigidBox_MovesContinuously_WhenItBouncesAt240Hz()
    {
        // Dropped from 3 m the box hits at ~7 m/s (the centre falls at most 3 m: v <= sqrt(2 g 3) = 7.7 m/s). Turning about
        // the contact point may add to the centre's speed, so allow 1.5 times that: 11.5 m/s, 0.048 m per 1/240 s frame
        // (the old core jumped 0.3-0.5 m in one frame).
        (Scene scene, BodyId box) = Drop(3f);
        const float dt = 1f / 240f;
        Vector3 last = scene.World.GetPose(box).Center;
        double maxJump = 0, minGap = double.PositiveInfinity;
        int impacts = 0;
        for (int k = 0; k < 240 * 4; k++)
        {
            scene.World.Step(dt);
            impacts += scene.Count(box, CartoonEventKind.Impact);
            Vector3 c = scene.World.GetPose(box).Center;
            maxJump = Math.Max(maxJump, (c - last).Length());
            last = c;
            minGap = Math.Min(minGap, scene.MinGap(box));
        }

        TestContext.Out.WriteLine($"impacts {impacts}, largest centre move in one 1/240 s frame {maxJump:F4} m, min gap {minGap:E3} m, final mode {scene.World.GetMode(box)}");
        Assert.That(impacts, Is.GreaterThan(0));
        Assert.That(maxJump, Is.LessThanOrEqualTo(1.5 * Math.Sqrt(2.0 * 9.81 * 3.0) * dt), "centre jump in one frame");
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-1e-4), "penetration of the floor");
    }

    [Test]
    public void RigidBox_StaysAboveFloor_WhenSteppedOncePerSecond()
    {
        (Scene scene, BodyId box) = Drop(3f);
        double minGap = double.PositiveInfinity;
        for (int k = 0; k < 10; k++)
        {
            scene.World.Step(1f);
            minGap = Math.Min(minGap, scene.MinGap(box));
        }

        TestContext.Out.WriteLine($"min gap {minGap:E3} m, final centre {scene.World.GetPose(box).Center}, mode {scene.World.GetMode(box)}");
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-1e-4));
        Assert.That(scene.World.GetPose(box).Center.Y, Is.GreaterThan(0.29f), "the box ends on the floor, not through it");
    }
}
