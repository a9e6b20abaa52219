using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>0h7ebbV591A1</c>: a cylinder squashing on the floor in the 1 m slot between the left wall and a floor
/// wedge's 0.3 m upright face, both queued. Its squash, turned off the vertical as it stretches, grew 0.27 mm wider
/// than the slot, and the facing pair shared the overlap: 0.136 mm in the wall and in the face's plane, though its widest
/// point toward the wedge was past the face's top end, 2.1 mm clear of the wedge. Where the pushes leave the body in a
/// face's plane facing another but clear of the face's collider, the collider's separating plane there bounds the push.
/// </summary>
public class SharedSqueezePastFaceTests
{
    [Test]
    public void CylinderSquashingInASlotBesideAWedge_StaysOutOfTheWall_WhenItsTurnedSquashOutgrowsTheSlotAboveTheWedge()
    {
        // The soak world's room: half-spaces at x = -2 and y = -2 (the others are far), and the wedge from (-1, -2) to
        // (1, -2), its upright face x = -1 up to y = -1.7.
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        ColliderId wall = scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-2f, 0f, 0f)));
        ColliderId floor = scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -2f, 0f)));
        ColliderId wedge = scene.Add(ColliderDef.ConvexHull(new[]
        {
            new Vector3(-1f, 0f, -1f), new Vector3(1f, 0f, -1f), new Vector3(-1f, 0f, 1f),
            new Vector3(1f, 0f, 1f), new Vector3(-1f, 0.3f, -1f), new Vector3(-1f, 0.3f, 1f),
        }, new Vector3(0f, -2f, 0f), Quaternion.Identity));
        // The soak world's body at t = 3.844 s, falling at 2.48 m/s onto the floor beside the wedge, its axis near upright.
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.23404256f, 0.32467592f),
            Position = new Vector3(-1.610517f, -1.6475636f, 0f),
            Velocity = new Vector3(0.23367852f, -2.4777746f, 0f),
            Orientation = Quaternion.Normalize(new Quaternion(0f, 0f, 0.73955834f, 0.6730925f)),
            Style = new CartoonStyle(0.027027028f, 1.5764706f, 0.1f, 0f, 1.2523118f, 0.6212063f),
        });

        (int colliding, int queued, float worstWall, float worstWedge) = SqueezeWatch.Step(scene.World, body, wall, wedge, 1f / 60f, 40);

        TestContext.Out.WriteLine($"colliding {colliding} queued {queued} wall {worstWall:E4} wedge {worstWedge:E4} floor {scene.World.SignedDistance(body, floor, out _):E4}");
        Assert.That(colliding, Is.GreaterThanOrEqualTo(30), "the squash on the floor is what is checked");
        Assert.That(queued, Is.EqualTo(2), "the wedge's face and the wall are queued");
        Assert.That(worstWall, Is.GreaterThan(-1e-6f), "depth in the wall");
        Assert.That(worstWedge, Is.GreaterThan(-1e-6f), "depth in the wedge");
    }
}
