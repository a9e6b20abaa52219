using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.Tests.Properties;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Collision;

/// <summary>
/// The search's last probe is skipped only where it could find nothing: a pair whose gap is a closed form (a ballistic
/// point above a plane, gap h0 + v t + g t²/2) gives the same result with and without a round-off margin, and the skip
/// saves the distance evaluation at the horizon.
/// </summary>
public class TimeOfImpactProbeTests
{
    /// <summary>A point above the plane y = 0 moving along y: gap h0 + v t + g t²/2, with its exact drop bound and rate.</summary>
    private struct ParabolaPair : IToiPair
    {
        public double Height;
        public double Speed;
        public double Gravity;
        public float Margin;
        public int Evaluations;

        /// <summary>An instantaneous drop of the gap just after <see cref="Jump"/> (a held axis turning onto the path); none by default.</summary>
        public double Jump;
        public double JumpDrop;

        public float Distance(double tau, out Double3 point, out Vector3 normal)
        {
            Evaluations++;
            point = default;
            normal = Vector3.UnitY;
            return (float)Gap(tau);
        }

        public readonly float MaxApproach(Vector3 n, double t0, double t1)
        {
            // The largest drop below the gap at t0 anywhere in [t0, t1]: at t1, or at the vertex if it falls inside.
            // Like the free trajectory's bound, it counts the jump only for an interval it lies strictly inside.
            double lowest = Math.Min(Motion(t0), Motion(t1));
            double vertex = Gravity != 0.0 ? -Speed / Gravity : double.NaN;
            if (vertex > t0 && vertex < t1)
            {
                lowest = Math.Min(lowest, Motion(vertex));
            }

            double jump = t0 < Jump && Jump < t1 ? JumpDrop : 0.0;
            return (float)((Math.Max(0.0, Motion(t0) - lowest) + jump) * 1.0001 + 1e-7);
        }

        public readonly float ApproachRate(Vector3 n, double tau) => (float)(Speed + Gravity * tau);

        public readonly double JumpTime => JumpDrop > 0.0 ? Jump : double.PositiveInfinity;

        public readonly void Refine(double tau, ref Double3 point, ref Vector3 normal)
        {
        }

        public readonly float ProbeMargin => Margin;

        private readonly double Motion(double t) => Height + Speed * t + 0.5 * Gravity * t * t;

        private readonly double Gap(double t) => Motion(t) - (JumpDrop > 0.0 && t > Jump ? JumpDrop : 0.0);
    }

    [Test]
    public void Search_EndsWithoutTheHorizonProbe_WhenTheBoundLeavesMoreThanTheMargin()
    {
        // Gap 1.5 m closing at 1 m/s: over 1/60 s the bound is 1/60 m (x 1.0001), so the first step takes the whole
        // horizon and leaves 1.5 - 0.01667 = 1.4833 m, far beyond the skin and the margin: Separated after one distance.
        var with = new ParabolaPair { Height = 1.5, Speed = -1.0, Margin = 1e-4f };
        var without = with;
        without.Margin = 0f;
        TimeOfImpact.Search(ref with, 1.0 / 60.0, out ToiResult a);
        TimeOfImpact.Search(ref without, 1.0 / 60.0, out ToiResult b);
        Assert.That(a.Outcome, Is.EqualTo(ToiOutcome.Separated));
        Assert.That(b.Outcome, Is.EqualTo(ToiOutcome.Separated));
        Assert.That(a.Time, Is.EqualTo(1.0 / 60.0));
        Assert.That(b.Time, Is.EqualTo(1.0 / 60.0));
        Assert.That(with.Evaluations, Is.EqualTo(1));
        Assert.That(without.Evaluations, Is.EqualTo(2));
    }

    [Test]
    public void Search_StillProbesTheHorizon_WhenTheGapLeftIsWithinTheMargin()
    {
        // The gap at the horizon is the skin (1e-5) plus 5e-5 m: inside a margin of 1e-4 m, so the probe is evaluated.
        const double Horizon = 1.0 / 60.0;
        var pair = new ParabolaPair { Height = Horizon + 6e-5, Speed = -1.0, Margin = 1e-4f };
        TimeOfImpact.Search(ref pair, Horizon, out ToiResult r);
        Assert.That(r.Outcome, Is.EqualTo(ToiOutcome.Separated));
        Assert.That(pair.Evaluations, Is.EqualTo(2));
    }

    [Test]
    public void Search_FindsTheContact_WhenThePoseJumpsIntoThePlaneAfterTheStepLandsOnTheJump()
    {
        // Gap 0.5 m, still, until the pose jumps at 1 ms and drops it by 0.6 m (0.1 m inside). The first step lands on
        // the jump (the distance there is still the pose before it); from there the bound, which cannot see the jump,
        // is 0 over the rest of the horizon: only the probe at the horizon finds the overlap, and it must be evaluated.
        var pair = new ParabolaPair { Height = 0.5, Jump = 1e-3, JumpDrop = 0.6, Margin = 1e-4f };
        TimeOfImpact.Search(ref pair, 0.03, out ToiResult r);
        Assert.That(r.Outcome, Is.EqualTo(ToiOutcome.Hit));
        Assert.That(r.Time, Is.EqualTo(1e-3).Within(1e-9));
    }

    [Test]
    public void Search_GivesTheSameResult_WithAndWithoutTheProbeMargin()
    {
        // Half the draws end the horizon within a skin or two of the plane (gap there 1e-5 + delta, delta from -4e-5
        // to 5e-4 m), where a wrong skip would report no contact or a probe would land in the skin.
        Gen<(double H, double V, double G, double Horizon)> gen =
            from v in Gen.Double[-30.0, 30.0]
            from g in Gen.Double[-20.0, 20.0]
            from horizon in Gen.Double[1e-4, 0.1]
            from near in Gen.Bool
            from h in Gen.Double[-1e-3, 2.0]
            from delta in Gen.Double[-4e-5, 5e-4]
            select (near ? TimeOfImpact.Tolerance + delta - v * horizon - 0.5 * g * horizon * horizon : h, v, g, horizon);
        int skipped = 0;
        PropertySeeds.Sample(gen, c =>
        {
            var with = new ParabolaPair { Height = c.H, Speed = c.V, Gravity = c.G, Margin = 2e-4f };
            var without = with;
            without.Margin = 0f;
            TimeOfImpact.Search(ref with, c.Horizon, out ToiResult a);
            TimeOfImpact.Search(ref without, c.Horizon, out ToiResult b);
            if (a.Outcome != b.Outcome || a.Time != b.Time || a.Separation != b.Separation || a.Point != b.Point || a.Normal != b.Normal)
            {
                throw new Exception($"with the margin {a.Outcome} at {a.Time:R} (gap {a.Separation}); without {b.Outcome} at {b.Time:R} (gap {b.Separation})");
            }

            if (with.Evaluations > without.Evaluations)
            {
                throw new Exception($"the margin added evaluations: {with.Evaluations} against {without.Evaluations}");
            }

            if (with.Evaluations < without.Evaluations)
            {
                System.Threading.Interlocked.Increment(ref skipped);
            }
        }, count: 600, print: c => $"h0 {c.H:R} v {c.V:R} g {c.G:R} horizon {c.Horizon:R}");
        // Many draws stay apart over the horizon: the skip is exercised, not vacuous.
        Assert.That(skipped, Is.GreaterThan(100));
    }
}
