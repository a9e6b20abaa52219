using System;
using System.Numerics;
using CartoonSim.Model;
using NUnit.Framework;

namespace CartoonSim.Tests.Model;

/// <summary>
/// The depth of a slow contact (docs/model.md, "Decision (the depth of a slow contact)"):
/// <c>f = min(1, v_n / v_vis)</c>, <c>s_mid' = s_top - f (s_top - s_mid)</c> with <c>s_top = min(s_in, 1)</c>, for f &lt; 1.
/// Every value below is worked out by hand for the Figure 1 style (s_max 2, s_min 0.5, k_sq 1).
/// </summary>
public class SlowContactDepthTests
{
    private static readonly CartoonStyle Figure1 = CartoonStyle.Figure1;

    [Test]
    public void SquashDepthScale_IsTheApproachOverTheVisibleSpeed_WhenSlowerThanIt()
    {
        // 0.04 / 0.36 = 0.11111.
        Assert.That(CollisionInterpolation.SquashDepthScale(0.04f, 0.36f), Is.EqualTo(0.111111f).Within(1e-6f));
    }

    [Test]
    public void SquashDepthScale_IsOne_WhenTheApproachIsVisibleOrNoVisibleSpeedIsKnown()
    {
        Assert.That(CollisionInterpolation.SquashDepthScale(0.36f, 0.36f), Is.EqualTo(1f));
        Assert.That(CollisionInterpolation.SquashDepthScale(13.8f, 0.36f), Is.EqualTo(1f));
        Assert.That(CollisionInterpolation.SquashDepthScale(0.01f, 0f), Is.EqualTo(1f));
    }

    [Test]
    public void SquashDepthScale_IsZero_WhenTheContactDoesNotClose()
    {
        Assert.That(CollisionInterpolation.SquashDepthScale(0f, 0.36f), Is.EqualTo(0f));
        Assert.That(CollisionInterpolation.SquashDepthScale(-0.2f, 0.36f), Is.EqualTo(0f));
    }

    [Test]
    public void SquashDepthScale_IsZero_WhenTheApproachIsUnderHalfTheBounceFloor()
    {
        // Steady soak world 8ICySzkokYV1: a disc handed on nanometres above the floor fell onto it at 0.198 mm/s at 30 Hz
        // and 0.231 mm/s at 144 Hz (sqrt(2 g gap)), under 0.5 mm/s: no depth at either (they were 0.198 / 246.7 =
        // 8.03e-4 and 9.36e-4).
        Assert.That(CollisionInterpolation.SquashDepthScale(1.98e-4f, 0.2467f), Is.EqualTo(0f));
        Assert.That(CollisionInterpolation.SquashDepthScale(2.31e-4f, 0.2467f), Is.EqualTo(0f));
        Assert.That(CollisionInterpolation.SquashDepthScale(5e-4f, 0.2467f), Is.EqualTo(0f));
    }

    [Test]
    public void SquashDepthScale_RampsUpToTheBounceFloor_WhenTheApproachIsJustUnderIt()
    {
        // 0.75 mm/s: 0.00075 / 0.3 = 0.0025, halfway up the ramp from 0.5 to 1 mm/s: 0.00125. From the bounce floor up the
        // approach over the visible speed, as before: 0.001 / 0.3 = 0.0033333; just under it 0.000999 / 0.3 * 0.998 =
        // 0.0033233 (continuous at both ends of the ramp).
        Assert.That(CollisionInterpolation.SquashDepthScale(7.5e-4f, 0.3f), Is.EqualTo(0.00125f).Within(1e-8f));
        Assert.That(CollisionInterpolation.SquashDepthScale(9.99e-4f, 0.3f), Is.EqualTo(0.0033233f).Within(1e-7f));
        Assert.That(CollisionInterpolation.SquashDepthScale(1e-3f, 0.3f), Is.EqualTo(0.0033333f).Within(1e-7f));
    }

    [Test]
    public void Compute_GivesARestTheSameHalves_WhenTwoApproachesDifferOnlyInRoundOff()
    {
        // The 8ICySzkokYV1 disc's style (s_max 2.1891892, s_min 0.67741936, k_sq 7), l = 0.31 m, arriving stretched to
        // s_in = 1 + 2^-10, timed at the floor 0.2467 m/s, settling (a rest). With no depth the squash half only relaxes
        // the stretch: s_mid' = 1, t_mid = pi * 0.31 * 2^-10 / (2 * 7 * 0.2467) = 2.753686e-4 s, and no stretch half, at
        // either approach. (Scaled by the approach, the squash half was 90.24 % of the rest at 0.198 mm/s and 88.98 % at
        // 0.231 mm/s: the disc's 90 degree rest turn, timed by the halves, ran 1.4 % faster at one step length.)
        var style = new CartoonStyle(0.03409091f, 2.1891892f, 0.67741936f, 0.61537015f, 7f, 0.013333334f).WithNeverRest(true);
        const float stretchIn = 1f + 1f / 1024f;
        foreach (float approach in new[] { 1.98e-4f, 2.31e-4f })
        {
            var timing = new Vector3(0f, -0.2467f, 0f);
            CollisionInterpolation c = CollisionInterpolation.Compute(timing, Vector3.Zero, 0f, 0f, stretchIn, 0.31f, style, true,
                CollisionInterpolation.SquashDepthScale(approach, 0.2467f));
            Assert.That(c.StretchMid, Is.EqualTo(1f), $"{approach} m/s");
            Assert.That(c.TimeMid, Is.EqualTo(2.753686e-4f).Within(1e-10f), $"{approach} m/s");
            Assert.That(c.TimeOut, Is.EqualTo(c.TimeMid), $"{approach} m/s");
        }
    }

    [Test]
    public void Compute_SquashesAsShallowAsTheApproach_WhenAnUndeformedBodyIsSetDownSlowly()
    {
        // s_in = 1: the paper's s_mid = 1 - 0.5 * 1 / 2 = 0.75; f = 0.04 / 0.36 = 1/9: s_mid' = 1 - 0.25 / 9 = 0.972222.
        // Timed at the floor 0.36 m/s, l = 0.66 m: t_mid = pi * 0.66 * (0.25 / 9) / (2 * 0.36) = 0.0799943 s (the
        // paper's depth took pi * 0.66 * 0.25 / 0.72 = 0.719948 s). A rest: the stretch half back to 1 is as long.
        var v = new Vector3(0f, -0.36f, 0f);
        CollisionInterpolation c = CollisionInterpolation.Compute(v, Vector3.Zero, 0f, 0f, 1f, 0.66f, Figure1, true, 0.04f / 0.36f);
        Assert.That(c.StretchMid, Is.EqualTo(0.972222f).Within(1e-6f));
        Assert.That(c.TimeMid, Is.EqualTo(0.0799943f).Within(1e-6f));
        Assert.That(c.TimeOut, Is.EqualTo(2f * 0.0799943f).Within(2e-6f));
        Assert.That(c.StretchAt(c.TimeMid), Is.EqualTo(0.972222f).Within(1e-6f));
        Assert.That(c.StretchAt(c.TimeOut), Is.EqualTo(1f));
    }

    [Test]
    public void Compute_ScalesTheDepthBelowTheUndeformedShape_WhenTheBodyArrivesStretched()
    {
        // s_in = 1.2: the paper's s_mid = 1 - 0.5 * 1.2 / 2 = 0.7; f = 0.5: s_mid' = 1 - 0.5 * 0.3 = 0.85.
        var v = new Vector3(0f, -0.36f, 0f);
        CollisionInterpolation c = CollisionInterpolation.Compute(v, Vector3.Zero, 0f, 0f, 1.2f, 0.66f, Figure1, true, 0.5f);
        Assert.That(c.StretchMid, Is.EqualTo(0.85f).Within(1e-6f));
        // t_mid = pi * 0.66 * (1.2 - 0.85) / 0.72 = 1.007928 s, over which s falls from 1.2 to 0.85.
        Assert.That(c.TimeMid, Is.EqualTo(1.007928f).Within(1e-5f));
    }

    [Test]
    public void Compute_ScalesTheDepthBelowTheIncomingStretch_WhenTheBodyArrivesSquashed()
    {
        // s_in = 0.9: the paper's s_mid = 1 - 0.5 * 0.9 / 2 = 0.775; f = 0.5: s_mid' = 0.9 - 0.5 * 0.125 = 0.8375.
        var v = new Vector3(0f, -0.36f, 0f);
        CollisionInterpolation c = CollisionInterpolation.Compute(v, Vector3.Zero, 0f, 0f, 0.9f, 0.66f, Figure1, true, 0.5f);
        Assert.That(c.StretchMid, Is.EqualTo(0.8375f).Within(1e-6f));
    }

    [Test]
    public void Compute_OnlyRelaxesTheStretch_WhenTheContactDoesNotClose()
    {
        // f = 0, s_in = 1.035: s_mid' = 1 (no squash at all); the squash half relaxes the stretch continuously over
        // t_mid = pi * 1 * 0.035 / (2 * 0.443) = 0.124104 s (halfway: 1.035 - 0.035 sin(pi/4) = 1.010251), and a rest has
        // no stretch half left.
        var v = new Vector3(0f, -0.443f, 0f);
        CollisionInterpolation c = CollisionInterpolation.Compute(v, Vector3.Zero, 0f, 0f, 1.035f, 1f, Figure1, true, 0f);
        Assert.That(c.StretchMid, Is.EqualTo(1f));
        Assert.That(c.TimeMid, Is.EqualTo(0.124104f).Within(1e-6f));
        Assert.That(c.TimeOut, Is.EqualTo(c.TimeMid));
        Assert.That(c.StretchAt(0.5f * c.TimeMid), Is.EqualTo(1.010251f).Within(1e-6f));
    }

    [Test]
    public void Compute_KeepsThePapersDepthBitForBit_WhenTheImpactIsVisible()
    {
        // The Figure 1 drop: s_in = 1.58346 (FreeSpace_MatchesFigure1_AtImpactSpeed), s_mid = 1 - 0.5 * 1.58346 / 2 = 0.604135.
        var v = new Vector3(0f, -14.0071f, 0f);
        var vOut = new Vector3(0f, 7.00355f, 0f);
        CollisionInterpolation paper = CollisionInterpolation.ComputeWithVelocityOut(v, vOut, 1.58346f, 1f, Figure1, false);
        CollisionInterpolation scaled = CollisionInterpolation.Compute(v, vOut, vOut.Length(), vOut.Length(), 1.58346f, 1f, Figure1, false, 1f);
        Assert.That(paper.StretchMid, Is.EqualTo(0.604135f).Within(1e-6f));
        Assert.That(scaled.StretchMid, Is.EqualTo(paper.StretchMid));
        Assert.That(scaled.TimeMid, Is.EqualTo(paper.TimeMid));
        Assert.That(scaled.TimeOut, Is.EqualTo(paper.TimeOut));
    }
}
