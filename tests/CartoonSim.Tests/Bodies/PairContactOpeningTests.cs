using System;
using System.Numerics;
using CartoonSim.Colliders;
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

    [Test]
    public void OpeningPasses_GiveNoReactionToABodyHeldStill_WhenALaggingBodyStrikesIt()
    {
        // No gravity, a wall at x = 0.6 m, two events per body per step: a Figure 1 box (0.24 x 0.1 x 0.1 m, mass 0.0024)
        // thrown at 10 m/s, 0.6 rad above the x axis, bounces off the wall and lags from its take-off (step 7), then strikes
        // a ball (r 0.08 m, mass 4/3 pi 0.08^3 = 0.0021447) at rest at (0.25, 0.6 tan 0.6 + 0.3) at its own clock: the
        // ball is held still at the step's start. The ball takes the pair's exchange only, the part that leaves them
        // opening at e = sqrt(0.5 x 0.5) = 0.5: w_b (1 + e) v along its normal, w_b = m_a / (m_a + m_b) = 0.52809, v the
        // closing speed both impacts report. The box's stretched axis turning onto its new velocity closes on the ball's
        // held pose, and the opening passes give the box more to leave it; the ball once took the opposite of that too,
        // 0.22 m/s more ((-4.3558, 3.4556) m/s against (-4.1897, 3.3056)).
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, BodyContacts = true, BodyCapacity = 8, EventCapacity = 1024, MaxEventsPerBodyPerStep = 2 });
        w.AddCollider(ColliderDef.HalfSpace(new Vector3(-1f, 0f, 0f), new Vector3(0.6f, 0f, 0f)));
        BodyId box = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.12f, 0.05f, 0.05f)), Position = Vector3.Zero, Velocity = 10f * new Vector3(MathF.Cos(0.6f), MathF.Sin(0.6f), 0f), Style = CartoonStyle.Figure1 });
        BodyId ball = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.08f), Position = new Vector3(0.25f, (0.6f * MathF.Tan(0.6f)) + 0.3f, 0f), Style = CartoonStyle.Figure1 });

        CartoonEvent? struck = null;
        bool laggedBefore = false;
        for (int step = 0; step < 12 && struck is null; step++)
        {
            laggedBefore = w.IsLagging(box);
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events.ToArray())
            {
                if (e.Kind == CartoonEventKind.Impact && e.Body == ball && e.OtherBody == box)
                {
                    struck = e;
                }
            }
        }

        Assert.That(struck, Is.Not.Null, "the box strikes the ball");
        Assert.That(laggedBefore, Is.True, "the box lags as it strikes the ball, held still at the step's start");
        float wb = w.GetMass(box) / (w.GetMass(box) + w.GetMass(ball));
        Assert.That(wb, Is.EqualTo(0.52809f).Within(1e-5f));
        Vector3 expected = (wb * 1.5f * struck!.Value.Speed) * struck.Value.Normal;
        Vector3 got = w.GetMotion(ball).Velocity;
        Assert.That((got - expected).Length(), Is.LessThan(1e-4f), $"the ball leaves at {got}, the exchange alone {expected}");
    }

    /// <summary>
    /// Two rigid 0.2 x 0.8 m boxes (restitution 0, planar), 0.202 m apart centre to centre and level at their apex,
    /// meeting at 1 m/s along x. Each free pose lies along its velocity, so both stand 0.8 m wide along x and overlap at
    /// once: the pair contact pushes them apart along y, where they do not approach (restitution 0 leaves them opening at
    /// the push floor, 0.05 m/s), and they keep their 1 m/s along x (the contact is frictionless), sliding past each other.
    /// Outrun by the opening passes, their axes' swing round the apex of so slow a path threw them 5.2 m/s apart along y.
    /// By hand, at most the push floor is added, across the 1 m/s: |v_a − v_b|² ≤ 1² + (0.05 · 1.01 + 1e-4)² (the pass's
    /// margin), so the pair's kinetic energy in its centre-of-mass frame, ½ μ |v_a − v_b|², rises by no more than the push
    /// floor's ½ μ 0.0506² (gravity adds the same to both, so nothing to their difference).
    /// </summary>
    [Test]
    public void OpeningPasses_AddNoMoreThanThePushFloor_WhenTwoRigidBoxesMeetLevelAtTheirApex()
    {
        var w = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -10f, 0f), Deformation = DeformationMode.Planar, BodyContacts = true, BodyCapacity = 8, EventCapacity = 1024 });
        ShapeDef box = ShapeDef.Box(new Vector3(0.1f, 0.4f, 0.4f));
        CartoonStyle style = CartoonStyle.Rigid.WithRestitution(0f);
        BodyId a = w.CreateBody(new BodyDef { Shape = box, Position = new Vector3(-0.101f, 0f, 0f), Velocity = new Vector3(0.5f, 0f, 0f), Style = style });
        BodyId b = w.CreateBody(new BodyDef { Shape = box, Position = new Vector3(0.101f, 0f, 0f), Velocity = new Vector3(-0.5f, 0f, 0f), Style = style });
        float ma = w.GetMass(a), mb = w.GetMass(b);
        double reduced = ma * mb / (double)(ma + mb);
        const double Floor = (0.05 * 1.01) + 1e-4;
        bool met = false;
        for (int k = 0; k < 6; k++)
        {
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                met |= e.Kind == CartoonEventKind.Impact && e.Body == a && e.OtherBody == b;
            }

            Vector3 relative = w.GetMotion(a).Velocity - w.GetMotion(b).Velocity;
            Assert.That(0.5 * reduced * relative.LengthSquared(), Is.LessThanOrEqualTo(0.5 * reduced * (1.0 + (Floor * Floor)) * 1.000001), $"energy in the centre-of-mass frame, step {k}: relative velocity {relative}");
            Assert.That(w.SignedDistance(a, b), Is.GreaterThan(-1e-4f), $"apart, step {k}");
        }

        Assert.That(met, Is.True, "the two met");
    }

    /// <summary>
    /// No gravity, a wall at x = 0.6 m, planar. A soft ball (r 0.1 m, CartoonStyle.Soft, mass 4/3 pi 0.1^3 = 0.0041888) at
    /// (0.3, 0) thrown at 2 m/s, 0.8 rad above the x axis, and a Figure 1 box (0.24 x 0.1 m, mass 0.0024) 1 mm behind it along
    /// the direction 1.3 rad above the x axis, thrown along that direction at 4 m/s. They meet at once and squash against
    /// each other; in the twelfth step (to t = 0.2 s) both take off, the box strikes the wall (1.15 m/s, t = 0.1957 s) and squashes in that
    /// collision, and the ball, free and following it, meets it twice as a pair contact (1.2552 m/s closing at t = 0.1973 s,
    /// then opening at t = 0.2 s). The box is backed by the wall and kept squashing in its collision, and its squash goes on
    /// closing on the ball at some 2.6 m/s whatever the ball is given: the first opening pass holds the ball's axis and
    /// reads again, and each later pass is still outrun. By hand, no pair contact leaves them opening along its normal
    /// faster than restitution (sqrt(0.5 x 0.5) = 0.5) times the closing speed it met, or the opening it found, plus the
    /// push floor, and each of the four opening passes adds at least the push floor (1.01 x 0.05 + 1e-4 = 0.0506 m/s):
    /// 0.5 x 1.2552 + 4 x 0.0506 = 0.830 m/s (it leaves at 0.478). Each pass adding all it read, the ball was thrown off at
    /// 5.33 m/s from 3.13, opening at 2.98 m/s. (Checked by commenting out the rule that a pass still outrun after a
    /// held free axis adds only what brings the centres to that opening: this test then fails.)
    /// </summary>
    [Test]
    public void OpeningPasses_AddNoMoreThanTheOpeningAndPushFloors_WhenABodyKeptSquashingIntoAWallStillClosesAfterTheFreeAxisIsHeld()
    {
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, Deformation = DeformationMode.Planar, BodyContacts = true, BodyCapacity = 8, EventCapacity = 1024 });
        w.AddCollider(ColliderDef.HalfSpace(new Vector3(-1f, 0f, 0f), new Vector3(0.6f, 0f, 0f)));
        BodyId ball = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.1f), Position = new Vector3(0.3f, 0f, 0f), Velocity = 2f * new Vector3(MathF.Cos(0.8f), MathF.Sin(0.8f), 0f), Style = CartoonStyle.Soft });
        var along = new Vector3(MathF.Cos(1.3f), MathF.Sin(1.3f), 0f);
        BodyId box = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.12f, 0.05f, 0.05f)), Position = new Vector3(0.3f, 0f, 0f) - (0.5f * along), Velocity = 4f * along, Style = CartoonStyle.Figure1 });
        w.SetPosition(box, w.GetPose(box).Center + ((w.SignedDistance(ball, box) - 1e-3f) * along));
        for (int k = 0; k < 11; k++)
        {
            w.Step(Dt);
        }

        w.Step(Dt);

        float closing = 0f;
        Vector3 normal = default;
        int contacts = 0;
        foreach (CartoonEvent e in w.Events)
        {
            if (e.Kind == CartoonEventKind.Impact && e.Body == ball && e.OtherBody == box)
            {
                closing = MathF.Max(closing, e.Speed);
                normal = e.Normal;
                contacts++;
            }
        }

        Assert.That(closing, Is.EqualTo(1.2552f).Within(1e-3f), "the closing speed the ball's first pair contact with the box meets");
        Assert.That(contacts, Is.GreaterThanOrEqualTo(2), "pair contacts of the ball with the box in the twelfth step");
        Assert.That(w.GetMode(box), Is.EqualTo(BodyMode.Collision), "the box kept squashing in its wall collision");
        Assert.That(w.GetMode(ball), Is.EqualTo(BodyMode.FreeSpace), "the ball free");
        float opening = Vector3.Dot(w.GetMotion(ball).Velocity - w.GetMotion(box).Velocity, normal);
        Assert.That(opening, Is.LessThanOrEqualTo((0.5f * closing) + (4f * ((0.05f * 1.01f) + 1e-4f))), $"opening along the last pair contact's normal {normal}");
    }
}
