using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// The push out of pending planes runs along the wedge between them and the primary. Where they nearly face each other
/// that wedge is thin, and the shortest push out of it is long: no push may run more than ten times the depth for each
/// plane it serves; beyond that the planes are served as squeezed (the body does not fit between them).
/// </summary>
public class ThinWedgePushTests
{
    // Soak world 6jUo9saI5PQ2, cut down (planar): a body squeezed between a box's face and a hull's side 0.04 degrees off
    // facing it, held by the box as its primary, was pushed 7 m down the wedge between the two planes in one frame,
    // through the floor (which it met only after). Here a soft ball (SoftAndHeavy: s_max 2.5) in a 0.6 m slot between a
    // box's face (x = 0.3) and a hull's side leaning 0.04 degrees (normal (1, -0.0007)) bounces off the box into the hull;
    // squashing against the hull it grows, stretched for its take-off, longer than the slot and presses the queued box
    // face (squeezed: it may press into it). Before the fix the push out of that face ran 67 m down the slot.
    [Test]
    public void BallBetweenNearlyFacingWalls_IsNotPushedDownTheSlot_WhenItOutgrowsTheSlot()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -2f, 0f)));
        scene.Add(ColliderDef.Box(new Vector3(0.8f, 0f, 0f), new Vector3(0.5f, 1f, 1f)));
        // The hull's right side runs from (-0.3, -1) to (-0.3 + 0.0014, 1): 0.04 degrees off upright.
        const float Lean = 0.0007f;
        ColliderId hull = scene.Add(ColliderDef.ConvexHull(
            [new(-1f, -1f, -1f), new(-0.3f, -1f, -1f), new(-0.3f + 2f * Lean, 1f, -1f), new(-1f, 1f, -1f), new(-1f, -1f, 1f), new(-0.3f, -1f, 1f), new(-0.3f + 2f * Lean, 1f, 1f), new(-1f, 1f, 1f)],
            Vector3.Zero, Quaternion.Identity));
        BodyId ball = scene.Body(new BodyDef { Shape = ShapeDef.Cylinder(0.25f, 0.2f), Velocity = new Vector3(2f, 0f, 0f), Style = CartoonStyle.SoftAndHeavy });

        double deepestInFloor = double.PositiveInfinity, drift = 0.0;
        double? met = null;
        bool onHull = false;
        for (int k = 0; k < 240; k++)
        {
            scene.World.Step(1f / 60f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                if (e.Kind == CartoonEventKind.Impact && e.Collider == hull)
                {
                    onHull = true;
                }
                else if (e.Kind == CartoonEventKind.TakeOff && e.Collider == hull)
                {
                    onHull = false;
                }
            }

            deepestInFloor = Math.Min(deepestInFloor, scene.Gap(ball, 0));
            BodyPose pose = scene.World.GetPose(ball);
            if (onHull)
            {
                // While it squashes against the hull its centre keeps the height it met the hull at.
                met ??= pose.Center.Y;
                drift = Math.Max(drift, Math.Abs(pose.Center.Y - met.Value));
            }
        }

        Assert.Multiple(() =>
        {
            Assert.That(met, Is.Not.Null, "the ball never squashed against the hull");
            Assert.That(drift, Is.LessThan(1e-3), "the centre ran along the slot while the ball squashed against the hull (before: 67.8 m)");
            Assert.That(deepestInFloor, Is.GreaterThanOrEqualTo(-1e-4), "inside the floor (before: 66 m)");
        });
    }
}
