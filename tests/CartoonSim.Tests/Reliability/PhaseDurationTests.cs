using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 15: k_sq sets the collision's duration (the paper's slowed time); the cap is a style parameter.</summary>
public class PhaseDurationTests
{
    private static double TimeToMaxSquash(CartoonStyle style, out double expected)
    {
        // Figure 1 ball dropped from 10 m: impact at 13.80 m/s with s_in 1.58 (Figure 1 tests), so
        // t_mid = pi l (s_in - s_mid) / (2 k_sq |v|) with l = 1 m.
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());
        world.CreateBody(new BodyDef { Position = new Vector3(0f, 10.5f, 0f), Style = style });
        double impact = double.NaN;
        expected = double.NaN;
        for (int k = 0; k < 60 * 60; k++)
        {
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact)
                {
                    impact = e.Time;
                    float sIn = CartoonSim.Model.Stretch.FreeSpace(e.Speed, style);
                    float sMid = 1f - (1f - style.MinSquash) * sIn / style.MaxStretch;
                    expected = Math.PI * 1.0 * (sIn - sMid) / (2.0 * style.SquashRate * e.Speed);
                }

                if (e.Kind == CartoonEventKind.MaxSquash)
                {
                    return e.Time - impact;
                }
            }
        }

        return double.PositiveInfinity;
    }

    [TestCase(0.2f)]
    [TestCase(0.1f)]
    [TestCase(0.05f)]
    [TestCase(0.01f)]
    public void SlowSquashRate_SlowsTheCollision_PastHalfASecond(float squashRate)
    {
        CartoonStyle style = CartoonStyle.Figure1.WithRates(0.1f, squashRate);
        double tMid = TimeToMaxSquash(style, out double expected);
        TestContext.Out.WriteLine($"k_sq {squashRate}: t_mid {tMid:F4} s (paper {expected:F4} s)");
        Assert.That(expected, Is.GreaterThan(0.5));
        Assert.That(tMid, Is.EqualTo(expected).Within(1e-3 * expected + 1e-4));
    }

    [Test]
    public void MaxPhaseDuration_CapsEachHalf_WhenTheStyleSetsIt()
    {
        CartoonStyle style = CartoonStyle.Figure1.WithRates(0.1f, 0.01f).WithMaxPhaseDuration(0.5f);
        double tMid = TimeToMaxSquash(style, out _);
        Assert.That(tMid, Is.EqualTo(0.5).Within(1e-4));
        Assert.That(CartoonStyle.Figure1.MaxPhaseDuration, Is.EqualTo(CartoonStyle.DefaultMaxPhaseDuration));
        Assert.That(CartoonStyle.Figure1.WithRestitution(0.3f).WithMaxPhaseDuration(2f).WithRestSpeed(0.1f).MaxPhaseDuration, Is.EqualTo(2f), "kept by the other With methods");
        Assert.Throws<ArgumentOutOfRangeException>(() => CartoonStyle.Figure1.WithMaxPhaseDuration(0f));
        Assert.Throws<ArgumentOutOfRangeException>(() => CartoonStyle.Figure1.WithMaxPhaseDuration(float.NaN));
    }
}
