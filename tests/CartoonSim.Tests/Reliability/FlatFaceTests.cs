using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 7: flat faces give their exact normal, so a vertical bounce stays vertical for ever.</summary>
public class FlatFaceTests
{
    [TestCase("half-space")]
    [TestCase("box")]
    public void VerticalBounce_DoesNotDriftSideways_In600Seconds(string floor)
    {
        var scene = new Scene();
        scene.Add(floor == "box" ? ColliderDef.Box(new Vector3(0.37f, -0.5f, -0.21f), new Vector3(5f, 0.5f, 5f)) : ColliderDef.Floor());
        // r = 1 keeps the bounce 1 m high for the whole run; x and z are float-exact values.
        var start = new Vector3(0.3f, 1.5f, 0.2f);
        BodyId ball = scene.Body(new BodyDef { Position = start, Style = CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f) });
        int impacts = 0;
        float drift = 0f;
        for (int k = 0; k < 60 * 600; k++)
        {
            scene.World.Step(1f / 60f);
            impacts += scene.Count(ball, CartoonEventKind.Impact);
            Vector3 c = scene.World.GetPose(ball).Center;
            drift = MathF.Max(drift, MathF.Sqrt((c.X - start.X) * (c.X - start.X) + (c.Z - start.Z) * (c.Z - start.Z)));
        }

        TestContext.Out.WriteLine($"{floor}: {impacts} bounces, largest sideways drift {drift:E3} m");
        Assert.That(impacts, Is.GreaterThan(400), "a bounce every 1.3 s");
        // Exact normals leave no tangential velocity at all: allow float noise of the coordinates (one step is 3e-8 m
        // here), never an accumulating drift.
        Assert.That(drift, Is.LessThanOrEqualTo(1e-6f));
    }
}
