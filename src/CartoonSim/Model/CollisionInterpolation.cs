using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics;

namespace CartoonSim.Model;

/// <summary>
/// The interpolation parameters of one collision (paper §3.4, with the erratum for s_mid that docs/model.md gives), computed once at
/// the time of impact. Evaluating it gives the stretch and the rotation angle at any local time.
/// </summary>
public readonly struct CollisionInterpolation
{
    /// <summary>Stretch at impact, <c>s_in</c>.</summary>
    public float StretchIn { get; init; }

    /// <summary>Maximum squash of this collision, <c>s_mid = 1 - (1 - s_min) s_in / s_max</c> (a world plays a slow contact shallower: docs/model.md).</summary>
    public float StretchMid { get; init; }

    /// <summary>Stretch at take-off, <c>s_out</c> = free-space stretch of |v_out|.</summary>
    public float StretchOut { get; init; }

    /// <summary>Angular frequency of the squash half, <c>w_in = k_sq |v_in| / (l (s_in - s_mid))</c> (0 when degenerate).</summary>
    public float OmegaIn { get; init; }

    /// <summary>Angular frequency of the stretch half, <c>w_out = k_sq |v_out| / (l (s_out - s_mid))</c> (0 when degenerate).</summary>
    public float OmegaOut { get; init; }

    /// <summary>Local time of maximum squash, <c>t_mid = pi / (2 w_in)</c>.</summary>
    public float TimeMid { get; init; }

    /// <summary>Local time at which the collision ends, <c>t_out = t_mid + pi / (2 w_out)</c>.</summary>
    public float TimeOut { get; init; }

    /// <summary>Outgoing velocity <c>v_out = v_t - r v_n</c> (zero when the body comes to rest).</summary>
    public Vector3 VelocityOut { get; init; }

    /// <summary>True when the collision brings the body to rest.</summary>
    public bool ToRest { get; init; }

    /// <summary>
    /// The squash's hold (docs/model.md, "Decision (the squash fills its room)"): a body squeezed between two facing
    /// surfaces squashes no deeper than fills the room between them. From local time <see cref="HoldStart"/> the stretch is
    /// kept at least <see cref="HoldFrom"/>, rising at <see cref="HoldRate"/> (1/s) up to <see cref="HoldTop"/> where the
    /// room narrows; all 0 when nothing holds the squash.
    /// </summary>
    internal float HoldFrom { get; init; }

    /// <summary>Local time (s since impact) the hold starts rising from <see cref="HoldFrom"/>.</summary>
    internal float HoldStart { get; init; }

    /// <summary>How fast the hold rises (1/s, 0 for a constant hold).</summary>
    internal float HoldRate { get; init; }

    /// <summary>The highest the hold rises (at most the take-off stretch, so the collision still ends on it).</summary>
    internal float HoldTop { get; init; }

    /// <summary>
    /// Computes the parameters for a body hitting a surface.
    /// </summary>
    /// <param name="velocityIn">Velocity relative to the surface at impact.</param>
    /// <param name="normal">Unit contact normal pointing away from the surface.</param>
    /// <param name="stretchIn">Stretch at impact.</param>
    /// <param name="extent">The undeformed body's full extent along its principal axis, <c>l</c> (m, &gt; 0).</param>
    /// <param name="style">The body's style.</param>
    /// <param name="toRest">Bring the body to rest (v_out = 0) instead of bouncing.</param>
    public static CollisionInterpolation Compute(Vector3 velocityIn, Vector3 normal, float stretchIn, float extent, in CartoonStyle style, bool toRest)
    {
        Vector3 vn = Vector3.Dot(velocityIn, normal) * normal;
        Vector3 vt = velocityIn - vn;
        return ComputeWithVelocityOut(velocityIn, toRest ? Vector3.Zero : vt - style.Restitution * vn, stretchIn, extent, style, toRest);
    }

    /// <summary>Computes the parameters for a bounce whose outgoing velocity (relative to the surface) is given.</summary>
    /// <param name="velocityIn">Velocity relative to the surface at impact.</param>
    /// <param name="velocityOut">Outgoing velocity relative to the surface (zero for rest).</param>
    /// <param name="stretchIn">Stretch at impact.</param>
    /// <param name="extent">The undeformed body's full extent along its principal axis, <c>l</c> (m, &gt; 0).</param>
    /// <param name="style">The body's style.</param>
    /// <param name="toRest">The collision brings the body to rest.</param>
    public static CollisionInterpolation ComputeWithVelocityOut(Vector3 velocityIn, Vector3 velocityOut, float stretchIn, float extent, in CartoonStyle style, bool toRest) =>
        Compute(velocityIn, velocityOut, velocityOut.Length(), velocityOut.Length(), stretchIn, extent, style, toRest);

    /// <summary>
    /// As <see cref="ComputeWithVelocityOut"/>, with the take-off stretch taken at <paramref name="stretchOutSpeed"/> (the
    /// world speed after a moving surface's collision, so free flight continues the stretch without a jump) and the
    /// stretch phase timed by <paramref name="timingOutSpeed"/> (a settling contact's is floored like its squash).
    /// </summary>
    internal static CollisionInterpolation Compute(Vector3 velocityIn, Vector3 velocityOut, float stretchOutSpeed, float timingOutSpeed, float stretchIn, float extent, in CartoonStyle style, bool toRest) =>
        Compute(velocityIn, velocityOut, stretchOutSpeed, timingOutSpeed, stretchIn, extent, style, toRest, 1f);

    /// <summary>
    /// The fraction of the paper's squash depth <c>s_in - s_mid</c> that a contact plays (docs/model.md, "Decision (the
    /// depth of a slow contact)"): <c>min(1, v_n / v_vis)</c> for a normal approach speed <c>v_n</c> and the just-visible
    /// bounce speed <c>v_vis</c>; 1 (the paper's depth) when <c>v_vis</c> is not positive, 0 for a contact not closing or
    /// closing under <see cref="RoundOffApproach"/>, ramping linearly up to <c>v_n / v_vis</c> at twice that.
    /// </summary>
    internal static float SquashDepthScale(float normalApproach, float visibleSpeed)
    {
        if (!(visibleSpeed > 0f))
        {
            return 1f;
        }

        float scale = normalApproach >= visibleSpeed ? 1f : normalApproach > 0f ? normalApproach / visibleSpeed : 0f;
        if (normalApproach < 2f * RoundOffApproach)
        {
            // An approach under half the bounce floor is round-off: a body handed on touching a surface (a gap of
            // nanometres left by the pushes out of a queued contact, which follow the frame rate) falls onto it at
            // sqrt(2 g gap), the square root of that round-off. Its depth, and with it the split of a slow collision's turn between its
            // halves, then followed the step length: a never-rest disc leaving a wall onto the queued floor met it at
            // 0.20 mm/s at 30 Hz and 0.23 mm/s at 144 Hz, and its rest's 90 degree turn, split between the halves by
            // their depths, ran 1.4 % faster at one: 1.27 mm apart after 0.29 s (steady soak 8ICySzkokYV1). Under that
            // speed the contact closes on nothing; the depth ramps back up by the bounce floor, so it stays continuous in
            // the approach, and a body sent off at the bounce floor into another surface (a pinch) keeps its depth.
            scale *= Math.Clamp((normalApproach - RoundOffApproach) / RoundOffApproach, 0f, 1f);
        }

        return scale;
    }

    /// <summary>
    /// A normal approach (m/s) under which a contact squashes no deeper than one that does not close: half the bounce
    /// floor (<c>CartoonWorld.MinBounceSpeed</c>, the library's numerical floor for speeds along a normal), so that a body
    /// sent off at the bounce floor into another surface (a pinch, a skim) still meets it with the depth it had.
    /// </summary>
    internal const float RoundOffApproach = 5e-4f;

    /// <summary>
    /// As the overload above, with the squash depth scaled by <paramref name="depthScale"/> in [0, 1]
    /// (<see cref="SquashDepthScale"/>): <c>s_mid' = s_top - depthScale (s_top - s_mid)</c> with <c>s_top = min(s_in, 1)</c>
    /// (for <paramref name="depthScale"/> &lt; 1 only), the phases timed by that depth.
    /// </summary>
    internal static CollisionInterpolation Compute(Vector3 velocityIn, Vector3 velocityOut, float stretchOutSpeed, float timingOutSpeed, float stretchIn, float extent, in CartoonStyle style, bool toRest, float depthScale)
    {
        Vector3 vOut = velocityOut;
        float speedIn = velocityIn.Length();
        float speedOut = timingOutSpeed;

        // Erratum (docs/model.md): the paper prints 1 - (1 - s_in) s_in / s_max, which never squashes. A stretch above
        // s_max (the style changed since) squashes as deep as s_max would, and a body already flatter than s_mid does
        // not squash further, so s_mid stays in [s_min, s_in] and the stretch is continuous whatever the state.
        float sMid = 1f - (1f - style.MinSquash) * MathF.Min(stretchIn, style.MaxStretch) / style.MaxStretch;
        sMid = MathF.Min(sMid, stretchIn);
        if (depthScale < 1f)
        {
            // A contact slower than a just-visible bounce squashes below the undeformed shape (or below s_in, if flatter)
            // only in proportion to its approach: the paper's depth does not vanish with the speed (a box set down at
            // 4 cm/s squashed to 0.75). At no approach it only relaxes its stretch to 1, continuously, over the squash
            // half. Only then: every visible impact keeps the paper's s_mid bit for bit.
            float top = MathF.Min(stretchIn, 1f);
            sMid = top - MathF.Max(depthScale, 0f) * (top - sMid);
        }

        float sOut = Stretch.FreeSpace(stretchOutSpeed, style);

        // t_mid = pi / (2 w_in) = pi l (s_in - s_mid) / (2 k_sq |v_in|): written this way it tends to 0, not 0/0,
        // when there is nothing to squash (s_min = 1), and is capped (style.MaxPhaseDuration) when the impact speed tends to 0.
        float tMid = PhaseDuration(stretchIn - sMid, extent, style.SquashRate, speedIn, style.MaxPhaseDuration);
        // At rest |v_out| = 0: the outgoing half uses the incoming rate.
        float tStretch = PhaseDuration(sOut - sMid, extent, style.SquashRate, speedOut > 1e-6f ? speedOut : speedIn, style.MaxPhaseDuration);
        return new CollisionInterpolation
        {
            StretchIn = stretchIn,
            StretchMid = sMid,
            StretchOut = sOut,
            OmegaIn = tMid > 0f ? MathF.PI / (2f * tMid) : 0f,
            OmegaOut = tStretch > 0f ? MathF.PI / (2f * tStretch) : 0f,
            TimeMid = tMid,
            TimeOut = tMid + tStretch,
            VelocityOut = vOut,
            ToRest = toRest,
        };
    }

    /// <summary>
    /// The same interpolation played over <paramref name="duration"/> instead of <see cref="TimeOut"/> (both phases slowed
    /// alike): a collision lengthened for its turn keeps its maximum squash where the turn puts the axis on the normal.
    /// </summary>
    internal CollisionInterpolation SlowedTo(float duration)
    {
        if (!(TimeOut > 0f) || !(duration > TimeOut))
        {
            return this;
        }

        float k = duration / TimeOut;
        return this with { TimeMid = TimeMid * k, TimeOut = duration, OmegaIn = OmegaIn / k, OmegaOut = OmegaOut / k };
    }

    private static float PhaseDuration(float depth, float extent, float squashRate, float speed, float cap)
    {
        if (depth <= 1e-7f)
        {
            return 0f;
        }

        float denominator = 2f * squashRate * speed;
        float numerator = MathF.PI * extent * depth;
        return numerator >= cap * denominator ? cap : numerator / denominator;
    }

    /// <summary>The phase at local time <paramref name="t"/> (seconds since impact).</summary>
    public SquashPhase PhaseAt(float t) => t <= TimeMid ? SquashPhase.Squash : SquashPhase.Stretch;

    /// <summary>
    /// The stretch at local time <paramref name="t"/>, clamped to [0, t_out]; never below the hold of a squash that fills
    /// the room between two facing surfaces (docs/model.md, "Decision (the squash fills its room)").
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public float StretchAt(float t) => MathF.Max(Unheld(t), HoldAt(t));

    /// <summary>The least stretch the hold allows at local time <paramref name="t"/> (0 when nothing holds the squash).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal float HoldAt(float t) => HoldRate > 0f ? MathF.Min(HoldFrom + HoldRate * MathF.Max(t - HoldStart, 0f), HoldTop) : HoldFrom;

    /// <summary>The paper's stretch at local time <paramref name="t"/>, clamped to [0, t_out], before any hold.</summary>
    internal float Unheld(float t)
    {
        if (t <= 0f)
        {
            return StretchIn;
        }

        if (t <= TimeMid)
        {
            return StretchIn - (StretchIn - StretchMid) * PhaseSine.Sin(OmegaIn * t);
        }

        if (t >= TimeOut)
        {
            return StretchOut;
        }

        return StretchOut - (StretchOut - StretchMid) * PhaseSine.Cos(OmegaOut * (t - TimeMid));
    }

    /// <summary>
    /// <see cref="Unheld"/> lane by lane, each lane one collision's parameters at its local time <paramref name="t"/>:
    /// the bits of <see cref="Unheld"/> in every lane. Both halves are computed in every lane and each lane keeps its
    /// own (no branch on the phase, which differs from body to body); a held lane (before impact or after take-off) takes
    /// its stretch as it is, and its phase is 0 so the sine never leaves the polynomial's range for a lane it drops.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static Vector256<float> UnheldLanes(Vector256<float> t, Vector256<float> stretchIn, Vector256<float> stretchMid, Vector256<float> stretchOut,
        Vector256<float> omegaIn, Vector256<float> omegaOut, Vector256<float> timeMid, Vector256<float> timeOut)
    {
        // Unheld's branches as masks: t <= 0 holds s_in; t <= t_mid is the squash half; t >= t_out holds s_out.
        Vector256<float> zero = Vector256<float>.Zero;
        Vector256<float> before = Vector256.LessThanOrEqual(t, zero);
        Vector256<float> squash = before | Vector256.LessThanOrEqual(t, timeMid);
        Vector256<float> held = before | Vector256.AndNot(Vector256.GreaterThanOrEqual(t, timeOut), squash);
        Vector256<float> from = Vector256.ConditionalSelect(squash, stretchIn, stretchOut);
        Vector256<float> depth = Vector256.ConditionalSelect(squash, stretchIn - stretchMid, stretchOut - stretchMid);
        Vector256<float> phase = Vector256.ConditionalSelect(held, zero, Vector256.ConditionalSelect(squash, omegaIn * t, omegaOut * (t - timeMid)));
        return Vector256.ConditionalSelect(held, from, from - (depth * PhaseSine.SinOrCos(phase, ~squash)));
    }

    /// <summary>
    /// How far the two turns of the collision have gone at local time <paramref name="t"/>, each linear in time: the
    /// squash turn (principal axis from +v_in onto the normal line) runs during the squash half and the stretch turn
    /// (from the normal line to -v_out) during the stretch half, so the axis lies on the normal at maximum squash.
    /// </summary>
    public void TurnFractions(float t, out float squashTurn, out float stretchTurn)
    {
        squashTurn = t >= TimeMid ? 1f : (t <= 0f ? 0f : t / TimeMid);
        float stretchLength = TimeOut - TimeMid;
        stretchTurn = t <= TimeMid ? 0f : (t >= TimeOut || stretchLength <= 0f ? 1f : (t - TimeMid) / stretchLength);
    }
}
