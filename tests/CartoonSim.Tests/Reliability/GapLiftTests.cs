using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A ball falling into a gap narrower than itself, between two boxes' corners, squashes on one with the other's plane
/// queued: the push out of the queued plane runs along the primary's contact plane, and where that plane is a corner's
/// (no face) it turns about the corner, so the ball stays on the corner it squashes on (docs/reliability.md, "Fixed
/// defects": found tracing soak world 5hIHB8PEAQh1). The soak world's boxes and ball, created fresh above the gap.
/// </summary>
public class GapLiftTests
{
    // The ball (r = 0.341 m, s_min 0.5, restitution 0.5) created at (0.6927, 0.30) moving down at 9.7 m/s meets the
    // left box's corner (normal (0.892, 0.452)) at t = 7.8 ms, the right box's corner plane (normal (-0.986, 0.165)) queued
    // at 8.6 ms; it takes off from the left corner into the right one at 0.118 s and squashes on it, the left plane queued:
    // the pushes out of that plane, along the right corner's plane, lifted the centre from y = 0.231 to 0.429 m by the
    // maximum squash (0.175 s), 0.132 m off the corner it squashes on (0.205 m of rise in collision). Turned about the
    // corner (KeepOnFeature) it stays within 0.7 mm of the right box and rises 0.133 m in collision (2026-12-24).
    [Test]
    public void Ball_StaysOnTheCornerItSquashesOn_WhenItFallsIntoAGapNarrowerThanItself()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-2f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(2f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -2f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, 2f, 0f)));
        ColliderId right = scene.Add(ColliderDef.Box(new Vector3(1.155369f, 7.6e-9f, 0f), new Vector3(0.24347825f, 0.06498424f, 1f), new Quaternion(0f, 0f, 0.032376915f, 0.9994757f)));
        ColliderId left = scene.Add(ColliderDef.Box(new Vector3(0.08163265f, -0.13508058f, 0f), new Vector3(0.4f, 0.3816072f, 1f), new Quaternion(0f, 0f, 0.23246177f, 0.9726055f)));
        BodyId ball = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Sphere(0.3409091f), Position = new Vector3(0.6927f, 0.30f, 0f), Velocity = new Vector3(0f, -9.7f, 0f),
            Style = new CartoonStyle(0.5f, 2f, 0.5f, 0.1f, 1f, 0.5f),
        });
        int primary = -1;
        double worstGap = 0.0, rise = 0.0, lowest = double.PositiveInfinity;
        for (int k = 0; k < 96; k++)
        {
            scene.World.Step(1f / 240f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                if (e.Kind == CartoonEventKind.Impact)
                {
                    primary = e.Collider == right ? 4 : e.Collider == left ? 5 : -1;
                }
            }

            BodyPose pose = scene.World.GetPose(ball);
            if (pose.Mode != BodyMode.Collision)
            {
                lowest = double.PositiveInfinity;
                continue;
            }

            lowest = Math.Min(lowest, pose.Center.Y);
            rise = Math.Max(rise, pose.Center.Y - lowest);
            if (primary >= 0)
            {
                worstGap = Math.Max(worstGap, scene.Gap(ball, primary));
            }
        }

        TestContext.Out.WriteLine($"rise in collision {rise:F4} m, farthest from the collision's own box {worstGap:F4} m");
        Assert.That(rise, Is.LessThan(0.75), "the centre's rise while in collision");
        Assert.That(worstGap, Is.LessThanOrEqualTo(1e-3), "off the corner it squashes on");
    }
}
