using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>A slide crosses from one collider onto another whose face lies in the same plane (a tiled floor) without stalling.</summary>
public class CoplanarSlideTests
{
    // Soak world 0yMj39v3_sK1, cut down: two floor tiles whose tops lie in one plane, 1.4 um apart. Sliding across the
    // joint, the slide on one tile met the other's top at zero normal speed and started a slide on it, whose search met
    // the first tile the same way at the same instant; the body was handed back and forth until its event budget ran out
    // and stopped for good.
    [TestCase(0f)]
    [TestCase(8.5f)]
    public void Slide_CrossesTheJoint_BetweenTwoTilesInOnePlane(float slopeDegrees)
    {
        float a = slopeDegrees * MathF.PI / 180f;
        // The tiles are level; gravity leans by the slope, so the body slides down along +x.
        var scene = new Scene(new WorldDef { Gravity = 9.81f * new Vector3(MathF.Sin(a), -MathF.Cos(a), 0f) });
        const float gap = 1.4e-6f;
        scene.Add(ColliderDef.Box(new Vector3(-2f, -0.5f, 0f), new Vector3(2f, 0.5f, 2f)));
        scene.Add(ColliderDef.Box(new Vector3(2f + gap, -0.5f, 0f), new Vector3(2f, 0.5f, 2f)));
        // Friction 0.05 slows it by 0.49 m/s per second on the level: it reaches the joint (1 m away) within half a second.
        var def = new BodyDef { Shape = ShapeDef.Cylinder(0.1f, 0.05f), Style = CartoonStyle.Default.WithFriction(0.05f), Position = new Vector3(-1f, 0.1f, 0f), Velocity = new Vector3(2.5f, 0f, 0f) };
        BodyId body = scene.Body(def);
        double worst = double.PositiveInfinity;
        bool slid = false;
        for (int k = 0; k < 90; k++)
        {
            scene.World.Step(1f / 60f);
            slid |= scene.World.GetMode(body) == BodyMode.Slide;
            worst = Math.Min(worst, scene.MinGap(body));
        }

        Vector3 x = scene.World.GetPose(body).Matrix.Translation;
        TestContext.Out.WriteLine($"x = {x.X:F3} m after 1.5 s, smallest gap {worst:E3} m, slid: {slid}");
        Assert.That(slid, Is.True, "the body slides on the tiles");
        Assert.That(x.X, Is.GreaterThan(1.5f), "it crossed the joint at x = 0 and slid on (2.5 m/s for 1.5 s)");
        Assert.That(worst, Is.GreaterThanOrEqualTo(-1e-4), "it never sinks into either tile");
    }
}
