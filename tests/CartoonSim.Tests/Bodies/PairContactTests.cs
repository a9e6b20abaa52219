using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>Pairs of bodies whose time-of-impact search makes no progress: resolved as contacts, never left to stop each other.</summary>
[TestFixture]
public sealed class PairContactTests
{
    private static CartoonWorld Box24(int seed)
    {
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, BodyCapacity = 32, EventCapacity = 4096, BodyContacts = true });
        for (int axis = 0; axis < 3; axis++)
        {
            Vector3 n = Vector3.Zero;
            n[axis] = 1f;
            w.AddCollider(ColliderDef.HalfSpace(n, -4f * n));
            w.AddCollider(ColliderDef.HalfSpace(-n, 4f * n));
        }

        var random = new Random(seed);
        for (int k = 0; k < 24; k++)
        {
            var p = new Vector3(-3f + 2f * (k % 4), -3f + 2f * (k / 4 % 3), -2f + 4f * (k / 12));
            var v = new Vector3(random.NextSingle() - 0.5f, random.NextSingle() - 0.5f, random.NextSingle() - 0.5f) * 8f;
            w.CreateBody(new BodyDef { Shape = k % 3 == 0 ? ShapeDef.Box(new Vector3(0.3f, 0.25f, 0.2f)) : ShapeDef.Sphere(0.35f), Position = p, Velocity = v, Style = k % 2 == 0 ? CartoonStyle.Figure1 : CartoonStyle.LightAndRigid });
        }

        return w;
    }

    /// <summary>
    /// Regression: from step ~125 two bodies side by side (touching, neither closing nor leaving) or squashing into each
    /// other against other things stopped each other every step, so their lag grew by a step per step and a step cost
    /// seconds. A pair that makes no progress is now resolved as a contact: nobody lags more than a few steps.
    /// </summary>
    [Test]
    public void Bodies_NeverLagFar_InAZeroGravityBoxOf24()
    {
        CartoonWorld w = Box24(1);
        var bodies = new List<BodyId>();
        foreach (BodyId id in w.Bodies) bodies.Add(id);
        int bodyImpacts = 0;
        for (int step = 0; step < 600; step++)
        {
            w.Step(1f / 60f);
            foreach (CartoonEvent e in w.Events)
            {
                bodyImpacts += e.Kind == CartoonEventKind.Impact && !e.OtherBody.IsNull ? 1 : 0;
            }

            foreach (BodyId id in bodies)
            {
                Assert.That((w.Time - w.BodyClock(id)) * 60.0, Is.LessThanOrEqualTo(3.0), $"{id} at step {step}");
            }
        }

        // The bodies meet (43 impact events with the wall-backed bounce, which no longer sets off repeated re-hits).
        Assert.That(bodyImpacts, Is.GreaterThan(30));
    }

    [Test]
    public void OverlappingBodies_ArePushedApart_WithEqualAndOppositeImpulses()
    {
        // Two balls (r = 0.5 m, masses 1 and 3 by density) created 5 cm into each other along x, at rest, no gravity.
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, BodyContacts = true });
        BodyId a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.5f), Position = new Vector3(-0.475f, 0f, 0f), Style = CartoonStyle.Figure1, Density = 1f });
        BodyId b = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.5f), Position = new Vector3(0.475f, 0f, 0f), Style = CartoonStyle.Figure1, Density = 3f });
        w.Step(1f / 60f);
        Assert.That(w.SignedDistance(a, b), Is.GreaterThan(0f));
        // The pair opens at the push floor (0.05 m/s) with equal and opposite impulses: the light ball takes 3/4 of it.
        Assert.That(w.GetMotion(b).Velocity.X - w.GetMotion(a).Velocity.X, Is.EqualTo(0.05f).Within(2e-3f));
        Assert.That(w.GetMotion(a).Velocity.X, Is.LessThan(0f));
        Vector3 p = w.GetMass(a) * w.GetMotion(a).Velocity + w.GetMass(b) * w.GetMotion(b).Velocity;
        Assert.That(p.Length(), Is.LessThan(1e-5f * w.GetMass(b)));
        Assert.That(-w.GetMotion(a).Velocity.X / w.GetMotion(b).Velocity.X, Is.EqualTo(3f).Within(1e-3f));
        Assert.That(w.IsLagging(a) || w.IsLagging(b), Is.False);
    }
}
