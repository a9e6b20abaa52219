using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>
/// A body squeezed in a pair contact between the other body and a third one it touches nearly head-on is not moved by
/// its share of the push apart: the other body takes the whole push (docs/reliability.md, "A box handed between two
/// bodies nearly facing at one instant").
/// </summary>
[TestFixture]
public sealed class SqueezedPairTests
{
    private const float Dt = 1f / 60f;

    [Test]
    public void SqueezedBox_IsPushedApartFromEachBallAFewTimesAnInstant_WhenItSitsBetweenTwoBallsOnTheFloor()
    {
        // Two balls (r 0.3 m) rest on the floor 0.3 m apart at their equators; a box 0.304 m wide (Figure 1's style, so it
        // stretches thin as it falls) drops between them to the floor and is squeezed between the two, its normals to them
        // within 3 degrees of facing. On w3 the box, held by one ball sliding beside it, was pushed off it by the whole push
        // into the other's contact skin, and off that one by its mass share (0.8) back into the first: 24 pair contacts of
        // the left ball with the box at t = 0.81723 s (step 50), 100 events in that step. A pair contact that moves the
        // box only once per ball per instant, plus the hit that woke it and its search's stuck limit, is 3.
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        w.AddCollider(ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(5f, 0.25f, 5f)));
        BodyId left = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.3f), Position = new Vector3(-0.45f, 0.3f, 0f), Style = CartoonStyle.Figure1 });
        BodyId right = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.3f), Position = new Vector3(0.45f, 0.3f, 0f), Style = CartoonStyle.Figure1 });
        BodyId box = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.152f, 0.152f, 0.152f)), Position = new Vector3(0f, 0.9f, 0f), Style = CartoonStyle.Figure1 });
        int most = 0;
        string where = "";
        float deepest = 0f;
        var hits = new Dictionary<(int, int, double), int>();
        for (int k = 1; k <= 120; k++)
        {
            w.Step(Dt);
            hits.Clear();
            foreach (CartoonEvent ev in w.Events)
            {
                if (ev.Kind != CartoonEventKind.Impact || ev.OtherBody.IsNull)
                {
                    continue;
                }

                var key = (ev.Body.Index, ev.OtherBody.Index, ev.Time);
                int count = hits.TryGetValue(key, out int c) ? c + 1 : 1;
                hits[key] = count;
                if (count > most)
                {
                    most = count;
                    where = $"{ev.Body} on {ev.OtherBody} at t = {ev.Time:F6} s (step {k})";
                }
            }

            deepest = MathF.Min(deepest, MathF.Min(w.SignedDistance(box, left), w.SignedDistance(box, right)));
        }

        Assert.That(most, Is.LessThanOrEqualTo(3), where);
        Assert.That(deepest, Is.GreaterThan(-1e-4f), "the box's deepest overlap with a ball");
    }

    [Test]
    public void SqueezedPush_StopsTheOtherBodyAtItsRoom_WhenABodyBesideItIsCloserThanThePush()
    {
        // Rigid balls (r 0.1 m) without gravity: ball B at the origin overlaps ball A (centre at x = 0.19 m) by 10 mm and
        // touches ball Y behind it head-on (0.5 mm gap), so B is squeezed and takes none of the push apart. Ball X lies
        // 4 mm beyond A, 30 degrees off the push. Given the whole push (10.005 mm, to the middle of the contact skin), A
        // was carried 6 mm into X (the 200-body crowd: a ball pushed 16 mm into a ball 4 mm beside it). A is pushed only
        // its room, (4 mm - 5 um) / cos 30 deg = 4.6130 mm, and B the rest, 5.3920 mm, into Y (which then takes all of
        // that contact's push, B being squeezed against A). X and Y move away at 0.1 m/s, so neither is met again; A and
        // B leave each other at the push floor, 0.025 m/s each.
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, BodyContacts = true });
        float c30 = MathF.Cos(MathF.PI / 6f), s30 = 0.5f;
        BodyId b = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.1f), Position = Vector3.Zero, Style = CartoonStyle.Rigid });
        BodyId a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.1f), Position = new Vector3(0.19f, 0f, 0f), Style = CartoonStyle.Rigid });
        BodyId y = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.1f), Position = new Vector3(-0.2005f, 0f, 0f), Velocity = new Vector3(-0.1f, 0f, 0f), Style = CartoonStyle.Rigid });
        BodyId x = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.1f), Position = new Vector3(0.19f + 0.204f * c30, 0.204f * s30, 0f), Velocity = new Vector3(0.1f * c30, 0.1f * s30, 0f), Style = CartoonStyle.Rigid });
        w.Step(Dt);

        int hitsOnX = 0;
        foreach (CartoonEvent ev in w.Events)
        {
            hitsOnX += ev.Kind == CartoonEventKind.Impact && ev.Body == a && ev.OtherBody == x ? 1 : 0;
        }

        float room = (0.004f - 5e-6f) / c30;
        Assert.That(hitsOnX, Is.EqualTo(0), "pair contacts of A with X");
        Assert.That(w.GetMotion(a).Center.X, Is.EqualTo(0.19f + room + 0.025f * Dt).Within(1e-5f), "A: its room, then the push floor's share");
        Assert.That(w.GetMotion(b).Center.X, Is.EqualTo(-(0.010005f - room) - 0.025f * Dt).Within(1e-5f), "B: the rest of the push, then the push floor's share");
        Assert.That(w.SignedDistance(a, x), Is.GreaterThan(0f), "A stays out of X");
    }
}
