using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>A collision that ends in a slide while the body touches a queued surface it closes on starts in the crease the two make.</summary>
public class SlideStartCreaseTests
{
    // Soak world 74SctZbgdeX1, cut down: a narrow V of two faces 65 and 77 degrees from level (normals 142 degrees apart,
    // the seed's two diamond hulls' faces), and a stretchy ball (s_max 2.557, k_st 0.022) that cannot squash, restitution
    // 0. Touching both faces, it collided with one, the other queued, and each collision ended in a slide on it heading
    // into the other at under 1 cm/s; the slide, speeding up, stretched the ball narrower across its line, so with its
    // lowest point held on its face it slid out of the touch and met the other face 0.4 ms later at 1.14 cm/s, over the
    // crease's 1 cm/s: collided with, and so on, 82-128 events a step, its clock behind world time for good. Now the
    // crease takes it where its slide starts: it rests in the V, touching both faces.
    [TestCase(0f, 0f)]
    [TestCase(1e-4f, 0f)]
    [TestCase(1e-3f, 0f)]
    [TestCase(0f, -0.05f)]
    public void StretchyBallDroppedIntoANarrowV_RestsTouchingBothFaces_WhenEachCollisionEndsInASlideIntoTheOtherFace(float lift, float vy)
    {
        Vector3 n1 = Vector3.Normalize(new Vector3(0.41052634f, 0.19257346f, 0f));
        Vector3 n2 = Vector3.Normalize(new Vector3(-0.4068719f, 0.09240256f, 0f));
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.HalfSpace(n1, Vector3.Zero));
        scene.Add(ColliderDef.HalfSpace(n2, Vector3.Zero));
        const float r = 0.057065208f;
        // Touching both planes through the origin: c = a n1 + b n2 with n1 · c = n2 · c = r, so a = b = r / (1 + n1 · n2).
        Vector3 rest = r / (1f + Vector3.Dot(n1, n2)) * (n1 + n2);
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Sphere(r),
            Position = rest + new Vector3(0f, lift, 0f),
            Velocity = new Vector3(0f, vy, 0f),
            Style = new CartoonStyle(0f, 2.557f, 1f, 0.022f, 5f, 0f).WithFriction(0f),
        });
        int most = 0;
        for (int step = 0; step < 60; step++)
        {
            scene.World.Step(1f / 60f);
            most = Math.Max(most, scene.World.Events.Length);
            Assert.That(scene.MinGap(body), Is.GreaterThanOrEqualTo(-1e-4), $"penetration at step {step}");
        }

        Vector3 centre = scene.World.GetPose(body).Center;
        TestContext.Out.WriteLine($"most events in a step {most}; {scene.World.GetMode(body)} at {centre} (rest point {rest}), clock {scene.World.BodyClock(body):F6} s at {scene.World.Time:F6} s");
        Assert.That(scene.World.BodyClock(body), Is.EqualTo(scene.World.Time).Within(1e-9), "the body keeps up with world time");
        Assert.That(scene.World.GetMode(body), Is.EqualTo(BodyMode.Rest));
        Assert.That(Vector3.Distance(centre, rest), Is.LessThan(1e-4f), "at rest touching both faces");
        Assert.That(scene.World.Events.Length, Is.EqualTo(0), "no event in the last step");
        Assert.That(most, Is.LessThan(64), "events in one step (under the step's event budget)");
    }
}
