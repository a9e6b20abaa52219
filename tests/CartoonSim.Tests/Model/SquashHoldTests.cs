using System.Numerics;
using CartoonSim.Model;
using NUnit.Framework;

namespace CartoonSim.Tests.Model;

/// <summary>
/// The squash's hold (docs/model.md, "Decision (the squash fills its room)"): the stretch is the larger of the paper's
/// interpolation and the hold, which starts at <c>HoldFrom</c> at local time <c>HoldStart</c> and rises at <c>HoldRate</c>
/// up to <c>HoldTop</c>. Values worked out by hand for a 0.2 m body meeting a floor at 3 m/s, <c>s_in</c> = 1,
/// <c>s_max</c> 1, <c>s_min</c> 0.2, <c>k_sq</c> 1: <c>s_mid</c> = 0.2, <c>t_mid</c> = π · 0.2 · 0.8 / (2 · 3) = 0.083776 s,
/// <c>w_in</c> = π / (2 t_mid) = 18.75 rad/s.
/// </summary>
public class SquashHoldTests
{
    private static CollisionInterpolation Bounce() => CollisionInterpolation.Compute(
        new Vector3(0f, -3f, 0f), Vector3.UnitY, 1f, 0.2f, new CartoonStyle(0.5f, 1f, 0.2f, 0f, 1f, 0.5f), toRest: false);

    [Test]
    public void StretchAt_IsThePapersStretch_WhenNothingHoldsTheSquash()
    {
        CollisionInterpolation k = Bounce();
        Assert.That(k.TimeMid, Is.EqualTo(0.0837758f).Within(1e-6f));
        // 1 - 0.8 sin(18.75 * 0.05) = 1 - 0.8 * 0.806081 = 0.355135.
        Assert.That(k.StretchAt(0.05f), Is.EqualTo(0.355135f).Within(1e-5f));
        Assert.That(k.HoldAt(0.05f), Is.EqualTo(0f));
    }

    [Test]
    public void StretchAt_FollowsTheRisingHold_WhereTheSquashWouldGoDeeper()
    {
        CollisionInterpolation k = Bounce() with { HoldFrom = 0.6f, HoldStart = 0.02f, HoldRate = 2f, HoldTop = 0.7f };
        // Before the hold binds: 1 - 0.8 sin(0.1875) = 1 - 0.8 * 0.186403 = 0.850877 (above 0.6).
        Assert.That(k.StretchAt(0.01f), Is.EqualTo(0.850877f).Within(1e-5f));
        // At 0.05 s: the hold 0.6 + 2 * 0.03 = 0.66 is above the paper's 0.355135.
        Assert.That(k.StretchAt(0.05f), Is.EqualTo(0.66f).Within(1e-6f));
        // At 0.08 s the hold has reached its top: min(0.6 + 2 * 0.06, 0.7) = 0.7.
        Assert.That(k.StretchAt(0.08f), Is.EqualTo(0.7f).Within(1e-6f));
    }

    [Test]
    public void StretchAt_LeavesTheHold_WhenTheStretchHalfRisesPastIt()
    {
        CollisionInterpolation k = Bounce() with { HoldFrom = 0.6f, HoldStart = 0.02f };
        // The stretch half, timed by |v_out| = 0.5 * 3 = 1.5 m/s: pi * 0.2 * 0.8 / (2 * 1.5) = 0.167552 s, w_out = 9.375
        // rad/s, s = 1 - 0.8 cos(w_out t'). At maximum squash the hold 0.6 stands for s_mid = 0.2; the stretch passes it
        // where cos(w_out t') = 0.5, t' = (pi / 3) / 9.375 = 0.111701 s; at t' = 0.12 s it is 1 - 0.8 cos(1.125) =
        // 1 - 0.8 * 0.431177 = 0.655058, and the collision ends on s_out = 1.
        Assert.That(k.TimeOut - k.TimeMid, Is.EqualTo(0.167552f).Within(1e-5f));
        Assert.That(k.StretchAt(k.TimeMid), Is.EqualTo(0.6f));
        Assert.That(k.StretchAt(k.TimeMid + 0.11f), Is.EqualTo(0.6f));
        Assert.That(k.StretchAt(k.TimeMid + 0.12f), Is.EqualTo(0.655058f).Within(1e-5f));
        Assert.That(k.StretchAt(k.TimeOut), Is.EqualTo(1f));
    }
}
