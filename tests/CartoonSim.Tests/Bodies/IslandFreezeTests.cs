using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

[TestFixture]
public sealed class IslandFreezeTests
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

        Assert.That(bodyImpacts, Is.GreaterThan(100));
    }
}
