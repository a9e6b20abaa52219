using System;
using System.Numerics;
using CartoonSim.Geometry;

namespace CartoonSim.Collision;

/// <summary>What a time-of-impact search proved.</summary>
internal enum ToiOutcome : byte
{
    /// <summary>No contact within the horizon (proved by the motion bounds).</summary>
    Separated = 0,
    /// <summary>A closing contact at <see cref="ToiResult.Time"/>.</summary>
    Hit = 1,
    /// <summary>
    /// The search ran out of iterations: the pair is proved apart until <see cref="ToiResult.Time"/> and nothing is known
    /// beyond; the body must stop there (it continues next step). Never reported as "no impact".
    /// </summary>
    Stalled = 2,
    /// <summary>
    /// The pair was still within the contact skin (or, where the caller asks, its slack), neither closing nor proved to
    /// leave it, when the search's touch budget ran out: touching at <see cref="ToiResult.Time"/> (proved apart beyond the
    /// skin up to then).
    /// </summary>
    Touching = 3,
}

/// <summary>The result of a time-of-impact search.</summary>
internal struct ToiResult
{
    public ToiOutcome Outcome;

    /// <summary>Local time of the contact (Hit) or of the last proven-safe instant (Stalled).</summary>
    public double Time;

    /// <summary>Separation at <see cref="Time"/> (m; within the contact skin for a hit).</summary>
    public float Separation;

    /// <summary>Contact point on the surface (absolute).</summary>
    public Double3 Point;

    /// <summary>Unit normal pointing away from the surface, toward the body.</summary>
    public Vector3 Normal;

    /// <summary>Search iterations used.</summary>
    public int Iterations;

    /// <summary>Separation at the start of the search (m; negative when the pair started overlapping).</summary>
    public float StartSeparation;
}

/// <summary>
/// Where a time-of-impact search stands between two advancement steps (<see cref="TimeOfImpact.Run{TPair}"/>): all it
/// carries from one step to the next, so a search can pause there and go on later as if it had not.
/// </summary>
internal struct ToiProgress
{
    /// <summary>Local time reached: the pair is proved apart (beyond the skin, or touching without closing) up to it.</summary>
    public double Tau;

    /// <summary>Separation, surface point and normal measured at <see cref="Tau"/>.</summary>
    public float Separation;
    public Double3 Point;
    public Vector3 Normal;

    /// <summary>Iterations and touching steps spent so far.</summary>
    public int Iterations;
    public int TouchSteps;

    /// <summary>Whether the advancement step that reached <see cref="Tau"/> widened the gap as a pair leaving does (<see cref="TimeOfImpact.LeavingGrowth"/>).</summary>
    public bool Widened;

    /// <summary>Separation at local time 0.</summary>
    public float StartSeparation;

    /// <summary>A search about to start, from the pair's separation, point and normal at local time 0.</summary>
    public static ToiProgress From(float d, Double3 point, Vector3 normal) =>
        new() { Separation = d, Point = point, Normal = normal, StartSeparation = d };
}

/// <summary>
/// A moving body and what it may hit, as the time-of-impact search sees them: the signed separation at any local time
/// and a bound on how fast the separation measured along a fixed direction can shrink.
/// </summary>
internal interface IToiPair
{
    /// <summary>Signed separation at local time <paramref name="tau"/> (negative when overlapping), the point on the surface and the unit normal toward the body.</summary>
    float Distance(double tau, out Double3 point, out Vector3 normal);

    /// <summary>
    /// An upper bound on how much the separation of the two along fixed unit <paramref name="n"/> (the body's lowest extent
    /// along n minus the surface's highest) can decrease between local times t0 and t1.
    /// </summary>
    float MaxApproach(Vector3 n, double t0, double t1);

    /// <summary>Rate of change (m/s) of that separation along <paramref name="n"/> at tau: negative when the two close.</summary>
    float ApproachRate(Vector3 n, double tau);

    /// <summary>Local time of an instantaneous change of the body's pose (the bounds hold on either side; +inf if none).</summary>
    double JumpTime { get; }

    /// <summary>Sharpens a contact's normal at tau once it is found (near contact, a computed direction is noisy).</summary>
    void Refine(double tau, ref Double3 point, ref Vector3 normal);

    /// <summary>
    /// A bound (m) on the float round-off of <see cref="Distance"/> anywhere in the search, or 0 when there is none.
    /// With a bound, an advancement step that reaches the horizon with its motion bound short of the gap by more than
    /// the contact skin plus this margin ends the search without its probe: the probe could only find the pair apart.
    /// </summary>
    float ProbeMargin { get; }
}

/// <summary>
/// Exact time of impact by conservative advancement along the analytic trajectories (docs/model.md,
/// "Collision detection"). Each step is bounded along the current separating direction, where the
/// separation of the two convex sets measured along a fixed direction is a lower bound on their distance; a step may
/// reach at most <see cref="Slack"/> past the current gap, after which bisection finds the touching instant. So no step can
/// carry a body through anything (penetration is bounded by the slack), whatever the speed or step length, and a search
/// that runs out of iterations reports the last instant it proved safe (<see cref="ToiOutcome.Stalled"/>), never "no impact".
/// </summary>
// No zeroing of locals on entry (as CartoonWorld): the search's pose and support locals are assigned before they are read.
[System.Runtime.CompilerServices.SkipLocalsInit]
internal static class TimeOfImpact
{
    /// <summary>A body and a surface closer than this (m) are in contact; the stated tolerance of an impact.</summary>
    public const float Tolerance = 1e-5f;

    /// <summary>How much deeper than the current gap one advancement step may reach (m): with round-off, the bound on any penetration (under 1e-4 m).</summary>
    public const float Slack = 5e-5f;

    /// <summary>Iteration cap of one search (advancement steps plus bisections).</summary>
    public const int MaxIterations = 4096;

    private const int MaxBisections = 60;

    /// <summary>
    /// A step within the touch reach that widens the gap by at least this fraction of the gap it was bounded by (the gap
    /// plus the slack) is a pair leaving, not touching: the next step is not counted against the touch budget. So whether
    /// a pair that leaves is reported touching does not depend on how many steps the horizon lets it take: from contact,
    /// such steps carry it out of a 1 mm reach in at most ln(1.05e-3 / 5e-5) / ln(1 + 1/128), about 391 of them.
    /// </summary>
    internal const float LeavingGrowth = 1f / 128f;

    /// <summary>
    /// A step is leaving only when the gap widens fast enough to cross the whole touch reach within this time (s) at that
    /// rate: a surface the body drifts off slowly while it squashes (a slope beside the face it squashes into, which the
    /// squash then comes back to) is still touching and queued.
    /// </summary>
    internal const double LeavingTime = 0.01;

    // The root search's narrowing (EnterSkin): at most NarrowSteps secant steps, for a bracket wider than NarrowFrom
    // times the width the bisection stops at, each end aimed at twice NarrowNoise from the skin's edge. NarrowNoise is taken as the float
    // round-off of a distance near contact (a ball's centre offset and stretched radius at metre scales round to a few
    // 1e-8 m; at 2e-7 m two random worlds of the property tests had a gap that left the band and came back, where the
    // replay ended elsewhere than the bisection; at 5e-7 m none did); two steps reach the band from a step's bracket.
    private const int NarrowSteps = 6;
    private const double NarrowFrom = 64.0;
    private const double NarrowNoise = 5e-7;

    /// <summary>
    /// Searches [0, <paramref name="horizon"/>] for the first closing contact of the pair. A pair that stays touching
    /// without closing for more than <paramref name="touchLimit"/> advancement steps ends the search as
    /// <see cref="ToiOutcome.Touching"/> (callers that can keep such a contact, like pending contacts, pass a small limit).
    /// Steps from outside the skin but within <paramref name="touchReach"/> of it, not closing, count as touching too (0: none);
    /// with a reach, a step after one that left the pair leaving (<see cref="LeavingGrowth"/>, <see cref="LeavingTime"/>) is not counted.
    /// </summary>
    public static void Search<TPair>(ref TPair pair, double horizon, out ToiResult result, int touchLimit = MaxIterations, float touchReach = 0f)
        where TPair : struct, IToiPair
    {
        float d = pair.Distance(0.0, out Double3 point, out Vector3 normal);
        Search(ref pair, horizon, d, point, normal, out result, touchLimit, touchReach);
    }

    /// <summary>
    /// As <see cref="Search{TPair}(ref TPair, double, out ToiResult, int, float)"/>, from the pair's separation at local time 0
    /// already measured (<paramref name="d"/>, <paramref name="point"/>, <paramref name="normal"/>: what
    /// <see cref="IToiPair.Distance"/> gives there), so a caller that looked at it first does not pay for it twice.
    /// </summary>
    public static void Search<TPair>(ref TPair pair, double horizon, float d, Double3 point, Vector3 normal, out ToiResult result, int touchLimit = MaxIterations, float touchReach = 0f)
        where TPair : struct, IToiPair
    {
        var progress = ToiProgress.From(d, point, normal);
        _ = Run(ref pair, horizon, ref progress, out result, touchLimit, touchReach, double.PositiveInfinity);
    }

    /// <summary>
    /// Runs the search held in <paramref name="progress"/> on from where it stands (its local time, separation, point,
    /// normal and counts), as <see cref="Search{TPair}(ref TPair, double, float, Double3, Vector3, out ToiResult, int, float)"/>
    /// would, and pauses at the start of an advancement step once it has taken one and reached local time
    /// <paramref name="pauseAfter"/>: false, with the search's state in <paramref name="progress"/> (proved apart up to
    /// its <see cref="ToiProgress.Tau"/>) and <paramref name="result"/> not set. A search paused and run on, in any number
    /// of pieces, takes exactly the steps and gives exactly the result of one run without a pause, provided the pair's
    /// motions did not change in between. True when the search ended, with its <paramref name="result"/>.
    /// </summary>
    public static bool Run<TPair>(ref TPair pair, double horizon, ref ToiProgress progress, out ToiResult result, int touchLimit, float touchReach, double pauseAfter)
        where TPair : struct, IToiPair
    {
        int first = progress.Iterations;
        int touchSteps = progress.TouchSteps;
        bool widened = progress.Widened;
        result = default;
        double tau = progress.Tau;
        float d = progress.Separation;
        Double3 point = progress.Point;
        Vector3 normal = progress.Normal;
        result.StartSeparation = progress.StartSeparation;
        int iterations = progress.Iterations;
        while (iterations < MaxIterations)
        {
            if (tau >= pauseAfter && iterations > first)
            {
                progress.Tau = tau;
                progress.Separation = d;
                progress.Point = point;
                progress.Normal = normal;
                progress.Iterations = iterations;
                progress.TouchSteps = touchSteps;
                progress.Widened = widened;
                return false;
            }

            iterations++;
            if (d <= Tolerance)
            {
                // Deeper than any step can reach is an overlap the pose jumped into (a held axis turning onto its
                // line of travel): a contact now, whichever way it moves.
                if (Closing(ref pair, normal, tau) || (tau > 0.0 && d < -Slack))
                {
                    Hit(ref pair, ref result, tau, d, point, normal, iterations);
                    return true;
                }

                // Touching but opening (grazing, or turning away): step on, never further than the gap plus the slack.
                if (tau >= horizon)
                {
                    break;
                }

                // (Not counted after a step that left the pair leaving: whether it leaves the reach in time must not
                // depend on how many steps the horizon gives it.)
                if (!widened && ++touchSteps > touchLimit)
                {
                    Stall(ref result, tau, d, point, normal, iterations);
                    result.Outcome = ToiOutcome.Touching;
                    return true;
                }

                double touchStep = SafeStep(ref pair, normal, tau, horizon, MathF.Max(d, 0f) + Slack, out _);
                double next = Math.Min(tau + touchStep, horizon);
                if (!(next > tau))
                {
                    break;
                }

                float dNext = pair.Distance(next, out Double3 pNext, out Vector3 nNext);
                if (dNext < -Slack)
                {
                    Hit(ref pair, ref result, next, dNext, pNext, nNext, iterations);
                    return true;
                }

                if (dNext <= Tolerance && Closing(ref pair, nNext, next))
                {
                    // Still touching, and now closing: it turned from opening to closing in between. Find when, to
                    // round-off, so the impact time does not depend on where the steps fell.
                    double open = tau;
                    double close = next;
                    for (int b = 0; b < MaxBisections && close - open > 1e-11 * Math.Max(1.0, close); b++)
                    {
                        iterations++;
                        double mid = 0.5 * (open + close);
                        float dMid = pair.Distance(mid, out Double3 pMid, out Vector3 nMid);
                        if (dMid <= Tolerance && Closing(ref pair, nMid, mid))
                        {
                            close = mid;
                            dNext = dMid;
                            pNext = pMid;
                            nNext = nMid;
                        }
                        else
                        {
                            open = mid;
                        }
                    }

                    Hit(ref pair, ref result, close, dNext, pNext, nNext, iterations);
                    return true;
                }

                widened = Widens(d, dNext, next - tau, touchReach);
                tau = next;
                d = dNext;
                point = pNext;
                normal = nNext;
                continue;
            }

            if (tau >= horizon)
            {
                break;
            }

            if (d <= touchReach && !Closing(ref pair, normal, tau) && !widened && ++touchSteps > touchLimit)
            {
                // Just outside the skin a step is bounded by the gap as a touching one is by the slack (a body pivoting
                // about a point 47 um from a wall keeps that gap while its loose collision bound allows 1e-7 s a step; a
                // body squashing on a thin ramp hovers 60-110 um over the floor the ramp lies on, widening at thousands of
                // m/s under its bound): a pair that stays within the caller's reach is touching, neither closing nor
                // leaving. (Only where such a contact is kept, not resolved: two bodies reported touching are pushed apart.)
                Stall(ref result, tau, d, point, normal, iterations);
                result.Outcome = ToiOutcome.Touching;
                return true;
            }

            double step = SafeStep(ref pair, normal, tau, horizon, d + Slack, out float approach);
            double probe = Math.Min(tau + step, horizon);
            if (!(probe > tau))
            {
                // No progress is representable: stop here, proved apart up to tau.
                Stall(ref result, tau, d, point, normal, iterations);
                return true;
            }

            float margin = pair.ProbeMargin;
            double poseJump = pair.JumpTime;
            if (probe >= horizon && margin > 0f && d - approach > Tolerance + margin && !(poseJump >= tau && poseJump < horizon))
            {
                // The separation at the horizon is at least d - approach (the bound holds over the whole step), beyond
                // the skin by more than the distance's round-off: the probe would find the pair apart and end the
                // search here, Separated. Skipping it changes nothing but the iteration count. Not when the pose jumps
                // at tau or later: the bound does not cover the jump (the distance at tau may be the pose before it),
                // and only the probe checks the pose after it.
                tau = horizon;
                break;
            }

            float dProbe = pair.Distance(probe, out Double3 pProbe, out Vector3 nProbe);
            if (dProbe > Tolerance)
            {
                widened = Widens(d, dProbe, probe - tau, touchReach);
                tau = probe;
                d = dProbe;
                point = pProbe;
                normal = nProbe;
                continue;
            }

            // d(lo) > tolerance >= d(hi): the first touch lies inside; it cannot be deeper than the slack. Find where
            // the gap enters the skin, to round-off: a slow approach spends a long time inside the skin,
            // and stopping anywhere in it would make the impact time (and all that follows) depend on the step length.
            float dHi = dProbe;
            double hi = EnterSkin(ref pair, tau, d, probe, ref dHi, ref pProbe, ref nProbe, ref iterations);

            if (Closing(ref pair, nProbe, hi))
            {
                Hit(ref pair, ref result, hi, dHi, pProbe, nProbe, iterations);
                return true;
            }

            widened = false;
            tau = hi;
            d = dHi;
            point = pProbe;
            normal = nProbe;
        }

        if (tau >= horizon)
        {
            result.Outcome = ToiOutcome.Separated;
            result.Time = horizon;
            result.Iterations = iterations;
            return true;
        }

        if (d <= Tolerance)
        {
            Stall(ref result, tau, d, point, normal, iterations);
            result.Outcome = ToiOutcome.Touching;
            return true;
        }

        Stall(ref result, tau, d, point, normal, iterations);
        return true;
    }

    /// <summary>
    /// Where the gap enters the skin in [<paramref name="lo"/>, <paramref name="hi"/>] (the distance there
    /// <paramref name="dLo"/> &gt; <see cref="Tolerance"/> &gt;= <paramref name="dHi"/>, its point and normal given): the
    /// end of the bisection of that bracket to 1e-11 s, that instant's distance, point and normal in place of the hi end's.
    /// </summary>
    /// <remarks>
    /// The bisection itself evaluates the distance at each of its 20-30 midpoints, though most of them lie far from the
    /// root, where the answer is plain. So a few secant (regula falsi) steps first narrow a bracket [a, b], each end
    /// aimed at twice the distance's round-off from the skin's edge and kept only when it lands at least that round-off
    /// (<see cref="NarrowNoise"/>) outside or inside; then the bisection is replayed, the same midpoints and the same loop:
    /// a midpoint at or before a is taken as outside the skin and one at or after b as inside, and only those between are
    /// evaluated. Wherever the distance crosses the band of its round-off about the edge once over the bracket, that is the
    /// bisection's own answer, bit for bit, for about 85 % of its evaluations. If the end it gives, evaluated, is not
    /// within the skin (the distance came back out past b), the plain bisection runs instead, so the end always lies within
    /// the skin and within the bracket: never deeper than the bisection's could be.
    /// </remarks>
    internal static double EnterSkin<TPair>(ref TPair pair, double lo, float dLo, double hi, ref float dHi, ref Double3 pHi, ref Vector3 nHi, ref int iterations)
        where TPair : struct, IToiPair
    {
        double a = lo;
        double b = hi;
        double fa = (double)dLo - Tolerance;
        double fb = (double)dHi - Tolerance;
        // The values of the last instant evaluated within the skin (b, as narrowed), kept for the end if it lands there.
        double known = hi;
        float dKnown = dHi;
        Double3 pKnown = pHi;
        Vector3 nKnown = nHi;
        if (hi - lo > NarrowFrom * 1e-11 * Math.Max(1.0, hi))
        {
            double noise = NarrowNoise;
            for (int k = 0; k < NarrowSteps; k++)
            {
                // Aim each end at twice the noise on its side of the skin's edge: the far end first.
                double target;
                if (fa > 4.0 * noise)
                {
                    target = 2.0 * noise;
                }
                else if (fb < -4.0 * noise)
                {
                    target = -2.0 * noise;
                }
                else
                {
                    break;
                }

                double w = b - a;
                double s = a + w * ((fa - target) / (fa - fb));
                if (!(s > a && s < b))
                {
                    break;
                }

                float ds = pair.Distance(s, out Double3 ps, out Vector3 ns);
                double fs = (double)ds - Tolerance;
                if (fs >= noise)
                {
                    a = s;
                    fa = fs;
                }
                else if (fs <= -noise)
                {
                    b = s;
                    fb = fs;
                    known = s;
                    dKnown = ds;
                    pKnown = ps;
                    nKnown = ns;
                }
                else
                {
                    // Within the noise of the edge (or not a number): no end to trust.
                    break;
                }
            }
        }

        // The bisection, replayed: its midpoints outside (a, b) are decided by the bracket, the rest evaluated.
        double bLo = lo;
        double bHi = hi;
        int replayed = iterations;
        for (int n = 0; n < MaxBisections && bHi - bLo > 1e-11 * Math.Max(1.0, bHi); n++)
        {
            replayed++;
            double mid = 0.5 * (bLo + bHi);
            bool outside;
            if (mid <= a)
            {
                outside = true;
            }
            else if (mid >= b)
            {
                outside = false;
            }
            else
            {
                float dMid = pair.Distance(mid, out Double3 pMid, out Vector3 nMid);
                outside = dMid > Tolerance;
                if (!outside)
                {
                    known = mid;
                    dKnown = dMid;
                    pKnown = pMid;
                    nKnown = nMid;
                }
            }

            if (outside)
            {
                bLo = mid;
            }
            else
            {
                bHi = mid;
            }
        }

        if (bHi != known)
        {
            dKnown = pair.Distance(bHi, out pKnown, out nKnown);
            if (!(dKnown <= Tolerance))
            {
                // The distance left the skin again after b (or entered it before a): the replay is not the bisection's path.
                return Bisect(ref pair, lo, hi, ref dHi, ref pHi, ref nHi, ref iterations);
            }
        }

        iterations = replayed;
        dHi = dKnown;
        pHi = pKnown;
        nHi = nKnown;
        return bHi;
    }

    /// <summary>The bisection <see cref="EnterSkin"/> replays, evaluating every midpoint.</summary>
    internal static double Bisect<TPair>(ref TPair pair, double lo, double hi, ref float dHi, ref Double3 pHi, ref Vector3 nHi, ref int iterations)
        where TPair : struct, IToiPair
    {
        for (int n = 0; n < MaxBisections && hi - lo > 1e-11 * Math.Max(1.0, hi); n++)
        {
            iterations++;
            double mid = 0.5 * (lo + hi);
            float dMid = pair.Distance(mid, out Double3 pMid, out Vector3 nMid);
            if (dMid > Tolerance)
            {
                lo = mid;
            }
            else
            {
                hi = mid;
                dHi = dMid;
                pHi = pMid;
                nHi = nMid;
            }
        }

        return hi;
    }

    /// <summary>
    /// True when a step from separation <paramref name="d"/> to <paramref name="next"/> widened the gap by at least
    /// <see cref="LeavingGrowth"/> of the gap it was bounded by (the gap, at least 0, plus the slack), at a rate that crosses
    /// the <paramref name="touchReach"/> within <see cref="LeavingTime"/>: the pair is leaving (never without a reach).
    /// </summary>
    private static bool Widens(float d, float next, double step, float touchReach) =>
        touchReach > 0f && next - d >= LeavingGrowth * (MathF.Max(d, 0f) + Slack) && (next - d) * LeavingTime >= touchReach * step;

    /// <summary>
    /// True when the pair closes along <paramref name="n"/> at <paramref name="tau"/>: the gap shrinks now, or it is
    /// still now and shrinks a moment later (a body at rest in the skin that gravity pulls in is in contact at once).
    /// </summary>
    private static bool Closing<TPair>(ref TPair pair, Vector3 n, double tau)
        where TPair : struct, IToiPair
    {
        float rate = pair.ApproachRate(n, tau);
        return rate < 0f || (rate <= 1e-6f && pair.ApproachRate(n, tau + 1e-4) < 0f);
    }

    /// <summary>
    /// The largest step from <paramref name="tau"/> over which the separation along n cannot shrink by more than
    /// <paramref name="gap"/>, with the motion bound over it (<paramref name="bound"/>; NaN when no step was proved or
    /// the step crosses the pose's jump).
    /// </summary>
    private static double SafeStep<TPair>(ref TPair pair, Vector3 n, double tau, double horizon, float gap, out float bound)
        where TPair : struct, IToiPair
    {
        double step = horizon - tau;
        double jump = pair.JumpTime;
        if (tau < jump && jump < horizon)
        {
            // Land exactly on an instantaneous change of pose if the motion up to it is safe: the pose after it is
            // then checked by the distance there, not bounded (an interval across it can move anything).
            float upToJump = pair.MaxApproach(n, tau, jump);
            if (upToJump <= gap)
            {
                // (No bound is given for a step across the jump: it does not bound the pose after it, which only the
                // probe there checks.)
                float across = pair.MaxApproach(n, tau, horizon);
                bool whole = across <= gap;
                bound = whole ? float.NaN : upToJump;
                return whole ? step : jump - tau;
            }

            step = jump - tau;
        }

        for (int k = 0; k < 40; k++)
        {
            float approach = pair.MaxApproach(n, tau, tau + step);
            if (approach <= gap)
            {
                bound = approach;
                return step;
            }

            // The bound grows at least linearly with the step, so scaling by gap/approach converges from above.
            step *= 0.9 * gap / approach;
        }

        bound = float.NaN;
        return step;
    }

    private static void Hit<TPair>(ref TPair pair, ref ToiResult result, double tau, float d, Double3 point, Vector3 normal, int iterations)
        where TPair : struct, IToiPair
    {
        pair.Refine(tau, ref point, ref normal);
        result.Outcome = ToiOutcome.Hit;
        result.Time = tau;
        result.Separation = d;
        result.Point = point;
        result.Normal = normal;
        result.Iterations = iterations;
    }

    private static void Stall(ref ToiResult result, double tau, float d, Double3 point, Vector3 normal, int iterations)
    {
        result.Outcome = ToiOutcome.Stalled;
        result.Time = tau;
        result.Separation = d;
        result.Point = point;
        result.Normal = normal;
        result.Iterations = iterations;
    }
}
