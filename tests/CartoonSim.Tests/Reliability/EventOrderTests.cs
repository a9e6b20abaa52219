using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 19: one body's events within a step are in time order, and inside the step.</summary>
public class EventOrderTests
{
    [TestCase(1f)]
    [TestCase(0.25f)]
    [TestCase(1f / 60f)]
    public void EventsOfEachBody_AreInTimeOrder_WhenStepsAreLong(float dt)
    {
        // Balls of several styles thrown into a floor-and-wall corner and a closed box: impacts, queued contacts, max
        // squashes and take-offs interleave within long steps.
        var scene = new Scene();
        scene.AddClosedBox(new Vector3(1.5f, 2f, 1.5f));
        CartoonStyle[] styles = { CartoonStyle.Figure1, CartoonStyle.Soft, CartoonStyle.SoftAndHeavy, CartoonStyle.LightAndRigid, CartoonStyle.Rigid };
        var rng = new Random(19);
        var bodies = new List<BodyId>();
        for (int k = 0; k < 15; k++)
        {
            bodies.Add(scene.Body(new BodyDef
            {
                Shape = k % 3 == 0 ? ShapeDef.Box(new Vector3(0.3f, 0.2f, 0.25f)) : ShapeDef.Sphere(0.3f),
                Position = new Vector3((float)rng.NextDouble() * 1.6f - 0.8f, (float)rng.NextDouble() * 2f - 1f, (float)rng.NextDouble() * 1.6f - 0.8f),
                Velocity = new Vector3((float)rng.NextDouble() * 20f - 10f, -(float)rng.NextDouble() * 10f, (float)rng.NextDouble() * 20f - 10f),
                Style = styles[k % styles.Length],
            }));
        }

        int events = 0;
        for (int k = 0; k < (int)(6f / dt); k++)
        {
            scene.World.Step(dt);
            var last = new Dictionary<BodyId, CartoonEvent>();
            foreach (CartoonEvent e in scene.World.Events)
            {
                events++;
                Assert.That(e.Time, Is.InRange(scene.World.PreviousTime - 1e-9, scene.World.Time + 1e-9), $"{e.Kind} outside its step");
                if (last.TryGetValue(e.Body, out CartoonEvent before))
                {
                    Assert.That(e.Time, Is.GreaterThanOrEqualTo(before.Time), $"step {k}: {before.Kind}@{before.Time:F4} then {e.Kind}@{e.Time:F4}");
                }

                last[e.Body] = e;
            }
        }

        TestContext.Out.WriteLine($"dt {dt}: {events} events checked");
        Assert.That(events, Is.GreaterThan(100));
    }
}
