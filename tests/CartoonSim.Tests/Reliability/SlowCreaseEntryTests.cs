using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>A slide that meets a second surface too slowly for a visible bounce enters the crease the two make.</summary>
public class SlowCreaseEntryTests
{
    // Soak world 2FSWJ8G0LBk2, cut down: a V between two planes 129 degrees apart (a box's face and a hull's face there),
    // its crease line falling 41 degrees. A body set still in the V slides down one face into the other at 2-4 mm/s:
    // over the bounce floor (1 mm/s), the crease refused it, but the collision showed no bounce and slid it on the
    // other face, back into the first, every 0.8 ms (80-160 events a step, lagging). Now a contact under SlideSpeed
    // (1 cm/s) that the collision would slide on enters the crease, and the body slides down the crease line.
    // (h1, g2): how far the body starts above the first plane and off the second.
    [TestCase(1e-5f, 1e-5f)]
    [TestCase(1e-5f, 3e-5f)]
    [TestCase(3e-5f, 1e-5f)]
    [TestCase(1e-5f, 3e-6f)]
    public void BodyStillInAV_SlidesDownTheCrease_WhenItMeetsTheOtherFaceWithoutAVisibleBounce(float h1, float g2)
    {
        Vector3 n1 = Vector3.Normalize(new Vector3(0.027551442f, 0.29455578f, -0.95523715f));
        Vector3 n2 = Vector3.Normalize(new Vector3(0.50585276f, 0.35136047f, 0.787819f));
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        scene.Add(ColliderDef.HalfSpace(n1, Vector3.Zero));
        scene.Add(ColliderDef.HalfSpace(n2, Vector3.Zero));
        const float r = 0.1f;
        float k = Vector3.Dot(n1, n2);
        // h1 above the first plane, g2 off the second.
        float a = ((r + h1) - k * (r + g2)) / (1f - k * k), b = ((r + g2) - k * (r + h1)) / (1f - k * k);
        Vector3 centre = a * n1 + b * n2;
        BodyId body = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(r), Position = centre, Style = CartoonStyle.LightAndRigid });
        int most = 0;
        for (int step = 0; step < 30; step++)
        {
            scene.World.Step(1f / 60f);
            most = Math.Max(most, scene.World.Events.Length);
            Assert.That(scene.MinGap(body), Is.GreaterThanOrEqualTo(-1e-4), $"penetration at step {step}");
        }

        Vector3 line = Vector3.Normalize(Vector3.Cross(n1, n2));
        line = line.Y < 0f ? line : -line;
        float down = Vector3.Dot(scene.World.GetPose(body).Center - centre, line);
        TestContext.Out.WriteLine($"most events in a step {most}; moved {down:F4} m down the crease, clock {scene.World.BodyClock(body):F6} s at {scene.World.Time:F6} s");
        // (A few hand-overs at over 1 cm/s can come first, bounded: at most 13 events in one step here; 387 before.)
        Assert.That(most, Is.LessThanOrEqualTo(20), "events in one step");
        Assert.That(scene.World.BodyClock(body), Is.EqualTo(scene.World.Time).Within(1e-9), "the body keeps up with world time");
        Assert.That(down, Is.GreaterThan(0.05f), "it slides down the crease line");
    }
}
