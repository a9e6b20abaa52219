using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 1: grazing approaches and long steps must never tunnel (no search ends in a crossing).</summary>
public class GrazingApproachTests
{
    private const double Penetration = 1e-4;

    [Test]
    public void SkimmingBall_StaysOnTopOfHalfSpaceFloor_WhenSteppedAtAnyLength(
        [Values(20f, 50f, 100f, 200f)] float speed,
        [Values(1f, 0.2f, 1f / 60f)] float dt)
    {
        // A 0.5 m ball skimming the floor: bottom 1 cm above it, nearly horizontal, 1 m/s down.
        var scene = new Scene();
        scene.Add(ColliderDef.Floor());
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0f, 0.51f, 0f), Velocity = new Vector3(speed, -1f, 0f) });
        int impacts = 0;
        double minGap = double.PositiveInfinity;
        int steps = (int)MathF.Ceiling(2f / dt);
        for (int k = 0; k < steps; k++)
        {
            scene.World.Step(dt);
            impacts += scene.Count(ball, CartoonEventKind.Impact);
            minGap = Math.Min(minGap, scene.MinGap(ball));
        }

        TestContext.Out.WriteLine($"v {speed} dt {dt}: min gap {minGap:E3} m, impacts {impacts}, final y {scene.World.GetPose(ball).Center.Y}");
        Assert.That(impacts, Is.GreaterThan(0), "the ball reaches the floor within 2 s: an impact must be reported");
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-Penetration), "penetration of the floor after a step");
        Assert.That(scene.World.GetPose(ball).Center.Y, Is.GreaterThan(0f), "the ball ends above the floor");
    }

    [Test]
    public void CentimetreBall_HitsCentimetreSlab_WhenMovingAt1000MetresPerSecond([Values(1f / 60f, 0.2f, 1f)] float dt)
    {
        // A 1 cm ball (radius 5 mm), its bottom 1 cm above a 1 cm thick slab whose top is y = 0, moving at (1000, -3, 0) m/s.
        var scene = new Scene();
        ColliderId slab = scene.Add(ColliderDef.Box(new Vector3(100f, -0.005f, 0f), new Vector3(150f, 0.005f, 1f)));
        BodyId ball = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(0.005f), Position = new Vector3(0f, 0.015f, 0f), Velocity = new Vector3(1000f, -3f, 0f) });
        scene.World.Step(dt);
        CartoonEvent? hit = null;
        foreach (CartoonEvent e in scene.World.Events)
        {
            if (e.Kind == CartoonEventKind.Impact && hit is null)
            {
                hit = e;
            }
        }

        // Hit at the first time the stretched ball's bottom reaches y = 0: it is ~4.5 ms and ~4.5 m away.
        Assert.That(hit, Is.Not.Null, "no impact reported: the ball tunnelled through the slab");
        Assert.That(hit!.Value.Collider, Is.EqualTo(slab));
        Assert.That(hit.Value.Time, Is.InRange(0.003, 0.006));
        Assert.That(hit.Value.Normal.Y, Is.EqualTo(1f).Within(1e-5f));
        Assert.That(hit.Value.Point.Y, Is.EqualTo(0f).Within(1e-4f));

        // Above the slab (x < 250 m) the ball is never found inside it at a step end.
        double minGap = scene.Gap(ball, 0);
        for (int k = 0; k < 60 && scene.World.GetPose(ball).Center.X < 249f; k++)
        {
            minGap = Math.Min(minGap, scene.Gap(ball, 0));
            scene.World.Step(1f / 240f);
        }

        TestContext.Out.WriteLine($"dt {dt}: impact at {hit.Value.Time:F6} s x {hit.Value.Point.X:F4}, min gap over the slab {minGap:E3}");
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-Penetration));
    }
}
