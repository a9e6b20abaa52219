using System.Numerics;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>
/// Friction in the centre-of-mass exchange between two free bodies (docs/model.md, "Decision (friction in the
/// centre-of-mass exchange)"): their relative motion along the surface is slowed by Coulomb friction over the impact, by
/// <c>μ (1 + e) v_n</c> (μ the geometric mean of the two styles' frictions, <c>v_n</c> the closing speed), never past
/// zero, shared by inverse mass so momentum is conserved. Before, the exchange kept each body's motion along the
/// surface whole (the paper's rule, as off a moving collider).
/// </summary>
[TestFixture]
public sealed class PairExchangeFrictionTests
{
    private const float Dt = 1f / 60f;

    /// <summary>
    /// Two equal rigid spheres (r = 0.1 m, e = 0.5, μ = 0.1) in zero gravity meet head on along x at t = 0.1 s, their
    /// centres level then: A at 1 m/s along x and 0.4 m/s along y, B at 1 m/s back along x. Closing at 2 m/s along the
    /// normal x; the centre of mass moves at (0, 0.2) m/s. Each leaves at 0.5 m/s along x (reversed and halved). Along y
    /// the relative 0.4 m/s is slowed by 0.1 · 1.5 · 2 = 0.3 m/s to 0.1 m/s, shared equally: A at 0.2 + 0.05 = 0.25 m/s,
    /// B at 0.2 − 0.05 = 0.15 m/s (without friction: A 0.4, B 0). The search's normal is x to 1e-4 rad (its part along y
    /// carries 1.5 m/s · 1e-4 of the normal impulse into y), hence 2e-4 m/s.
    /// </summary>
    [Test]
    public void PairExchange_SlowsTheRelativeMotionAlongTheSurface_ByMuTimesTheNormalImpulse()
    {
        (Vector3 va, Vector3 vb) = HeadOn(0.1f);
        Assert.That(va.X, Is.EqualTo(-0.5f).Within(1e-4f));
        Assert.That(va.Y, Is.EqualTo(0.25f).Within(2e-4f));
        Assert.That(vb.X, Is.EqualTo(0.5f).Within(1e-4f));
        Assert.That(vb.Y, Is.EqualTo(0.15f).Within(2e-4f));
    }

    /// <summary>
    /// The same meeting with μ = 0.5: friction could take 0.5 · 1.5 · 2 = 1.5 m/s of the relative 0.4 m/s along y, so it
    /// takes all of it and no more: both leave at the centre of mass's 0.2 m/s along y (to 2e-4 m/s, as above).
    /// </summary>
    [Test]
    public void PairExchange_StopsTheRelativeMotionAlongTheSurface_WhenFrictionCouldTakeMore()
    {
        (Vector3 va, Vector3 vb) = HeadOn(0.5f);
        Assert.That(va.X, Is.EqualTo(-0.5f).Within(1e-4f));
        Assert.That(va.Y, Is.EqualTo(0.2f).Within(2e-4f));
        Assert.That(vb.X, Is.EqualTo(0.5f).Within(1e-4f));
        Assert.That(vb.Y, Is.EqualTo(0.2f).Within(2e-4f));
    }

    private static (Vector3 A, Vector3 B) HeadOn(float mu)
    {
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, BodyContacts = true });
        CartoonStyle style = CartoonStyle.Rigid.WithRestitution(0.5f).WithFriction(mu);
        // A starts 0.04 m low so that at the meeting (t = 0.1 s, the gap of 0.2 m closed at 2 m/s) both centres are at y = 0.
        BodyId a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.1f), Position = new Vector3(-0.2f, -0.04f, 0f), Velocity = new Vector3(1f, 0.4f, 0f), Style = style });
        BodyId b = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.1f), Position = new Vector3(0.2f, 0f, 0f), Velocity = new Vector3(-1f, 0f, 0f), Style = style });
        bool met = false;
        for (int k = 0; k < 60; k++)
        {
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Kind == CartoonEventKind.Impact && e.Body == a && e.OtherBody == b)
                {
                    met = true;
                    Assert.That(e.Time, Is.EqualTo(0.1).Within(1e-4), "they meet at t = 0.1 s");
                    Assert.That(e.Normal.X, Is.EqualTo(-1f).Within(1e-4f), "head on along x");
                    Assert.That(e.Speed, Is.EqualTo(2f).Within(1e-4f), "closing at 2 m/s");
                }
            }
        }

        Assert.That(met, Is.True, "the two met");
        Assert.That(w.GetMode(a), Is.EqualTo(BodyMode.FreeSpace), "A has left");
        Assert.That(w.GetMode(b), Is.EqualTo(BodyMode.FreeSpace), "B has left");
        return (w.GetMotion(a).Velocity, w.GetMotion(b).Velocity);
    }
}
