using System;
using System.Numerics;
using System.Threading;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.Tests.Properties;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Collision;

/// <summary>
/// The root of a real impact (where the gap enters the skin) is the bisection's own, bit for bit, with fewer distance
/// evaluations: the Illinois narrowing only decides midpoints the bisection would have found plainly outside or inside.
/// </summary>
public class TimeOfImpactRootTests
{
    /// <summary>
    /// A stretched ball falling onto the plane y = <see cref="Plane"/>, its distance rounded as the half-space's is: the
    /// centre's offset from the plane rounded to float, less the stretched radius in float (a staircase of float steps
    /// near the root, as in the world).
    /// </summary>
    private struct FallPair : IToiPair
    {
        public double Height;
        public double Speed;
        public double Gravity;
        public double Plane;
        public float Radius;
        public float StretchRate;
        public int Evaluations;

        public float Distance(double tau, out Double3 point, out Vector3 normal)
        {
            Evaluations++;
            float relative = (float)(Plane - Center(tau));
            float stretch = 1f + (StretchRate * MathF.Abs((float)(Speed + (Gravity * tau))));
            float deepest = -Radius * stretch;
            // The point carries the instant it was measured at, so equal points mean the same evaluation.
            point = new Double3(tau, Plane, 0.0);
            normal = Vector3.UnitY;
            return deepest - relative;
        }

        public readonly float MaxApproach(Vector3 n, double t0, double t1) => throw new NotSupportedException("the root search does not bound motion");

        public readonly float ApproachRate(Vector3 n, double tau) => throw new NotSupportedException("the root search does not ask for rates");

        public readonly double JumpTime => double.PositiveInfinity;

        public readonly void Refine(double tau, ref Double3 point, ref Vector3 normal)
        {
        }

        public readonly float ProbeMargin => 0f;

        public readonly double Center(double t) => Height + (Speed * t) + (0.5 * Gravity * t * t);
    }

    /// <summary>A gap that reaches the skin's edge at 1 ms, then walks in and out of it every 10 us (a slow contact in float noise).</summary>
    private struct ChatterPair : IToiPair
    {
        public float Distance(double tau, out Double3 point, out Vector3 normal)
        {
            point = new Double3(tau, 0.0, 0.0);
            normal = Vector3.UnitY;
            // 1 mm above the skin at 0, reaching its edge at 1 ms; from there a 2e-8 m square wave about the edge, in first.
            double gap = 1e-3 - tau;
            if (gap <= 0.0)
            {
                gap = ((long)(tau * 1e5) % 2 == 0) ? -2e-8 : 2e-8;
            }

            return TimeOfImpact.Tolerance + (float)gap;
        }

        public readonly float MaxApproach(Vector3 n, double t0, double t1) => throw new NotSupportedException();

        public readonly float ApproachRate(Vector3 n, double tau) => throw new NotSupportedException();

        public readonly double JumpTime => double.PositiveInfinity;

        public readonly void Refine(double tau, ref Double3 point, ref Vector3 normal)
        {
        }

        public readonly float ProbeMargin => 0f;
    }

    [Test]
    public void EnterSkin_EndsWhereTheBisectionEnds_WhenABallFallsOntoAPlane()
    {
        // Falls at 0.05-30 m/s under gravity of 0-20 m/s^2 onto planes up to 20 m from the origin, from a gap above the
        // skin of 1 um to 10 mm, to a step end up to the slack deep: the search's brackets for a real impact.
        Gen<(double Gap, double Speed, double Gravity, double Plane, float Radius, float Rate, double Depth)> gen =
            from exponent in Gen.Double[-6.0, -2.0]
            from speed in Gen.Double[0.05, 30.0]
            from gravity in Gen.Double[0.0, 20.0]
            from plane in Gen.Double[-20.0, 20.0]
            from radius in Gen.Float[0.1f, 1f]
            from rate in Gen.Float[0f, 0.05f]
            from depth in Gen.Double[0.0, 1.0]
            select (Math.Pow(10.0, exponent), speed, gravity, plane, radius, rate, depth);
        long bisected = 0;
        long narrowed = 0;
        int cases = 0;
        PropertySeeds.Sample(gen, c =>
        {
            var pair = new FallPair { Speed = -c.Speed, Gravity = -c.Gravity, Plane = c.Plane, Radius = c.Radius, StretchRate = c.Rate };
            pair.Height = c.Plane + (c.Radius * (1.0 + (c.Rate * c.Speed))) + TimeOfImpact.Tolerance + c.Gap;
            // The step ends up to the slack past the edge: the time the centre falls that much further, at its speed there.
            double reach = (c.Gap + (c.Depth * TimeOfImpact.Slack)) / c.Speed;
            double hi = reach;
            float dLo = pair.Distance(0.0, out _, out _);
            float dHi = pair.Distance(hi, out Double3 pHi, out Vector3 nHi);
            if (!(dLo > TimeOfImpact.Tolerance) || dHi > TimeOfImpact.Tolerance)
            {
                // Gravity and stretch moved the edge past the step end: not a bracket of the search.
                return;
            }

            FallPair plain = pair;
            plain.Evaluations = 0;
            float dPlain = dHi;
            Double3 pPlain = pHi;
            Vector3 nPlain = nHi;
            int itPlain = 7;
            double rootPlain = TimeOfImpact.Bisect(ref plain, 0.0, hi, ref dPlain, ref pPlain, ref nPlain, ref itPlain);

            FallPair fast = pair;
            fast.Evaluations = 0;
            float dFast = dHi;
            Double3 pFast = pHi;
            Vector3 nFast = nHi;
            int itFast = 7;
            double rootFast = TimeOfImpact.EnterSkin(ref fast, 0.0, dLo, hi, ref dFast, ref pFast, ref nFast, ref itFast);
            if (rootFast != rootPlain || dFast != dPlain || pFast != pPlain || nFast != nPlain || itFast != itPlain)
            {
                throw new Exception($"narrowed {rootFast:R} (gap {dFast}, {itFast} iterations), bisected {rootPlain:R} (gap {dPlain}, {itPlain} iterations)");
            }

            Interlocked.Add(ref bisected, plain.Evaluations);
            Interlocked.Add(ref narrowed, fast.Evaluations);
            Interlocked.Increment(ref cases);
        }, count: 2000, print: c => $"gap {c.Gap:R} speed {c.Speed:R} g {c.Gravity:R} plane {c.Plane:R} radius {c.Radius:R} rate {c.Rate:R} depth {c.Depth:R}");
        // About a third of the draws have the edge moved past the step end by gravity and stretch.
        Assert.That(cases, Is.GreaterThan(1200));
        // The narrowing's claim: under 82 % of the bisection's distances over these brackets (78 % here).
        Assert.That((double)narrowed / bisected, Is.LessThan(0.82), $"{narrowed} distances narrowed against {bisected} bisected over {cases} brackets");
    }

    [Test]
    public void EnterSkin_FindsTheSkinEdge_WhenTheGapClosesAtConstantSpeed()
    {
        // A point 1 mm above the skin closing at 1 m/s on the plane y = 0: its gap is the float of a double near 1e-5 m
        // (round-off under 1e-12 m), so the gap enters the skin at 1 ms to 1e-12 s, and the end lies within the
        // bisection's 1e-11 s of it: 1 ms to 1.1e-11 s, found from a step that ends 40 um deep.
        var pair = new FallPair { Height = TimeOfImpact.Tolerance + 1e-3, Speed = -1.0 };
        float dLo = pair.Distance(0.0, out _, out _);
        float dHi = pair.Distance(1.04e-3, out Double3 pHi, out Vector3 nHi);
        int iterations = 0;
        double root = TimeOfImpact.EnterSkin(ref pair, 0.0, dLo, 1.04e-3, ref dHi, ref pHi, ref nHi, ref iterations);
        Assert.That(root, Is.EqualTo(1e-3).Within(1.1e-11));
        Assert.That(dHi, Is.LessThanOrEqualTo(TimeOfImpact.Tolerance));
        Assert.That(pHi.X, Is.EqualTo(root));
    }

    [Test]
    public void EnterSkin_EndsWithinTheSkin_WhenTheGapWalksInAndOutOfIt()
    {
        // The edge reached at 1 ms, then in and out of the skin every 10 us up to the step end at 1.3 ms: wherever the
        // narrowing lands, the end is an instant within the skin that the bisection of the step could have ended at.
        var pair = new ChatterPair();
        float dLo = pair.Distance(0.0, out _, out _);
        const double End = 1.305e-3;
        float dHi = pair.Distance(End, out Double3 pHi, out Vector3 nHi);
        int iterations = 0;
        double root = TimeOfImpact.EnterSkin(ref pair, 0.0, dLo, End, ref dHi, ref pHi, ref nHi, ref iterations);
        Assert.That(dHi, Is.LessThanOrEqualTo(TimeOfImpact.Tolerance));
        Assert.That(pair.Distance(root, out _, out _), Is.EqualTo(dHi));
        Assert.That(pHi.X, Is.EqualTo(root));
        Assert.That(root, Is.InRange(1e-3 - 6e-11, End));
    }
}
