using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>A free body's start turn (onto its velocity) cut short by a body beside it, next to a floor (docs/model.md, the axis turn).</summary>
[TestFixture]
public sealed class StartTurnCutTests
{
    /// <summary>
    /// Regression (the 300-body ball pit, body 56 at step 49: a cylinder's held axis, retried beside the floor, was cut
    /// for the bodies beside it to a part of its turn that swung its end 1.4 cm into the floor, which the whole turn
    /// cleared by 8 mm). A rigid cylinder (radius 0.15 m, half length 0.2 m) stands upright with its centre 0.21 m over a
    /// floor, 1 cm clear, and is freed by a pair contact with a ball (radius 0.1 m, centre 0.28 m along x, 3 cm clear)
    /// moving at 3 m/s along (1, 0.05): its start turn swings its axis down toward x, onto its velocity, 2.86 degrees
    /// above level. With the axis at angle phi above level the lowest point is 0.2 sin(phi) + 0.15 cos(phi) =
    /// 0.25 sin(phi + 36.87 degrees) below the centre: the whole turn leaves it 0.21 - 0.1598 = 5.02 cm clear, but any
    /// part that ends with phi between 20.27 and 85.99 degrees reaches into the floor (up to 4 cm, at phi = 53.13
    /// degrees). The ball cuts the turn inside that window; the part kept must be checked against the floor again, and
    /// so the turn stops where the floor stops it, at phi = 85.99 degrees (its axis at least 0.9975 up), out of both.
    /// </summary>
    [Test]
    public void StartTurn_StaysOutOfTheFloor_WhenABodyCutsItPartWayThroughASwingTheWholeTurnClears()
    {
        var w = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), BodyContacts = true });
        ColliderId floor = w.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        Quaternion upright = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);
        BodyId cylinder = w.CreateBody(new BodyDef { Shape = ShapeDef.Cylinder(0.15f, 0.2f), Position = new Vector3(0f, 0.21f, 0f), Orientation = upright, Style = CartoonStyle.Rigid });
        BodyId ball = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.1f), Position = new Vector3(0.28f, 0.21f, 0f), Style = CartoonStyle.Rigid });
        w.SetVelocityUnchecked(cylinder, 3f * new Vector3(1f, 0.05f, 0f));
        Assert.That(w.SignedDistance(cylinder, floor, out _), Is.EqualTo(0.01f).Within(1e-6f), "upright, 1 cm clear");
        Assert.That(w.SignedDistance(cylinder, ball), Is.EqualTo(0.03f).Within(1e-6f), "3 cm from the ball");

        w.TurnForStart(cylinder, ball);

        float skin = 0.1f * CartoonWorld.ContactTolerance;
        Assert.That(w.SignedDistance(cylinder, floor, out _), Is.GreaterThanOrEqualTo(-skin), "no deeper in the floor than unturned");
        Assert.That(w.SignedDistance(cylinder, ball), Is.GreaterThanOrEqualTo(-skin), "nor in the ball");
        Assert.That(w.HoldsAxis(cylinder), Is.True, "cut short, its axis is held");
        Vector3 axis = Vector3.Transform(Vector3.UnitX, w.GetPose(cylinder).Orientation);
        Assert.That(axis.Y, Is.GreaterThan(0.9975f), "turned no further than 85.99 degrees above level (where the floor stops it)");
    }
}
