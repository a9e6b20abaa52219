using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>5K1s54jUPod1</c>: a body colliding with one collider has a box queued by the plane of its corner, a
/// plane facing the primary (a slot) and none of the box's faces. A corner's plane leans toward one of the two faces it
/// joins, so its push along the primary runs the way that face leads out; a body the collision carries past the corner
/// leaves the box through the other face, the other way along the primary. There the box's own way out replaces the
/// corner's plane when its push along the primary is shorter, whichever way it runs; the rule that it must run the same
/// way (kept for a face's plane: soak world <c>5hIHB8PEAQh1</c>) left the corner's plane standing, and the body was
/// pushed 1.6 m up along the primary or, that push refused, left 3.4 cm in the box.
/// </summary>
public class SlotCornerPlaneTests
{
    // The soak world's two colliders that matter: a thin diamond hull at the origin (its right vertex at x = 0.0978) and
    // a 0.67 x 0.74 m box turned -8.43 degrees, its left face 0.77 m right of the vertex. The cylinder (r 0.358 m, half
    // length 0.217 m) is created inside the diamond moving left at 1 m/s: placed out to the right of the vertex, it
    // collides with it at once (normal (1, 0)), turns upright about it and queues the box's bottom-left corner at
    // 9.4 ms. At t = 1/30 s the turn has carried it down past that corner: its top end face is 3.35 cm into the box there
    // (the box's way out, (-0.401, -0.916), served along the primary by 3.35 / 0.916 = 3.66 cm down), while the corner's
    // plane, (-0.993, 0.116), read it 0.186 m deep (served by 0.186 / 0.116 = 1.61 m up). The soak world's diamond is
    // turned by 8.2e-7 rad; that turn decides only which failure the standing corner plane gave.
    [TestCase(0f, TestName = "BodyCarriedPastAQueuedCorner_LeavesTheBoxThroughItsOtherFace_WhenTheCornerPlaneFacesThePrimary(diamond level)")]
    [TestCase(-8.1929256e-7f, TestName = "BodyCarriedPastAQueuedCorner_LeavesTheBoxThroughItsOtherFace_WhenTheCornerPlaneFacesThePrimary(diamond as in the soak world)")]
    public void BodyCarriedPastAQueuedCorner_LeavesTheBoxThroughItsOtherFace_WhenTheCornerPlaneFacesThePrimary(float diamondTurn)
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        ColliderId diamond = scene.Add(ColliderDef.ConvexHull(
            [new(0.09780682f, 0f, 0f), new(-0.09780682f, 0f, 0f), new(0f, 0.54065037f, 0f), new(0f, -0.54065037f, 0f), new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.04890341f, 0.27032518f, 0.5f)],
            Vector3.Zero, Quaternion.CreateFromAxisAngle(Vector3.UnitZ, diamondTurn)));
        var boxTurn = new Quaternion(0f, 0f, -0.07346319f, 0.99729794f);
        ColliderId box = scene.Add(ColliderDef.Box(new Vector3(1.2531896f, 0.16482696f, 0f), new Vector3(0.33585796f, 0.3685792f, 1f), boxTurn));
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.3580247f, 0.21694972f),
            Position = Vector3.Zero,
            Velocity = new Vector3(-1f, 0f, 0f),
            Orientation = new Quaternion(0f, 0f, 0.025381284f, 0.99967784f),
            Style = new CartoonStyle(0f, 1.2666667f, 0.3965447f, 1.3497e-41f, 10f, 8.0829993e-35f),
        });

        // By hand: the box's turn has cos = 1 - 2 z^2 = 0.9892063 and sin = 2 z w = -0.1465294, so its bottom-left corner
        // is (1.2531896 - 0.33585796 cos + 0.3685792 sin, 0.16482696 - 0.33585796 sin - 0.3685792 cos)
        // = (0.8669491, -0.1505609).
        var corner = new Vector3(0.8669491f, -0.1505609f, 0f);
        Vector3 queuedAt = Vector3.Zero;
        float worstBox = float.PositiveInfinity, farthestFromDiamond = float.NegativeInfinity, endFaceToCorner = float.NaN, across = float.NaN, halfWidth = float.NaN;
        // 0.2 s: the collision with the vertex runs all of it (its maximum squash at 0.127 s).
        for (int k = 0; k < 12; k++)
        {
            scene.World.Step(1f / 60f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                if (e.Kind == CartoonEventKind.ContactQueued && e.Collider == box)
                {
                    queuedAt = e.Point;
                }
            }

            Assert.That(scene.World.GetMode(body), Is.EqualTo(BodyMode.Collision), $"step {k}: the collision with the diamond is what is checked");
            worstBox = MathF.Min(worstBox, scene.World.SignedDistance(body, box, out _));
            farthestFromDiamond = MathF.Max(farthestFromDiamond, scene.World.SignedDistance(body, diamond, out _));
            if (k == 1)
            {
                // t = 1/30 s: the corner lies on the cylinder's top end face (half length 0.217 s along the axis), within
                // its half width 0.358 / s: the box touches the body at that corner, pushed out by the end face's depth.
                BodyPose pose = scene.World.GetPose(body);
                Vector3 axis = pose.PrincipalAxis;
                Vector3 offset = corner - pose.Center;
                endFaceToCorner = Vector3.Dot(offset, axis) - 0.21694972f * pose.Stretch;
                across = MathF.Abs(offset.X * axis.Y - offset.Y * axis.X);
                halfWidth = 0.3580247f / pose.Stretch;
            }
        }

        Assert.That(Vector2.Distance(new Vector2(queuedAt.X, queuedAt.Y), new Vector2(corner.X, corner.Y)), Is.LessThan(1e-5f), "the box is queued at its bottom-left corner (in the plane)");
        // Before: 3.35 cm into the box at t = 1/30 s (the soak world's diamond), or pushed 1.6 m up, 0.87 m off the diamond.
        Assert.That(worstBox, Is.GreaterThan(-1e-4f), "depth in the box");
        Assert.That(farthestFromDiamond, Is.LessThan(0.05f), "a colliding body stays at its contact");
        Assert.That(endFaceToCorner, Is.EqualTo(0f).Within(1e-4f), "the corner's distance in front of the end face at t = 1/30 s");
        Assert.That(across, Is.LessThan(halfWidth), "the corner meets the end face, not the side");
    }
}
