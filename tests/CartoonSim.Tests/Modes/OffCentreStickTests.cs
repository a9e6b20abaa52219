using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Modes;

/// <summary>
/// A collision that does not turn keeps the touching material point on the contact point (the paper's stick) where that
/// point lies off the centre's line along the normal: the squash about the centre would otherwise slide it along the
/// contact plane, on a tip or an edge off the collider. Found tracing soak world 07c-VBmN3bR2 (a cylinder lying on a
/// diamond's tip by its end, its turn cut in a slot, drew its end back off the tip as it un-stretched; docs/reliability.md).
/// </summary>
public class OffCentreStickTests
{
    [Test]
    public void StraightCollision_KeepsItsTouchingPointOnTheTip_WhenTheTipIsOffTheCentreLine()
    {
        // A planar diamond hull, its top tip at (0, 0.3); a box (axis half 0.1 m, across 0.3 m) falling straight down onto
        // it, its centre 0.15 m left of the tip. Falling, its axis lies along the velocity, so the normal (0, 1) (the box's
        // bottom face) is along the axis: the collision does not turn, and squashes the box about its centre: along the
        // axis by s, across it by 1/s.
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.ConvexHull(
            [new Vector3(0.2f, 0f, 0f), new Vector3(-0.2f, 0f, 0f), new Vector3(0f, 0.3f, 0f), new Vector3(0f, -0.3f, 0f), new Vector3(0f, 0f, 0.5f), new Vector3(0f, 0f, -0.5f)],
            Vector3.Zero, Quaternion.Identity));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.1f, 0.3f, 0.1f)),
            Position = new Vector3(-0.15f, 0.8f, 0f),
            Velocity = new Vector3(0f, -3f, 0f),
            Style = new CartoonStyle(0.5f, 1.5f, 0.5f, 0.5f, 6f, 0.02f),
        });

        // In the collision the touching point, 0.15 m across the axis from the centre at impact (stretch s_in), sits at
        // (tip.x - centre.x) / (1/s) in the undeformed frame: the same at every pose, (0.15) s_in.
        int collisionSteps = 0;
        double impact = double.NaN;
        float local = float.NaN, lowest = float.PositiveInfinity, highest = float.NegativeInfinity, widest = 0f;
        for (int step = 0; step < 60; step++)
        {
            world.Step(1f / 240f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact && double.IsNaN(impact))
                {
                    impact = e.Time;
                    Assert.That(e.Point.X, Is.EqualTo(0f).Within(1e-6f), "impact at the tip");
                    Assert.That(e.Normal.Y, Is.EqualTo(1f).Within(1e-6f), "the box's bottom face's normal");
                }
            }

            BodyPose pose = world.GetPose(body);
            if (world.GetMode(body) != BodyMode.Collision)
            {
                continue;
            }

            collisionSteps++;
            float point = (0f - pose.Center.X) * pose.Stretch;
            lowest = MathF.Min(lowest, point);
            highest = MathF.Max(highest, point);
            widest = MathF.Max(widest, 1f / pose.Stretch);
            local = point;
        }

        TestContext.Out.WriteLine($"impact at {impact}; {collisionSteps} collision steps; touching point (undeformed) {lowest} to {highest} m; widest lateral scale {widest}; last {local}");
        Assert.Multiple(() =>
        {
            Assert.That(collisionSteps, Is.GreaterThan(3), "steps in the collision");
            Assert.That(widest, Is.GreaterThan(1.2f), "the squash widens the box across its axis");
            // Before, the centre stayed at x = -0.15 while the box squashed and stretched back: the touching point ran
            // over 0.085-0.157 m in the undeformed frame (0.15 s at each pose), off the material point on the tip.
            Assert.That(highest - lowest, Is.LessThanOrEqualTo(1e-5f), "the touching point's place on the box");
        });
    }
}
