using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>
/// A style changed while a body is in a collision: the running collision keeps the squash it started with, so the body
/// may grow wider than the new style allows. The reach that decides which bodies can meet this step (the swept bounds
/// of the islands, the still reach of a body that waits) was the new style's, so a body beside the squash was never
/// paired with it and the squash went into it.
/// </summary>
[TestFixture]
public sealed class StyleChangeBodyReachTests
{
    // Planar, no gravity, a floor y = 0. Ball A (r = 0.1 m, s 0.1-2, k_str 1, k_sq 1) falls at 8 m/s, stretched to
    // s_in = 1.889, and squashes to s_mid = 1 - (1 - 0.1) 1.889 / 2 = 0.15: its half-width along the floor reaches
    // 0.1 / 0.15 = 0.667 m. Ball B (r = 0.1 m, rigid) floats still at (0.7, 0.101), its near side 0.6 m from A's centre.
    // Once A is in its collision its style becomes s 0.9-1.1 (widest scale 1.11, a reach of 0.111 m): A's swept bounds
    // (three reaches, 0.334 m, plus 1 cm of motion) and B's (0.3 m) stay apart, 0.7 m between the centres, so before
    // the fix the pair was never searched and A's squash went into B (0.47 mm at step 27, 8.06 mm at step 28). Its reach
    // now bounds the kept squash (0.667 m), the pair is searched, A queues B and B is pushed away.
    [Test]
    public void BodyReach_CoversTheKeptSquash_WhenTheStyleNarrowsMidCollision()
    {
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, Deformation = DeformationMode.Planar, BodyContacts = true, EventCapacity = 1024 });
        w.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        var deep = new CartoonStyle(0.3f, 2f, 0.1f, 1f, 1f, 0.1f);
        BodyId a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.1f), Position = new Vector3(0f, 0.6f, 0f), Velocity = new Vector3(0f, -8f, 0f), Style = deep });
        BodyId b = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.1f), Position = new Vector3(0.7f, 0.101f, 0f), Style = CartoonStyle.Rigid });
        bool changed = false, met = false;
        float narrowest = 1f;
        float closest = float.PositiveInfinity;
        for (int step = 0; step < 60; step++)
        {
            if (!changed && w.GetMode(a) == BodyMode.Collision)
            {
                w.SetStyle(a, new CartoonStyle(0.3f, 1.1f, 0.9f, 0f, 5f, 0.1f));
                changed = true;
            }

            w.Step(1f / 240f);
            foreach (CartoonEvent e in w.Events)
            {
                met |= e.Body == a && e.OtherBody == b && e.Kind is CartoonEventKind.ContactQueued or CartoonEventKind.Impact;
            }

            narrowest = MathF.Min(narrowest, w.GetPose(a).Stretch);
            float gap = w.SignedDistance(a, b);
            closest = MathF.Min(closest, gap);
            Assert.That(gap, Is.GreaterThanOrEqualTo(-1e-4f), $"A's squash in B at step {step}");
        }

        Assert.That(changed, Is.True, "A's style changed in its collision");
        Assert.That(narrowest, Is.EqualTo(0.15f).Within(2e-3f), "the collision keeps its squash, s_mid = 0.15 (0.667 m wide)");
        Assert.That(met, Is.True, "A's squash reached B");
        Assert.That(closest, Is.LessThan(1e-3f), "A touched B");
    }
}
