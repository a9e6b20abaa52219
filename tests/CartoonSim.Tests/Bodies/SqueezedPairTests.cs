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
}
