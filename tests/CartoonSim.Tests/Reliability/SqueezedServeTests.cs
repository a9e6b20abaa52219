using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A body squeezed between pending planes it cannot all be pushed out of is served one plane after the other; a later
/// plane's push never carries it back into a plane served before it, past the overlap it has with that plane then
/// (docs/model.md, "Decision (the squash fills its room)"). Before, the push out of a plane queued from inside a floor
/// hull's corner (its way out leading down through the hull's bottom) carried the body down through the floor, served
/// just before: its centre left the room.
/// </summary>
public class SqueezedServeTests
{
    private const float Half = 1.7924528f;

    /// <summary>
    /// The soak world <c>0d8Y9rJAXNo1</c>, built by hand: a planar 3.58 m room of half-spaces with four floor hulls, a
    /// hull overhead and a box, and a hull body (0.62 x 0.63 m, <c>s_max</c> 2.41, <c>s_min</c> 0.29, restitution 0.44)
    /// thrown left at 1.89 m/s, stepped at 1/144 s with one 0.706 s step (the 18th). At 1.2325 s it lands at 5.7 m/s on the
    /// floor between the left wall and the upright face of the floor wedge at x = −0.932 (0.86 m of room), queues both,
    /// and its collision's turn lays it across the gap stretched (`s` 1.8 along x): squeezed, 0.127 m into the wall and
    /// the wedge. When the collision ends (1.4446 s) it meets the wall, the floor and the wedge queued, the wedge as the
    /// plane n = (−0.29, −0.96) of its way out through the wedge's bottom corner (0.246 m deep). Served after the floor,
    /// that plane pushed the body 0.23 m down through it: its centre at y = −1.849, 5.7 cm under the floor's plane, at
    /// 1.4489 s. Now the push stops at the floor, and the centre stays in the room at every step.
    /// </summary>
    [TestCase(0f)]
    [TestCase(-8006.774f)]
    public void SqueezedBody_KeepsItsCentreInTheRoom_WhenAPlaneServedLaterLeadsIntoTheFloor(float down)
    {
        var offset = new Vector3(0f, down, 0f);
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-Half, 0f, 0f) + offset));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(Half, 0f, 0f) + offset));
        ColliderId floor = world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -Half, 0f) + offset));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, Half, 0f) + offset));
        world.AddCollider(ColliderDef.ConvexHull(Wedge(0.6458903f, 0.50991184f), new Vector3(0.70286375f, -Half, 0f) + offset, Quaternion.Identity));
        world.AddCollider(ColliderDef.ConvexHull(Wedge(0.3036088f, 0.18799046f), new Vector3(0.34394914f, -Half, 0f) + offset, Quaternion.Identity));
        world.AddCollider(ColliderDef.ConvexHull(Wedge(0.8962264f, 0.3723805f), new Vector3(-0.036251854f, -Half, 0f) + offset, Quaternion.Identity));
        world.AddCollider(ColliderDef.ConvexHull(Diamond(0.008743672f, 0.31884497f), offset, new Quaternion(0f, 0f, -1.8090637E-11f, 1f)));
        world.AddCollider(ColliderDef.Box(new Vector3(0f, -0.5153031f, 0f) + offset, new Vector3(0.35849056f, 0.105955526f, 1f), Quaternion.Identity));
        world.AddCollider(ColliderDef.ConvexHull(Diamond(0.034141958f, 0.33056504f), new Vector3(-0.68363327f, -0.6638714f, 0f) + offset, new Quaternion(0f, 0f, -0.07788786f, 0.99696213f)));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.ConvexHull(
            [
                new(0f, -0.3164557f, 0f), new(0.31034482f, 0f, 0f), new(0f, 0f, 0.31572378f), new(-0.31034482f, 0f, 0f),
                new(0f, 0.3164557f, 0f), new(0.105150655f, 0.13131252f, 0.09543435f), new(0f, 0f, -0.31572378f),
            ]),
            Position = new Vector3(0.5022637f, 0.5178042f, 0f) + offset,
            Velocity = new Vector3(-1.8930656f, 0f, 0f),
            Style = new CartoonStyle(0f, 2.40754f, 0.28572085f, 0.7634975f, 4.9764705f, 0.4375f),
        });

        float lowest = float.MaxValue, outmost = 0f;
        double lowestAt = double.NaN;
        bool squeezed = false;
        for (int k = 0; k < 216; k++)
        {
            world.Step(k == 17 ? 0.7058824f : 1f / 144f);
            Vector3 c = world.GetPose(body).Center - offset;
            outmost = MathF.Max(outmost, MathF.Abs(c.X));
            if (c.Y < lowest)
            {
                lowest = c.Y;
                lowestAt = world.Time;
            }

            squeezed |= world.Time > 1.40 && world.Time < 1.445 && world.SignedDistance(body, floor, out _) > -1e-3f && world.GetPose(body).Stretch > 1.7f;
        }

        Assert.That(squeezed, Is.True, "the scenario is the one traced: the body lies stretched across the gap before 1.445 s");
        Assert.That(outmost, Is.LessThan(Half), "the centre stays between the walls");
        Assert.That(lowest, Is.GreaterThan(-Half), $"the centre stays above the floor (lowest at t = {lowestAt})");
    }

    // A floor wedge: its upright face at x = -half, its slope falling to the floor at x = +half.
    private static Vector3[] Wedge(float half, float height) =>
    [
        new(-half, 0f, -1f), new(half, 0f, -1f), new(-half, 0f, 1f), new(half, 0f, 1f), new(-half, height, -1f), new(-half, height, 1f),
    ];

    // The generator's thin diamond (a squashed octahedron with one extra point).
    private static Vector3[] Diamond(float a, float b) =>
    [
        new(a, 0f, 0f), new(-a, 0f, 0f), new(0f, b, 0f), new(0f, -b, 0f), new(0f, 0f, 1f), new(0f, 0f, -1f), new(a / 2f, b / 2f, 0.5f),
    ];
}
