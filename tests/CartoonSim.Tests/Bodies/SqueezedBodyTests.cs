using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>
/// A light body between a body its collider holds and a body landing on it is squeezed: the hit cannot drive it into
/// the body under it, so it stops against that body and the one landing bounces off it as off its backing, with the
/// pair's restitution (docs/model.md, "Decision (squeezed against a backed body)"). Hand-built from
/// <c>StackProperties</c> carried seed <c>0000c3-Xy0-u</c>: shared by inverse mass, each pair contact pushed the light
/// sphere back into the box under it and the next pushed it out alone, over and over at one instant, and the box on top,
/// which came in at 1.27 m/s, was thrown back up at up to 1.07 m/s.
/// </summary>
[TestFixture]
public sealed class SqueezedBodyTests
{
    private const float Dt = 1f / 60f;

    private static readonly Quaternion Upright = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);

    /// <summary>
    /// A platform moving at 1 m/s; a 0.53 m box, a 0.155 m sphere (a tenth of its mass) and a 0.63 m box on top, each
    /// started 1-2 mm above the one below, at rest. They fall together; the bottom box lands, and as it squashes the
    /// sphere and the top box meet it at one instant (t_i = 0.1295 s) while the top box falls at g t_i = 1.2705 m/s. The
    /// sphere, squeezed against the bottom box (which the platform backs), stops against it, and the top box leaves at no
    /// more than e g t_i = 0.5 x 1.2705 = 0.6353 m/s, by hand (e = 0.5, Figure 1's restitution for both): its velocity
    /// at every step end after is under that. Before, it was at 1.07 m/s up at 0.167 s (the one instant took 400 events
    /// a step, the island's budget, for two steps); now no step has more than 40.
    /// </summary>
    [Test]
    public void TopBox_BouncesOffTheSqueezedSphereWithThePairsRestitution_WhenItLandsOnTheStackOnAMovingPlatform()
    {
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        var platformDef = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(6f, 0.25f, 3f));
        platformDef.IsKinematic = true;
        ColliderId platform = w.AddCollider(platformDef);
        float y = 1.7433433e-3f;
        w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.26530612f, 0.27535763f, 0.27535763f)), Position = new Vector3(0f, y + 0.26530612f, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        y += 2f * 0.26530612f + 1.1745377e-3f;
        w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.15531324f), Position = new Vector3(0f, y + 0.15531324f, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        y += 2f * 0.15531324f + 1.3580641e-3f;
        BodyId top = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.31578946f, 0.34541765f, 0.34541765f)), Position = new Vector3(0f, y + 0.31578946f, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        float fastestUp = 0f;
        int mostEvents = 0;
        for (int k = 1; k <= 30; k++)
        {
            w.MoveKinematic(platform, new Vector3(k * Dt, -0.25f, 0f));
            w.Step(Dt);
            mostEvents = Math.Max(mostEvents, w.Events.Length);
            if (k * Dt > 0.1295f)
            {
                fastestUp = MathF.Max(fastestUp, w.GetMotion(top).Velocity.Y);
            }
        }

        Assert.That(fastestUp, Is.LessThan(0.5f * 9.81f * 0.1295f), "the top box's rebound");
        Assert.That(mostEvents, Is.LessThanOrEqualTo(40), "events in a step");
    }
}
