using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 3: a body turning at take-off must not dig into the surface it just left.</summary>
public class TakeOffTests
{
    public static readonly object[] Bodies =
    {
        new object[] { "cylinder", ShapeDef.Cylinder(0.3f, 0.6f), "Figure1" },
        new object[] { "cylinder", ShapeDef.Cylinder(0.3f, 0.6f), "Soft" },
        new object[] { "cylinder", ShapeDef.Cylinder(0.3f, 0.6f), "Stiff" },
        new object[] { "prism8", ShapeDef.Cylinder(0.3f, 0.6f, 8), "Figure1" },
        new object[] { "box", ShapeDef.Box(new Vector3(0.6f, 0.3f, 0.4f)), "Figure1" },
        new object[] { "box", ShapeDef.Box(new Vector3(0.6f, 0.3f, 0.4f)), "Soft" },
    };

    private static CartoonStyle StyleNamed(string name) => name switch
    {
        "Soft" => CartoonStyle.Soft,
        "Stiff" => CartoonStyle.Stiff,
        _ => CartoonStyle.Figure1,
    };

    [TestCaseSource(nameof(Bodies))]
    public void TurningBody_NeverDipsBelowSurface_WhenItTakesOff(string name, ShapeDef shape, string style)
    {
        // Thrown at an angle onto a floor, the body turns from its impact axis to its take-off axis during the collision;
        // watched every millisecond, above all just after each take-off.
        var scene = new Scene();
        scene.Add(ColliderDef.Floor());
        BodyId body = scene.Body(new BodyDef
        {
            Shape = shape,
            Position = new Vector3(0f, 2f, 0f),
            Velocity = new Vector3(4f, -3f, 1f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.Normalize(new Vector3(0.3f, 0.2f, 1f)), 0.9f),
            Style = StyleNamed(style),
        });
        double minGap = double.PositiveInfinity, minAfterTakeOff = double.PositiveInfinity;
        int takeOffs = 0;
        double lastTakeOff = double.NegativeInfinity;
        for (int k = 0; k < 4000; k++)
        {
            scene.World.Step(1e-3f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                if (e.Kind == CartoonEventKind.TakeOff)
                {
                    takeOffs++;
                    lastTakeOff = e.Time;
                }
            }

            double gap = scene.MinGap(body);
            minGap = Math.Min(minGap, gap);
            if (scene.World.Time - lastTakeOff < 0.1)
            {
                minAfterTakeOff = Math.Min(minAfterTakeOff, gap);
            }
        }

        TestContext.Out.WriteLine($"{name} {style}: take-offs {takeOffs}, min gap {minGap:E3} m, within 0.1 s after a take-off {minAfterTakeOff:E3} m");
        Assert.That(takeOffs, Is.GreaterThan(0));
        Assert.That(minAfterTakeOff, Is.GreaterThanOrEqualTo(-1e-4), "dig after take-off");
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-1e-4), "penetration");
    }

    [TestCase("box", 3f)]
    [TestCase("box", 6f)]
    [TestCase("cylinder", 6f)]
    public void BodyTakingOffFromSlidingPaddle_NeverDipsIntoIt(string name, float paddleSpeed)
    {
        // Dropped onto a wide kinematic paddle that slides sideways: the body leaves it with the paddle's speed added, so
        // its free-flight axis turns from the bounce's relative direction to the world one at take-off.
        var scene = new Scene();
        var paddleDef = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(50f, 0.25f, 50f));
        paddleDef.IsKinematic = true;
        ColliderId paddle = scene.Add(paddleDef);
        ShapeDef shape = name == "box" ? ShapeDef.Box(new Vector3(0.6f, 0.3f, 0.4f)) : ShapeDef.Cylinder(0.3f, 0.6f);
        BodyId body = scene.Body(new BodyDef { Shape = shape, Position = new Vector3(0f, 2f, 0f) });
        double minGap = double.PositiveInfinity, lastTakeOff = double.NegativeInfinity;
        int takeOffs = 0;
        const float dt = 1f / 240f;
        for (int k = 1; k <= 720; k++)
        {
            scene.World.MoveKinematic(paddle, new Vector3(paddleSpeed * k * dt, -0.25f, 0f));
            scene.World.Step(dt);
            foreach (CartoonEvent e in scene.World.Events)
            {
                if (e.Kind == CartoonEventKind.TakeOff)
                {
                    takeOffs++;
                    lastTakeOff = e.Time;
                }
            }

            minGap = Math.Min(minGap, scene.MinGap(body));
        }

        TestContext.Out.WriteLine($"{name} on a paddle at {paddleSpeed} m/s: take-offs {takeOffs}, min gap {minGap:E3} m (last take-off {lastTakeOff:F3} s)");
        Assert.That(takeOffs, Is.GreaterThan(0));
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-1e-4));
    }

    [Test]
    public void RenderPose_NeverDipsBelowFloor_BetweenStepEnds_AfterATakeOff()
    {
        // A tall soft box bouncing on a floor, drawn at five times inside every 1/60 s step (GetPose(body, TimeAt(a))):
        // after its third take-off it comes back down turning, and every drawn pose must stay out of the floor too.
        var scene = new Scene();
        scene.Add(ColliderDef.Floor());
        BodyId box = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.3f, 0.5f, 0.4f)),
            Position = new Vector3(0f, 2f, 0f),
            Velocity = new Vector3(-0.033768956f, 0f, -0.11576198f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 1.9491813f),
            Style = CartoonStyle.Soft,
        });
        double minEnd = double.PositiveInfinity, minDrawn = double.PositiveInfinity, worstTime = 0;
        for (int k = 0; k < 180; k++)
        {
            scene.World.Step(1f / 60f);
            minEnd = Math.Min(minEnd, scene.MinGap(box));
            for (int a = 1; a < 4; a++)
            {
                double time = scene.World.TimeAt(a / 4f);
                double gap = Gauge.Gap(scene.World.GetPose(box, time), scene.World.GetShape(box), scene.Colliders[0].Def, scene.PoseOf(scene.Colliders[0].Id));
                if (gap < minDrawn)
                {
                    minDrawn = gap;
                    worstTime = time;
                }
            }
        }

        TestContext.Out.WriteLine($"min gap at step ends {minEnd:E3} m; of the drawn in-between poses {minDrawn:E3} m at t {worstTime:F4} s");
        Assert.That(minEnd, Is.GreaterThanOrEqualTo(-1e-4));
        Assert.That(minDrawn, Is.GreaterThanOrEqualTo(-1e-4));
    }
}
