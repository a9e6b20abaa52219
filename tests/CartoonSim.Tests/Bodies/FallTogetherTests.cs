using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>
/// Two free bodies started a few millimetres apart fall together: their free-space stretch grows about each centre as
/// they speed up and closes the gap, but their centres never close, so the meeting is no impact: both fly on undeformed,
/// neither is pushed (docs/model.md, "Decision (bodies falling together)"). Hand-built from <c>StackProperties</c> seed
/// <c>0000c3-Xy1bA</c>: the pair contact that kept them apart gave them velocity enough to outrun the stretch, and
/// threw the light sphere down at 0.58 m/s 3 ms after creation.
/// </summary>
[TestFixture]
public sealed class FallTogetherTests
{
    private const float Dt = 1f / 60f;

    private static readonly Quaternion Upright = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);

    // The seed's stack: a 0.1929 m sphere under a 0.69 x 0.88 m box, 18 times its mass, 1.76 mm above it.
    private const float Radius = 0.19290331f;
    private const float BoxHalf = 0.3452381f;
    private const float BoxWidth = 0.44186047f;
    private const float Gap = 0.0017609164f;

    /// <summary>
    /// In free space (no collider), for 0.5 s: each centre's velocity is gravity's alone, g t = -4.905 m/s (to 1e-4 m/s:
    /// nothing was exchanged), and the gap stays the rest shapes' 1.76 mm (to 1e-5 m), neither body stretched. Before,
    /// one pair contact at 3 ms pushed them apart: the sphere fell at -5.453 m/s and the box at -4.874 m/s, 0.117 m apart.
    /// </summary>
    [Test]
    public void BodiesStartedApart_FallTogetherUndeformed_WhenTheirStretchAloneClosesTheGap()
    {
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        BodyId sphere = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(Radius), Position = new Vector3(0f, 5f, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        BodyId box = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(BoxHalf, BoxWidth, BoxWidth)), Position = new Vector3(0f, 5f + Radius + Gap + BoxHalf, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        int pairEvents = 0;
        for (int k = 0; k < 30; k++)
        {
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                pairEvents += e.OtherBody.IsNull ? 0 : 1;
            }
        }

        Assert.That(pairEvents, Is.Zero, "body-body events");
        Assert.That(w.GetMotion(sphere).Velocity.Y, Is.EqualTo(-9.81f * 0.5f).Within(1e-4f), "sphere");
        Assert.That(w.GetMotion(box).Velocity.Y, Is.EqualTo(-9.81f * 0.5f).Within(1e-4f), "box");
        Assert.That(w.GetPose(sphere).Stretch, Is.EqualTo(1f), "sphere's stretch");
        Assert.That(w.GetPose(box).Stretch, Is.EqualTo(1f), "box's stretch");
        Assert.That(w.SignedDistance(box, sphere), Is.EqualTo(Gap).Within(1e-5f));
    }

    /// <summary>
    /// The seed exactly, on a platform moving at 1.0069505 m/s: the sphere, no longer thrown into the platform, lands on
    /// it at its own fall speed and the box on it; after 6 s both rest, carried, the box on the sphere within the contact
    /// skin. Before, the box met the sphere's bounce at 0.1177 s, was thrown up at 1.2 m/s (an energy gain), landed
    /// 0.35 m behind the sphere's top and fell off (0.73 m off after 8 s).
    /// </summary>
    [Test]
    public void BoxOnALightSphere_IsCarried_WhenDroppedOnAMovingPlatform()
    {
        const float Speed = 1.0069505f;
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        var platformDef = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(6f, 0.25f, 3f));
        platformDef.IsKinematic = true;
        ColliderId platform = w.AddCollider(platformDef);
        const float SphereGap = 0.0018611546f;
        BodyId sphere = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(Radius), Position = new Vector3(0f, SphereGap + Radius, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        BodyId box = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(BoxHalf, BoxWidth, BoxWidth)), Position = new Vector3(0f, SphereGap + 2f * Radius + Gap + BoxHalf, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        for (int k = 1; k <= 360; k++)
        {
            w.MoveKinematic(platform, new Vector3(Speed * k * Dt, -0.25f, 0f));
            w.Step(Dt);
        }

        Assert.That(w.GetMode(sphere), Is.EqualTo(BodyMode.Rest), "sphere");
        Assert.That(w.GetMode(box), Is.EqualTo(BodyMode.Rest), "box");
        Assert.That(w.GetMotion(box).Velocity.X, Is.EqualTo(Speed).Within(1e-4f), "box carried (the platform's velocity, from its float moves)");
        Assert.That(w.SignedDistance(box, sphere), Is.InRange(-1e-4f, 2e-3f));
    }
}
