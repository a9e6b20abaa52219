using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using NUnit.Framework;

namespace CartoonSim.Tests.Collision;

/// <summary>
/// A pair leaving contact within the touch reach is not reported touching however long the horizon: its steps, each
/// widening the gap fast, are not counted against the touch budget, while a pair that hovers, opens slower than the
/// leaving growth of its bound, or drifts off slower than the reach per leaving time still spends it.
/// </summary>
public class TimeOfImpactLeavingTests
{
    /// <summary>The pending-contact search's touch budget and reach (CartoonWorld.PendingTouchSteps, PendingTouchDistance).</summary>
    private const int TouchSteps = 64;
    private const float TouchReach = 1e-3f;

    /// <summary>
    /// A gap opening at a constant <see cref="Speed"/> from contact at world time 0, seen from local time 0 at world time
    /// <see cref="Start"/>, under a loose motion bound of <see cref="Bound"/> m/s (a collision's bound is its points'
    /// fastest motion, not the rate along the normal).
    /// </summary>
    private struct OpeningPair : IToiPair
    {
        public double Speed;
        public float Bound;
        public double Start;

        public readonly float Distance(double tau, out Double3 point, out Vector3 normal)
        {
            point = default;
            normal = Vector3.UnitY;
            return (float)(Speed * (Start + tau));
        }

        public readonly float MaxApproach(Vector3 n, double t0, double t1) => Bound * (float)(t1 - t0);

        public readonly float ApproachRate(Vector3 n, double tau) => (float)Speed;

        public readonly double JumpTime => double.PositiveInfinity;

        public readonly void Refine(double tau, ref Double3 point, ref Vector3 normal)
        {
        }

        public readonly float ProbeMargin => 0f;
    }

    [Test]
    public void Search_LeavesTheTouchReach_WhenThePairOpensOverALongHorizon()
    {
        // Steady soak world fHFEA0fiW-n1: a box taking off a hull at 1.31 m/s along its normal, the collision it flies
        // in bounded at 40 m/s. Each step is about (d + 5e-5 m) / 40 m/s and widens the gap by 1.31 / 40 of that, so
        // the 64 counted steps carried it only to 0.34 mm: over a 1/30 s frame it was reported touching, where over
        // the 0.16 ms left of a 1/240 s frame and the next frame it was not.
        var pair = new OpeningPair { Speed = 1.31, Bound = 40f };
        const double horizon = 1.0 / 30.0;
        TimeOfImpact.Search(ref pair, horizon, out ToiResult whole, TouchSteps, TouchReach);

        const double cut = 1.6398e-4;
        var first = new OpeningPair { Speed = 1.31, Bound = 40f };
        TimeOfImpact.Search(ref first, cut, out ToiResult before, TouchSteps, TouchReach);
        var second = new OpeningPair { Speed = 1.31, Bound = 40f, Start = cut };
        TimeOfImpact.Search(ref second, horizon - cut, out ToiResult after, TouchSteps, TouchReach);

        Assert.Multiple(() =>
        {
            Assert.That(whole.Outcome, Is.EqualTo(ToiOutcome.Separated));
            Assert.That(whole.Time, Is.EqualTo(horizon));
            Assert.That(before.Outcome, Is.EqualTo(ToiOutcome.Separated));
            Assert.That(after.Outcome, Is.EqualTo(ToiOutcome.Separated));
            Assert.That(after.Time, Is.EqualTo(horizon - cut));
        });
    }

    [Test]
    public void Search_StaysTouching_WhenThePairOpensSlowerThanTheLeavingGrowth()
    {
        // 1/256 of the bound: a step of 0.9 (d + 5e-5) / 40 m/s widens the gap by 0.9/256 of what bounds it, under the
        // leaving growth of 1/128: every step is counted, and the 65th ends the search touching (one iteration each).
        var pair = new OpeningPair { Speed = 40.0 / 256.0, Bound = 40f };
        TimeOfImpact.Search(ref pair, 1.0 / 30.0, out ToiResult r, TouchSteps, TouchReach);

        AssertTouchingAtTheBudget(r);
    }

    [Test]
    public void Search_StaysTouching_WhenThePairDriftsOffSlowerThanTheReachPerLeavingTime()
    {
        // 5 cm/s under a 2 m/s bound: each step widens the gap by 0.9/40 of what bounds it, above the leaving growth,
        // but at that rate the gap would take 20 ms to cross the 1 mm reach, over the leaving time of 10 ms (a surface
        // the squash drifts off and comes back to): every step is counted, and the 65th ends the search touching (it
        // would take about 137 to leave the reach).
        var pair = new OpeningPair { Speed = 0.05, Bound = 2f };
        TimeOfImpact.Search(ref pair, 1.0, out ToiResult r, TouchSteps, TouchReach);

        AssertTouchingAtTheBudget(r);
    }

    [Test]
    public void Run_TakesTheSameSteps_WhenPausedAtEveryStepWhileThePairLeaves()
    {
        // Whether the last step widened the gap is carried across a pause: a search paused before every step counts the
        // same touch steps as one run through (without it, each step after a pause would be counted: touching at the 65th).
        var whole = new OpeningPair { Speed = 1.31, Bound = 40f };
        TimeOfImpact.Search(ref whole, 1.0 / 30.0, out ToiResult once, TouchSteps, TouchReach);

        var paused = new OpeningPair { Speed = 1.31, Bound = 40f };
        ToiProgress progress = ToiProgress.From(paused.Distance(0.0, out Double3 point, out Vector3 normal), point, normal);
        ToiResult pieces;
        int runs = 0;
        while (!TimeOfImpact.Run(ref paused, 1.0 / 30.0, ref progress, out pieces, TouchSteps, TouchReach, progress.Tau))
        {
            runs++;
        }

        Assert.Multiple(() =>
        {
            Assert.That(runs, Is.GreaterThan(TouchSteps));
            Assert.That(pieces.Outcome, Is.EqualTo(once.Outcome));
            Assert.That(pieces.Time, Is.EqualTo(once.Time));
            Assert.That(pieces.Iterations, Is.EqualTo(once.Iterations));
        });
    }

    // Every step was counted: the step after the budget ends the search touching, inside the reach.
    private static void AssertTouchingAtTheBudget(ToiResult r)
    {
        Assert.Multiple(() =>
        {
            Assert.That(r.Outcome, Is.EqualTo(ToiOutcome.Touching));
            Assert.That(r.Iterations, Is.EqualTo(TouchSteps + 1));
            Assert.That(r.Separation, Is.LessThan(TouchReach));
        });
    }
}
