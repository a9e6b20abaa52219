using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>
/// A light body squeezed at one instant between a body landing on it and a body its support holds is backed by that
/// support: the body landing alone leaves (hand-built from <c>StackProperties</c>' carried seed <c>0000c3-Xy0-u</c>).
/// </summary>
[TestFixture]
public sealed class SqueezedStackTests
{
    private const float Dt = 1f / 60f;

    private static readonly Quaternion Upright = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);

    [Test]
    public void LightSphereBetweenBoxes_LandsInAFewEventsAStep_WhenTheStackIsDroppedOnAMovingPlatform()
    {
        // The seed's stack: box, light sphere, box, each 1-2 mm above the one below, dropped on a platform moving at 1 m/s.
        // All three land at t = 0.1295 s: the bottom box is picked up and slides, the sphere is struck down onto it and the
        // top box lands on the sphere. A clean landing reports 13 events in that step (each body's impact, hand-off and
        // take-off or slide start, and each pair hit once from each side) and a handful after; on main the sphere was
        // struck between the boxes dozens of times at that instant, each hit freeing the bottom box from its slide:
        // 195, 392 and 393 events in steps 8-10 (the bodies' budgets). 40 is three clean landings.
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        var platformDef = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(6f, 0.25f, 3f));
        platformDef.IsKinematic = true;
        ColliderId platform = w.AddCollider(platformDef);
        float y = 0.0017433433f;
        BodyId bottom = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.26530612f, 0.27535763f, 0.27535763f)), Position = new Vector3(0f, y + 0.26530612f, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        y += 2f * 0.26530612f + 0.0011745377f;
        BodyId sphere = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.15531324f), Position = new Vector3(0f, y + 0.15531324f, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        y += 2f * 0.15531324f + 0.0013580641f;
        BodyId top = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.31578946f, 0.34541765f, 0.34541765f)), Position = new Vector3(0f, y + 0.31578946f, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        int most = 0;
        int mostStep = 0;
        for (int k = 1; k <= 120; k++)
        {
            w.MoveKinematic(platform, new Vector3(k * Dt, -0.25f, 0f));
            w.Step(Dt);
            if (w.Events.Length > most)
            {
                most = w.Events.Length;
                mostStep = k;
            }
        }

        Assert.That(most, Is.LessThanOrEqualTo(40), $"events in step {mostStep}");
        // And the stack still stands: each body on the one below, within the contact skin.
        Assert.That(w.SignedDistance(sphere, bottom), Is.InRange(-1e-4f, 2e-3f), "sphere on the bottom box");
        Assert.That(w.SignedDistance(top, sphere), Is.InRange(-1e-4f, 2e-3f), "top box on the sphere");
    }
}
