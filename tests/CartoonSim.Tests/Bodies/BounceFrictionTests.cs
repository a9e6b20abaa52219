using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>
/// Friction in a bounce off a body its support holds (docs/model.md, "Decision (friction in a bounce off a held
/// body)"): the bouncing body's motion along the surface, relative to the point it hits, is slowed by Coulomb friction
/// over the impact, by <c>μ (1 + e) v_n</c> (the friction impulse is at most μ times the normal impulse), never past
/// rest relative to that point; the support under the body hit takes it. Before, the bounce kept that motion whole, and a
/// body bouncing off a box carried by a moving platform landed too far behind on it to stay on it.
/// </summary>
[TestFixture]
public sealed class BounceFrictionTests
{
    private const float Dt = 1f / 60f;

    [Test]
    public void FrictionBounce_SlowsTheMotionAlongTheSurface_ByMuTimesTheNormalImpulse()
    {
        // 1 m/s along the surface, closing at 0.4 m/s, e = 0.5, mu = 0.5: slowed by 0.5 * 1.5 * 0.4 = 0.3 m/s, so
        // 0.7 m/s along it, and 0.5 * 0.4 = 0.2 m/s back off it.
        Vector3 v = CartoonWorld.FrictionBounce(new Vector3(1f, -0.4f, 0f), Vector3.UnitY, 0.4f, 0.5f, 0.5f);
        Assert.That(v.X, Is.EqualTo(0.7f).Within(1e-6f));
        Assert.That(v.Y, Is.EqualTo(0.2f).Within(1e-6f));
        Assert.That(v.Z, Is.EqualTo(0f));
    }

    [Test]
    public void FrictionBounce_StopsTheMotionAlongTheSurface_WhenFrictionCouldTakeMore()
    {
        // 0.2 m/s along a surface tilted 30 degrees, closing at 0.4 m/s: friction could take 0.3 m/s, so only 0.2 goes,
        // and the body leaves along the normal alone, at 0.2 m/s.
        var n = new Vector3(MathF.Sin(MathF.PI / 6f), MathF.Cos(MathF.PI / 6f), 0f);
        var t = new Vector3(n.Y, -n.X, 0f);
        Vector3 v = CartoonWorld.FrictionBounce(0.2f * t - 0.4f * n, n, 0.4f, 0.5f, 0.5f);
        Assert.That(Vector3.Dot(v, t), Is.EqualTo(0f).Within(1e-6f), "no motion along the surface is left");
        Assert.That(Vector3.Dot(v, n), Is.EqualTo(0.2f).Within(1e-6f));
    }

    /// <summary>
    /// A sphere (r = 0.1 m, Figure 1 style: r = 0.5, μ = 0.5) thrown at 2 m/s along a box resting on the floor lands on
    /// it from 0.1 m up, at about √(2 · 9.81 · 0.1) = 1.40 m/s, and bounces off it (the box stays at rest): it leaves at
    /// 2 − 0.5 · 1.5 · v_n ≈ 0.95 m/s along the box (2 m/s before: no friction acted in a bounce), and back up at
    /// 0.5 v_n.
    /// </summary>
    [Test]
    public void BallBouncingOffARestingBox_IsSlowedAlongIt_ByFrictionOverTheImpact()
    {
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        w.AddCollider(ColliderDef.Floor());
        // Upright: the box's principal axis (local x, its height) stands vertical.
        var upright = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);
        BodyId box = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.1f, 1.5f, 1f)), Position = new Vector3(0f, 0.101f, 0f), Style = CartoonStyle.Figure1, Orientation = upright });
        for (int k = 0; k < 60; k++)
        {
            w.Step(Dt);
        }

        Assert.That(w.GetMode(box), Is.EqualTo(BodyMode.Rest), "the box rests on the floor");
        float top = w.GetPose(box).Center.Y + 0.1f;
        BodyId ball = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.1f), Position = new Vector3(-0.6f, top + 0.1f + 0.1f, 0f), Velocity = new Vector3(2f, 0f, 0f), Style = CartoonStyle.Figure1 });
        float impact = float.NaN;
        bool left = false;
        for (int k = 0; k < 30 && !left; k++)
        {
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Body == ball && e.Kind == CartoonEventKind.Impact && e.OtherBody == box && float.IsNaN(impact))
                {
                    impact = e.Speed;
                }
                else if (e.Body == ball && e.Kind == CartoonEventKind.TakeOff && !float.IsNaN(impact))
                {
                    left = true;
                }
            }
        }

        Assert.That(impact, Is.EqualTo(MathF.Sqrt(2f * 9.81f * 0.1f)).Within(0.02f), "it lands at about sqrt(2 g h)");
        Assert.That(left, Is.True, "it bounces off the box");
        Assert.That(w.GetMode(ball), Is.EqualTo(BodyMode.FreeSpace));
        Assert.That(w.GetMode(box), Is.EqualTo(BodyMode.Rest), "the box stays at rest: its support takes the push");
        Vector3 v = w.GetMotion(ball).Velocity;
        Assert.That(v.X, Is.EqualTo(2f - 0.5f * 1.5f * impact).Within(1e-4f), "slowed by mu (1 + e) v_n along the box");
        Assert.That(v.Z, Is.EqualTo(0f).Within(1e-6f));
    }
}
