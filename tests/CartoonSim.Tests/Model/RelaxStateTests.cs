using CartoonSim.World;
using NUnit.Framework;

namespace CartoonSim.Tests.Model;

/// <summary>
/// The freed squash's relax (docs/model.md, "Decision (freed squash)"): s = s_0 + w (s(|v|) - s_0), w the smoothstep
/// 3u^2 - 2u^3 of u = t / T, checked against values worked out by hand.
/// </summary>
public class RelaxStateTests
{
    [TestCase(0.0, 0f)]
    [TestCase(0.01, 0.028f)] // u = 0.1: 0.03 - 0.002
    [TestCase(0.025, 0.15625f)] // u = 0.25: 0.1875 - 0.03125
    [TestCase(0.05, 0.5f)] // u = 0.5: 0.75 - 0.25
    [TestCase(0.075, 0.84375f)] // u = 0.75: 1.6875 - 0.84375
    [TestCase(0.1, 1f)]
    public void Weight_IsTheSmoothstepOfTheElapsedFraction_WhenWithinTheRelax(double elapsed, float expected)
    {
        Assert.That(RelaxState.Weight(elapsed, 0.1f), Is.EqualTo(expected).Within(1e-6f));
    }

    [TestCase(-0.5)]
    [TestCase(-1e-9)]
    public void Weight_IsZero_BeforeTheRelaxStarts(double elapsed)
    {
        Assert.That(RelaxState.Weight(elapsed, 0.1f), Is.EqualTo(0f));
    }

    [TestCase(0.1000001)]
    [TestCase(3.0)]
    public void Weight_IsOne_OnceTheRelaxHasRunItsCourse(double elapsed)
    {
        Assert.That(RelaxState.Weight(elapsed, 0.1f), Is.EqualTo(1f));
    }

    [Test]
    public void Weight_RisesAtMostOnePointFiveOverTheDuration_AtItsSteepest()
    {
        // dw/du = 6u(1 - u), 1.5 at u = 0.5: over T = 0.1 s a central difference there reads 15 per second.
        const double H = 1e-4;
        float slope = (float)((RelaxState.Weight(0.05 + H, 0.1f) - RelaxState.Weight(0.05 - H, 0.1f)) / (2 * H));
        Assert.That(slope, Is.EqualTo(15f).Within(0.01f));
    }

    [Test]
    public void StretchAt_BlendsFromTheSquashToTheFreeStretch_ByTheWeight()
    {
        // A squash cut short at s_0 = 0.7 (t = 2 s), relaxing over 0.1 s to a free stretch of 1.1: a quarter of the way in
        // (t = 2.025 s) w = 0.15625, s = 0.7 + 0.15625 x 0.4 = 0.7625; at the end the free stretch exactly.
        var relax = new RelaxState { Active = true, Start = 2.0, Duration = 0.1f, From = 0.7f };
        Assert.Multiple(() =>
        {
            Assert.That(relax.StretchAt(2.0, 1.1f), Is.EqualTo(0.7f).Within(1e-6f));
            Assert.That(relax.StretchAt(2.025, 1.1f), Is.EqualTo(0.7625f).Within(1e-5f));
            Assert.That(relax.StretchAt(2.05, 1.1f), Is.EqualTo(0.9f).Within(1e-5f));
            Assert.That(relax.StretchAt(2.1, 1.1f), Is.EqualTo(1.1f));
            Assert.That(relax.End, Is.EqualTo(2.1).Within(1e-7));
        });
    }
}
