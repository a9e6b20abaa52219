using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A pinch (CartoonWorld.Pinch.cs) is a skim that closes on a touched collider by more than round-off. Soak world
/// aXxd1Z7zQAR1: a rigid never-rest cylinder (restitution 0, s_min 1) thrown at 15.3 m/s bounces off a turned box's
/// lower-right corner (nB = (0.563, -0.826)) onto a diamond hull's right vertex below it (nH = (0.824, 0.567), 55 degrees
/// from level, steeper than friction holds), head on: its collision plays in no time and it skims off the vertex. Along
/// nH at the bounce floor it closes on the box's corner (nH . nB = -0.0044), a pinch; the skim along the box's plane,
/// 1 mm/s along open = nH - (nH . nB) nB, has no part along nB but round-off, -2.9e-11 m/s against GJK's normal, and was
/// read as closing too: it left from still, gravity pressed it onto the vertex, and it met it again at once at zero speed,
/// 258 events every 1/30 s step, its clock stuck for 5 s; then it caught up 5 s of motion in one step (PoseContinuity).
/// </summary>
public class RoundOffPinchTests
{
    [Test]
    public void CylinderOnHullVertexUnderBoxCorner_SkimsAlongTheBox_WhenItClosesOnItByRoundOff()
    {
        // The soak world cut down to its box, its hull and the one body (the container's walls are far from it).
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.Box(new Vector3(-3.64155E-33f, 0f, 0f), new Vector3(0.96530616f, 1.3032812f, 1f), new Quaternion(0f, 0f, 0.29462445f, 0.95561314f)));
        Vector3[] diamond =
        [
            new(0.25581396f, 0f, 0f), new(-0.25581396f, 0f, 0f), new(0f, 0.75251424f, 0f), new(0f, -0.75251424f, 0f),
            new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.12790698f, 0.37625712f, 0.5f),
        ];
        world.AddCollider(ColliderDef.ConvexHull(diamond, new Vector3(5.0908E-16f, -2.3832104f, 0f), new Quaternion(0f, 0f, 0.013030988f, 0.99991506f)));
        var style = new CartoonStyle(0f, 1.5555556f, 1f, 8.123E-34f, 6.6444445f, 0.7f).WithFriction(5.9749676E-37f).WithNeverRest(true);
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.3051603f, 0.25f),
            Position = new Vector3(1.0934554f, -1.7280487f, 0f),
            Velocity = new Vector3(-15.324397f, 0f, 0f),
            Style = style,
        });

        int most = 0, lagged = 0;
        float skim = float.NaN;
        Vector3 skimNormal = default;
        for (int k = 0; k < 6; k++)
        {
            world.Step(1f / 30f);
            int events = 0;
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Body != body)
                {
                    continue;
                }

                events++;
                if (e.Kind == CartoonEventKind.TakeOff && float.IsNaN(skim) && e.Normal.Y > 0.5f)
                {
                    // The first take-off off the hull's vertex.
                    skim = e.Speed;
                    skimNormal = e.Normal;
                    TestContext.Out.WriteLine($"skim off the vertex at t = {e.Time}: {e.Speed} m/s, n = {e.Normal}");
                }
            }

            most = Math.Max(most, events);
            lagged += world.IsLagging(body) ? 1 : 0;
        }

        TestContext.Out.WriteLine($"at most {most} events a step, lagging after {lagged}; {world.GetMode(body)} at {world.GetPose(body).Center}, clock {world.BodyClock(body)}, t = {world.Time}");
        Assert.Multiple(() =>
        {
            // Before: from the fourth step on, 129-258 events a step, the clock stuck at 0.1141 s.
            Assert.That(lagged, Is.EqualTo(0), "steps that ended with the body behind world time");
            Assert.That(world.BodyClock(body), Is.EqualTo(world.Time).Within(1e-9));
            Assert.That(most, Is.LessThanOrEqualTo(10), "events in one step");
            // It skims along the box's plane at the bounce floor along nH: |open| = sqrt(1 - (nH . nB)^2), and the skim
            // 0.001 / |open|^2 open has speed 0.001 / |open| (before: from still, 0 m/s).
            Vector3 nB = Vector3.Normalize(new Vector3(0.563094f, -0.8263928f, 0f));
            float c = Vector3.Dot(skimNormal, nB);
            Assert.That(MathF.Abs(c), Is.LessThan(0.01f), "the vertex's normal nearly across the box's corner's");
            Assert.That(skim, Is.EqualTo(0.001f / MathF.Sqrt(1f - (c * c))).Within(1e-8f), "the skim's speed");
        });
    }
}
