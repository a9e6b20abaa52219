using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>
/// Two free bodies that meet in the air squash against the plane through their contact, which moves with the pair's
/// centre of mass; their push on each other cannot change that centre's motion, so it falls under gravity through the
/// squash as it does before and after (docs/model.md, "Decision (the plane of a pair falls)"). Hand-built from
/// <c>StackProperties</c> carried seeds <c>0000c3-Xy15x</c> and <c>Xy13w</c>: held at the impact's velocity with gravity
/// off, a light sphere squashing on a box above a sphere rode its plane up for 0.57 s while the box fell away under it
/// and was carried off by the platform, and it landed behind.
/// </summary>
[TestFixture]
public sealed class PairFallTests
{
    private const float Dt = 1f / 60f;

    /// <summary>
    /// No collider: a 0.3 m sphere of mass 2 rising at 1.5 m/s meets a 0.15 m sphere of mass 1 falling at 1.5 m/s 0.3 m
    /// above it. The pair's centre of mass moves at 0.5 m/s at the start, so at the impact (time t_i) at
    /// v_cm = 0.5 - 9.81 t_i; the light sphere comes in at -2 m/s relative to it and leaves at +1 m/s (e = 0.5). Leaving at
    /// the end of its squash (time T) off the plane that fell with the centre of mass, it moves at
    /// v_cm + 9.81 (t_i - T) + 1 = 1.5 - 9.81 T, by hand (to 1e-4 m/s). Before, the plane held v_cm: it left at
    /// 1.5 - 9.81 t_i = 0.6735 m/s, rising, where the centre of mass it left had fallen 2.79 m/s slower since.
    /// </summary>
    [Test]
    public void LightSphere_LeavesWithThePairsFallingCentreOfMass_WhenItsSquashInTheAirEnds()
    {
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.3f), Mass = 2f, Position = new Vector3(0f, 0f, 0f), Velocity = new Vector3(0f, 1.5f, 0f), Style = CartoonStyle.Figure1 });
        BodyId upper = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.15f), Mass = 1f, Position = new Vector3(0f, 0.75f, 0f), Velocity = new Vector3(0f, -1.5f, 0f), Style = CartoonStyle.Figure1 });
        double impact = double.NaN;
        double takeOff = double.NaN;
        float speed = float.NaN;
        for (int k = 0; k < 60 && double.IsNaN(takeOff); k++)
        {
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Body == upper && e.Kind == CartoonEventKind.Impact && double.IsNaN(impact))
                {
                    impact = e.Time;
                    Assert.That(e.Speed, Is.EqualTo(3f).Within(1e-4f), "closing speed");
                }

                if (e.Body == upper && e.Kind == CartoonEventKind.TakeOff && !e.OtherBody.IsNull)
                {
                    takeOff = e.Time;
                    speed = e.Speed;
                }
            }
        }

        Assert.That(double.IsNaN(impact), Is.False, "an impact");
        Assert.That(takeOff - impact, Is.GreaterThan(0.1), "a squash played");
        Assert.That(speed, Is.EqualTo(MathF.Abs(1.5f - 9.81f * (float)takeOff)).Within(1e-4f), "take-off speed");
    }

    /// <summary>
    /// Regression (the 300-body ball pit, step 60: a ball carried 0.6 m through the floor by the falling plane of a pair
    /// whose other ball had left). The sphere pair of the test above, the light one 0.2 m to the side, over a floor 0.7 m
    /// below the heavy one: they meet in the air (normal n, closing speed c), the light one's squash ends first and it
    /// leaves sideways, and the heavy one, still squashing against their falling plane, reaches the floor and queues it.
    /// It is freed there (nothing is left behind the plane), so along the floor it moves only as the exchange sent it:
    /// (1 + e) c / 3 |n_x| (e = 0.5; its share m_B / (m_A + m_B) = 1/3 of the relative velocity; 0.661 m/s here), and
    /// its centre moves along x no further than that speed carries it to t = 0.65 s. Before, the plane kept falling into
    /// the floor and the push out of the queued floor slid the ball along it, 1.9 m by then, leaving at 8.3 m/s.
    /// </summary>
    [Test]
    public void HeavySphere_IsFreedAtTheFloor_WhenItsPartnerHasLeftTheirFallingPlane()
    {
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        w.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -0.7f, 0f)));
        BodyId heavy = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.3f), Mass = 2f, Position = Vector3.Zero, Velocity = new Vector3(0f, 1.5f, 0f), Style = CartoonStyle.Figure1 });
        BodyId light = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.15f), Mass = 1f, Position = new Vector3(0.2f, 0.75f, 0f), Velocity = new Vector3(0f, -1.5f, 0f), Style = CartoonStyle.Figure1 });
        double impact = double.NaN;
        float along = float.NaN;
        double lightLeft = double.NaN;
        double queued = double.NaN;
        double freed = double.NaN;
        for (int k = 0; k < 39; k++)
        {
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Body == heavy && e.Kind == CartoonEventKind.Impact && e.OtherBody == light && double.IsNaN(impact))
                {
                    impact = e.Time;
                    along = 1.5f * e.Speed / 3f * MathF.Abs(e.Normal.X);
                }

                if (e.Body == light && e.Kind == CartoonEventKind.TakeOff && e.OtherBody == heavy)
                {
                    lightLeft = e.Time;
                }

                if (e.Body == heavy && e.Kind == CartoonEventKind.ContactQueued && !e.Collider.IsNull && double.IsNaN(queued))
                {
                    queued = e.Time;
                }

                if (e.Body == heavy && e.Kind == CartoonEventKind.TakeOff && e.OtherBody.IsNull && e.Collider.IsNull && double.IsNaN(freed))
                {
                    freed = e.Time;
                }
            }
        }

        Assert.That(lightLeft, Is.GreaterThan(impact), "the light sphere leaves first");
        Assert.That(queued, Is.GreaterThan(lightLeft), "the heavy one reaches the floor after");
        Assert.That(freed, Is.EqualTo(queued), "freed where it queues the floor");
        Assert.That(along, Is.EqualTo(0.6611f).Within(1e-3f), "the exchange's speed along the floor, by hand");
        Assert.That(MathF.Abs(w.GetMotion(heavy).Center.X), Is.LessThanOrEqualTo(along * (float)(w.Time - impact)), "moved along the floor");
    }
}
