using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>dufThpxAlrW2</c>: a body in a collision with one collider has a box queued by its corner's plane (a
/// plane that stands for the box only about that corner). The first push out of the other pending planes ignores it and
/// may slide the body along the primary under the box; the box is then measured where that push leaves the body. A
/// 0.24 m cylinder squashing on a floor ramp's slope (n = (0.45, 0.89)) with the floor queued was slid 0.43 m up the slope
/// under the box's bottom face, whose plane, read back to the body's own pose, put it 9 cm inside the box while it was
/// 16 cm clear of it (7 cm clear after the 0.21 m lift straight up that serves the floor). Facing the floor's plane, that
/// face's plane made the two unservable: the squeezed push carried the centre 16 cm down the slope and left it 8.1 cm in
/// the floor at t = 0.333 s, 16 cm at 0.35 s. Where the collider's plane at the pushed pose reads the body's own pose as
/// inside while that pose is clear of the collider, the collider's separating plane at the body's own pose bounds the
/// push instead.
/// </summary>
public class PendingUnderFaceTests
{
    [Test]
    public void SquashingBodyOnARampBesideAHangingBox_StaysOutOfTheFloor_WhenTheFloorAndTheBoxCornerAreQueued()
    {
        // The soak world's colliders that matter, its floor moved to y = 0: the floor, a 0.75 m ramp (upright face at
        // x = -0.376, 0.384 m tall, sloping down to the right) and a 0.39 x 0.68 m box hanging with its bottom 0.433 m
        // above the floor, its bottom-right corner at (0.193, 0.433), right over the ramp.
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        ColliderId floor = scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        scene.Add(ColliderDef.ConvexHull(new[]
        {
            new Vector3(-0.37626263f, 0f, -1f), new Vector3(0.37626263f, 0f, -1f), new Vector3(-0.37626263f, 0f, 1f),
            new Vector3(0.37626263f, 0f, 1f), new Vector3(-0.37626263f, 0.3839237f, -1f), new Vector3(-0.37626263f, 0.3839237f, 1f),
        }, Vector3.Zero, Quaternion.Identity));
        ColliderId box = scene.Add(ColliderDef.Box(new Vector3(0f, 0.7744903f, 0f), new Vector3(0.19324104f, 0.34139264f, 1f), Quaternion.Identity));
        // The soak world's body 0.15 s in, falling (3.47 m/s) beside the box onto the ramp's slope.
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.24388704f, 0.35f),
            Position = new Vector3(0.40229208f, 0.6096711f, 0f),
            Velocity = new Vector3(0f, -3.471f, 0f),
            Style = new CartoonStyle(0.5f, 2f, 0.5f, 0.1f, 1f, 0.5f),
        });

        float worstFloor = float.PositiveInfinity, worstBox = float.PositiveInfinity;
        int queued = 0, colliding = 0;
        // 0.4 s: the landing on the slope (0.02 s in), the floor and the box's corner queued as it squashes (0.08 and
        // 0.11 s), and its deepest squash (0.2 s).
        for (int k = 0; k < 24; k++)
        {
            scene.World.Step(1f / 60f);
            if (scene.World.GetMode(body) == BodyMode.Collision)
            {
                colliding++;
            }

            queued = Math.Max(queued, scene.World.GetPendingContactCount(body));
            worstFloor = MathF.Min(worstFloor, scene.World.SignedDistance(body, floor, out _));
            worstBox = MathF.Min(worstBox, scene.World.SignedDistance(body, box, out _));
        }

        Assert.That(colliding, Is.GreaterThanOrEqualTo(20), "the collision with the ramp is what is checked");
        Assert.That(queued, Is.EqualTo(2), "the floor and the box's corner are queued");
        // Before: 8.1 cm in the floor at 0.183 s into the collision, 16 cm 17 ms later (and in the box before that).
        Assert.That(worstFloor, Is.GreaterThan(-1e-3f), "depth in the floor");
        Assert.That(worstBox, Is.GreaterThan(-1e-3f), "depth in the box");
    }
}
