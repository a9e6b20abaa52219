using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>ecHcL43v4pJ1</c>: a box created in a slope box beside an upright box turns in a 2.7 s collision on the
/// slope, pushed out of the upright box's queued corner up over its top; a diamond hull's bottom vertex hangs above the
/// slope, and once queued, its plane (the box's top face through the vertex) faced the corner's 179 degrees off: the
/// push out of the corner carried the box into the diamond's plane, 0.77 m to the right of the diamond and more than 5 cm
/// clear of it, and the two planes shared the overlap, 3.5-17.5 mm in the upright box. A plane the push carries the body
/// into, squeezed against a facing one, is replaced by its collider's separating plane there when the body is clear of
/// that collider, as one it was already in.
/// </summary>
public class SqueezedIntoClearPlaneTests
{
    [Test]
    public void BoxTurningOnASlopeUnderADiamond_StaysOutOfTheCornerItIsPushedOver_WhenThePushCarriesItIntoTheDiamondsPlane()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -3.5254605f, 0f)));
        ColliderId diamond = scene.Add(ColliderDef.ConvexHull(new[]
        {
            new Vector3(0.14689419f, 0f, 0f), new Vector3(-0.14689419f, 0f, 0f), new Vector3(0f, 0.7226301f, 0f),
            new Vector3(0f, -0.7226301f, 0f), new Vector3(0f, 0f, 1f), new Vector3(0f, 0f, -1f), new Vector3(0.07344709f, 0.36131504f, 0.5f),
        }, new Vector3(-0.36723545f, 1.8786619f, 0f), Quaternion.Identity));
        // The upright box (its top-left corner at (0.448, 0.661)) and the slope: a box turned -28 degrees, its top face's
        // normal (0.470, 0.882), running down into the upright box's left face.
        ColliderId upright = scene.Add(ColliderDef.Box(new Vector3(1.0683213f, -0.15802756f, 0f), new Vector3(0.6204811f, 0.81881666f, 1f), new Quaternion(0f, 0f, 3.5874483E-12f, 1f)));
        ColliderId slope = scene.Add(ColliderDef.Box(new Vector3(0f, -0.20339195f, 0f), new Vector3(0.5651627f, 0.44091693f, 1f), new Quaternion(0f, 0f, -0.24246095f, 0.97016114f)));
        // The soak world's body 2, created still at the origin inside the slope box (its 1e-33 turn picks the way the
        // collision turns it: upright onto the slope, its long side down).
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.39390793f, 0.3274853f, 0.36363637f)),
            Position = new Vector3(-1.4440539E-06f, 0f, 0f),
            Orientation = new Quaternion(0f, 0f, 8.445244E-34f, 1f),
            Style = new CartoonStyle(0f, 1.7808219f, 1f, 0.14285715f, 2.554054f, 1.8666667f),
        });

        (int colliding, int queued, float worstUpright, float worstDiamond) = SqueezeWatch.Step(scene.World, body, upright, diamond, 1f / 30f, 76);

        TestContext.Out.WriteLine($"colliding {colliding} queued {queued} upright {worstUpright:E4} diamond {worstDiamond:E4} slope {scene.World.SignedDistance(body, slope, out _):E4} mode {scene.World.GetMode(body)}");
        Assert.That(colliding, Is.GreaterThanOrEqualTo(70), "the long collision on the slope is what is checked");
        Assert.That(queued, Is.EqualTo(2), "the upright box's corner and the diamond's vertex are queued");
        Assert.That(worstUpright, Is.GreaterThan(-1e-6f), "depth in the upright box");
        Assert.That(worstDiamond, Is.GreaterThan(-1e-6f), "depth in the diamond");
    }
}
