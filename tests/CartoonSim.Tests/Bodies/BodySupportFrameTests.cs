using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

[TestFixture]
public sealed class BodySupportFrameTests
{
    /// <summary>
    /// Regression (the 200-body crowd, body 190 at step 86): a ball squashing on a resting ball is posed in that ball's
    /// frame. A third ball hits the one under it, which wakes, stretched along its new velocity and turned onto it at
    /// once; the frame read from that pose swung the squashing ball 29 cm round it in one step, into the ball that had hit
    /// it (20 cm deep, in the crowd 26 cm down into the floor within 49 us). Across the event the frame now keeps its
    /// place and turn, and a support that leaves leaves the squash against a still frame where it was.
    /// </summary>
    [Test]
    public void SquashingBody_StaysWhereItWas_WhenTheBodyUnderItIsWokenByAHit()
    {
        var w = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), BodyContacts = true });
        ColliderId floor = w.AddCollider(ColliderDef.Floor());
        const float r = 0.12f;
        BodyId a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(0f, r + 1e-3f, 0f), Style = CartoonStyle.Figure1 });
        for (int k = 0; k < 90; k++)
        {
            w.Step(1f / 60f);
        }

        Assert.That(w.GetMode(a), Is.EqualTo(BodyMode.Rest), "ball A rests on the floor");
        Vector3 under = w.GetPose(a).Center;
        // B lands on A at 2 m/s, 5 cm off its top, and squashes against it; two steps later C hits A from the side at 3 m/s.
        BodyId b = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = under + new Vector3(0.05f, 2f * r + 0.03f, 0f), Velocity = new Vector3(0f, -2f, 0f), Style = CartoonStyle.Figure1 });
        BodyId c = default;
        Vector3 last = w.GetPose(b).Center;
        float fastest = 0f, deepest = 0f;
        bool wokenUnderSquash = false;
        for (int step = 0; step < 40; step++)
        {
            if (step == 2)
            {
                c = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = under + new Vector3(-2f * r - 0.03f, 0.02f, 0f), Velocity = new Vector3(3f, 0f, 0f), Style = CartoonStyle.Figure1 });
            }

            BodyMode before = w.GetMode(b);
            w.Step(1f / 60f);
            foreach (CartoonEvent e in w.Events)
            {
                wokenUnderSquash |= e.Kind == CartoonEventKind.WokeUp && e.Body == a && before == BodyMode.Collision;
            }

            Vector3 p = w.GetPose(b).Center;
            fastest = MathF.Max(fastest, (p - last).Length());
            last = p;
            deepest = MathF.Min(deepest, MathF.Min(w.SignedDistance(b, floor, out _), w.SignedDistance(a, b)));
            if (!c.IsNull)
            {
                deepest = MathF.Min(deepest, MathF.Min(w.SignedDistance(b, c), w.SignedDistance(a, c)));
            }
        }

        Assert.That(wokenUnderSquash, Is.True, "C wakes A while B squashes on it");
        // B falls and bounces at about 2 m/s: 3.3 cm in a 1/60 s step.
        Assert.That(fastest, Is.LessThan(0.04f), "B's centre moves no further in a step than its speed carries it");
        Assert.That(deepest, Is.GreaterThan(-1e-4f), "no ball reaches into another or into the floor");
    }
}
