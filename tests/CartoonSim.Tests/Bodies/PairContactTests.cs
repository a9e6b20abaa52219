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

        // The scene must keep its bodies meeting. How often is a property of one chaotic run: seeds 1, 2, 3 gave 123, 127,
        // 43 body impacts in 600 steps before the take-off lift ended one reach from the plane, 51, 107, 44 after (the
        // same motion up to rounding, re-based at other instants); the lag above is what this test is about.
        Assert.That(bodyImpacts, Is.GreaterThan(40));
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
    /// <summary>
    /// Regression (the billiards break): a pair contact between a ball resting on the floor and a neighbour a little
    /// higher (by its squash) pushed the resting ball at about 3.9 m/s along a normal tilted 5.7 degrees into the floor
    /// (too shallow for the floor to back it), so at 0.39 m/s into the floor, and the floor bounced it back up at
    /// 0.39 m/s: a break set rack balls hopping and spent their momentum on it. The floor now takes the part of the push
    /// into it: the ball moves along the floor and never rises.
    /// </summary>
    [Test]
    public void PairContact_PushesABallAlongTheFloor_WhenItsNormalTiltsIntoTheFloor()
    {
        const float r = 0.06f;
        var style = new CartoonStyle(0.95f, 1.3f, 0.6f, 0.05f, 2f, 0.05f).WithRolling(true);
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        w.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        // B 2 mm into A, its centre along a line tilted by asin(0.095) above A's, moving at 4 m/s along +x into A.
        float d = 2f * r - 0.002f;
        const float sin = 0.095f;
        float cos = MathF.Sqrt(1f - sin * sin);
        BodyId a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(0f, r, 0f), Style = style });
        BodyId b = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(-d * cos, r + d * sin, 0f), Velocity = new Vector3(4f, 0f, 0f), Style = style });
        float rising = float.NegativeInfinity, farthest = 0f;
        for (int step = 0; step < 20; step++)
        {
            w.Step(1f / 60f);
            rising = MathF.Max(rising, w.GetMotion(a).Velocity.Y);
            farthest = MathF.Max(farthest, w.GetPose(a).Center.X);
        }

        Assert.That(rising, Is.LessThanOrEqualTo(1e-3f), "the ball pushed into the floor does not bounce off it (m/s up)");
        Assert.That(farthest, Is.GreaterThan(0.5f), "the push moves it along the floor (about 4 m/s for a third of a second)");
    }
}
