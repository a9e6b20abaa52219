using System;
using System.Numerics;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>
/// The pair contact's opening passes (docs/model.md, body–body contact): what they add to two bodies pushed apart is
/// bounded by the approach, the push floor and the shapes' own turn and stretch rate bound, and momentum is conserved.
/// </summary>
public sealed class PairContactOpeningTests
{
    private const float Dt = 1f / 60f;

    [Test]
    public void OpeningPasses_AddNoMoreThanTheShapesOwnRates_WhenTwoWideBoxesMeetLevelAtTheirApex()
    {
        // Two 0.8 m wide, 0.2 m thick boxes (axis along x, level) created 2 mm into each other, closing at 1 m/s along x,
        // both exactly at their apex under 10 m/s²: each a steep start with no window (0.5 m/s across, under g / 2 pi =
        // 1.59 m/s). Bound by hand: a rigid box (s_max = 1) has no
        // stretch, so each shape moves at most R x 16 x 2 pi = |(0.1, 0.4, 0.4)| x 100.53 = 0.5745 x 100.53 = 57.76 m/s;
        // the pair leaves at no more than the approach reversed (restitution 0 here: 0), the push floor 0.05 m/s and
        // both shapes' bound: 0.05 + 2 x 57.76 = 115.6 m/s.
        var w = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -10f, 0f), BodyContacts = true, BodyCapacity = 8, EventCapacity = 1024 });
        ShapeDef box = ShapeDef.Box(new Vector3(0.1f, 0.4f, 0.4f));
        CartoonStyle style = CartoonStyle.Rigid.WithRestitution(0f);
        BodyId a = w.CreateBody(new BodyDef { Shape = box, Position = new Vector3(-0.099f, 0f, 0f), Velocity = new Vector3(0.5f, 0f, 0f), Style = style });
        BodyId b = w.CreateBody(new BodyDef { Shape = box, Position = new Vector3(0.099f, 0f, 0f), Velocity = new Vector3(-0.5f, 0f, 0f), Style = style, Density = 3f });
        float ma = w.GetMass(a), mb = w.GetMass(b);
        Vector3 before = (ma * w.GetMotion(a).Velocity) + (mb * w.GetMotion(b).Velocity);

        w.Step(Dt);

        Vector3 va = w.GetMotion(a).Velocity, vb = w.GetMotion(b).Velocity;
        // Gravity adds (m_a + m_b) g dt to the total over the step.
        Vector3 expected = before + ((ma + mb) * Dt * new Vector3(0f, -10f, 0f));
        Vector3 after = (ma * va) + (mb * vb);
        float scale = (ma + mb) * (0.5f + (10f * Dt)) + (ma * va.Length()) + (mb * vb.Length());
        Assert.That((after - expected).Length(), Is.LessThan(1e-5f * scale), $"momentum {after} against {expected}");
        Assert.That((va - vb).Length(), Is.LessThan(115.6f), $"relative velocity {va - vb}");
        // (Both stand upright at the start of their flights, the apex decision, so they are pushed apart along the
        // vertical: 0.8 m wide, upright they overlap across.)
        Assert.That(w.SignedDistance(a, b), Is.GreaterThan(-1e-4f), "apart after the step");
    }
}
