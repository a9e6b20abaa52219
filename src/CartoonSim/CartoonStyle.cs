using System;

namespace CartoonSim;

/// <summary>
/// The per-body style parameters of the paper (§3): how much a body stretches in flight, squashes in a
/// collision, how fast it moves through a collision and how much speed it keeps. Immutable; validated on creation.
/// </summary>
public readonly record struct CartoonStyle
{
    /// <summary>Creates a style, validating every parameter.</summary>
    /// <param name="restitution">Fraction of normal speed kept in a collision, <c>r</c> in [0, 1].</param>
    /// <param name="maxStretch">Maximum stretch <c>s_max</c> in [1, 100].</param>
    /// <param name="minSquash">Minimum squash <c>s_min</c> in [0.01, 1].</param>
    /// <param name="stretchRate">Stretch rate <c>k_str</c> in [0, 1000] (s/m).</param>
    /// <param name="squashRate">Squash rate <c>k_sq</c> in [0.01, 100].</param>
    /// <param name="restSpeed">Normal speed (m/s) in [0, 1000] under which a collision brings the body to rest.</param>
    public CartoonStyle(float restitution, float maxStretch, float minSquash, float stretchRate, float squashRate, float restSpeed)
    {
        Validate.InRange(restitution, 0f, 1f, nameof(restitution));
        Validate.InRange(maxStretch, 1f, MaxStretchLimit, nameof(maxStretch));
        Validate.InRange(minSquash, MinSquashLimit, 1f, nameof(minSquash));
        Validate.InRange(stretchRate, 0f, 1000f, nameof(stretchRate));
        Validate.InRange(squashRate, MinSquashRate, 100f, nameof(squashRate));
        Validate.InRange(restSpeed, 0f, 1000f, nameof(restSpeed));
        Restitution = restitution;
        MaxStretch = maxStretch;
        MinSquash = minSquash;
        StretchRate = stretchRate;
        SquashRate = squashRate;
        RestSpeed = restSpeed;
        MaxPhaseDuration = DefaultMaxPhaseDuration;
        Friction = DefaultFriction;
        RollingFriction = DefaultRollingFriction;
    }

    /// <summary>Largest accepted <see cref="MaxStretch"/>.</summary>
    public const float MaxStretchLimit = 100f;

    /// <summary>Smallest accepted <see cref="MinSquash"/> (a body can never be flattened to nothing).</summary>
    public const float MinSquashLimit = 0.01f;

    /// <summary>Smallest accepted <see cref="SquashRate"/>.</summary>
    public const float MinSquashRate = 0.01f;

    /// <summary>Restitution <c>r</c>: the fraction of normal speed kept in a collision, in [0, 1].</summary>
    public float Restitution { get; }

    /// <summary>Maximum stretch <c>s_max</c> (>= 1): the limit of <c>s</c> as speed grows without bound.</summary>
    public float MaxStretch { get; }

    /// <summary>Minimum squash <c>s_min</c> in (0, 1]: the squash reached when a body hits at maximum stretch.</summary>
    public float MinSquash { get; }

    /// <summary>Stretch rate <c>k_str</c> (s/m, >= 0): how quickly stretch approaches <c>s_max</c> with speed.</summary>
    public float StretchRate { get; }

    /// <summary>Squash rate <c>k_sq</c> (> 0): scales collision timing; 1 keeps ds/dt continuous, higher is snappier.</summary>
    public float SquashRate { get; }

    /// <summary>Normal impact speed (m/s) under which a collision brings the body to rest.</summary>
    public float RestSpeed { get; }

    /// <summary>
    /// Longest duration (s) of each half of a collision, in (0, +inf]: the squash phases slow down with k_sq and with the
    /// impact speed (the paper's slowed time), and this only guards against an impact speed tending to zero.
    /// Default <see cref="DefaultMaxPhaseDuration"/>; +inf turns the cap off.
    /// </summary>
    public float MaxPhaseDuration { get; private init; }

    /// <summary>
    /// True when the body never rests nor slides: every contact bounces, however small (the explicit opt-in to endless
    /// micro-bounces; a numerical floor of 1 mm/s still ends them).
    /// </summary>
    public bool NeverRest { get; private init; }

    /// <summary>Coulomb friction coefficient (mu, in [0, 10]) of a sliding contact and of resting on a slope. Default 0.5.</summary>
    public float Friction { get; private init; }

    /// <summary>True when a sphere rolls instead of sliding: it spins at |v|/radius and slows by <see cref="RollingFriction"/>.</summary>
    public bool Rolls { get; private init; }

    /// <summary>Rolling resistance coefficient (in [0, 10]) of a rolling sphere. Default 0.05.</summary>
    public float RollingFriction { get; private init; }

    /// <summary>Default <see cref="MaxPhaseDuration"/> (s): generous, so k_sq down to 0.01 keeps its slowed time.</summary>
    public const float DefaultMaxPhaseDuration = 60f;

    /// <summary>Default <see cref="Friction"/>.</summary>
    public const float DefaultFriction = 0.5f;

    /// <summary>Default <see cref="RollingFriction"/>.</summary>
    public const float DefaultRollingFriction = 0.05f;

    /// <summary>The parameters of the paper's Figure 1: r 0.5, s_max 2, s_min 0.5, k_str 0.1, k_sq 1 (rest speed 0.5 m/s).</summary>
    public static CartoonStyle Figure1 => new(0.5f, 2.0f, 0.5f, 0.1f, 1.0f, 0.5f);

    /// <summary>The stiff cylinder of Figure 2: s_max 1.5, s_min 0.7, otherwise as Figure 1.</summary>
    public static CartoonStyle Stiff => new(0.5f, 1.5f, 0.7f, 0.1f, 1.0f, 0.5f);

    /// <summary>The soft cylinder of Figure 3: s_max 2.0, s_min 0.2, otherwise as Figure 1.</summary>
    public static CartoonStyle Soft => new(0.5f, 2.0f, 0.2f, 0.1f, 1.0f, 0.5f);

    /// <summary>"Light and rigid" (paper §4): little deformation, quick collisions, lively bounce.</summary>
    public static CartoonStyle LightAndRigid => new(0.8f, 1.2f, 0.85f, 0.05f, 3.0f, 0.3f);

    /// <summary>"Soft and heavy" (paper §4): large deformation, slow collisions, little bounce.</summary>
    public static CartoonStyle SoftAndHeavy => new(0.3f, 2.5f, 0.25f, 0.2f, 0.5f, 0.8f);

    /// <summary>A style with no deformation at all (s stays 1): plain ballistic bodies with restitution.</summary>
    public static CartoonStyle Rigid => new(0.5f, 1.0f, 1.0f, 0f, 1.0f, 0.5f);

    /// <summary>The style used when a def does not set one: <see cref="Figure1"/>.</summary>
    public static CartoonStyle Default => Figure1;

    /// <summary>True when this value was created by the constructor (the zero value is not a valid style).</summary>
    public bool IsValid => MaxStretch >= 1f && MinSquash > 0f && SquashRate > 0f && MaxPhaseDuration > 0f;

    /// <summary>Returns a copy with a different restitution.</summary>
    public CartoonStyle WithRestitution(float restitution) => Keep(new(restitution, MaxStretch, MinSquash, StretchRate, SquashRate, RestSpeed));

    /// <summary>Returns a copy with different stretch and squash limits.</summary>
    public CartoonStyle WithLimits(float maxStretch, float minSquash) => Keep(new(Restitution, maxStretch, minSquash, StretchRate, SquashRate, RestSpeed));

    /// <summary>Returns a copy with different stretch and squash rates.</summary>
    public CartoonStyle WithRates(float stretchRate, float squashRate) => Keep(new(Restitution, MaxStretch, MinSquash, stretchRate, squashRate, RestSpeed));

    /// <summary>Returns a copy with a different rest speed.</summary>
    public CartoonStyle WithRestSpeed(float restSpeed) => Keep(new(Restitution, MaxStretch, MinSquash, StretchRate, SquashRate, restSpeed));

    /// <summary>Returns a copy with a different cap on each collision half's duration (s, in (0, +inf]; +inf: no cap).</summary>
    public CartoonStyle WithMaxPhaseDuration(float seconds)
    {
        if (!(seconds > 0f))
        {
            throw new ArgumentOutOfRangeException(nameof(seconds), seconds, $"{nameof(seconds)} must be in (0, +inf]; got {seconds}.");
        }

        return this with { MaxPhaseDuration = seconds };
    }

    /// <summary>Returns a copy that never rests nor slides (<paramref name="neverRest"/> true) or that settles (false, the default).</summary>
    public CartoonStyle WithNeverRest(bool neverRest) => this with { NeverRest = neverRest };

    /// <summary>Returns a copy with a different Coulomb friction coefficient (in [0, 10]).</summary>
    public CartoonStyle WithFriction(float friction)
    {
        Validate.InRange(friction, 0f, 10f, nameof(friction));
        return this with { Friction = friction };
    }

    /// <summary>Returns a copy whose spheres roll (<paramref name="rolls"/>) with the given rolling resistance (in [0, 10]).</summary>
    public CartoonStyle WithRolling(bool rolls, float rollingFriction = DefaultRollingFriction)
    {
        Validate.InRange(rollingFriction, 0f, 10f, nameof(rollingFriction));
        return this with { Rolls = rolls, RollingFriction = rollingFriction };
    }

    /// <summary>Carries the settings the six-parameter constructor does not take over to a copy made by it.</summary>
    private CartoonStyle Keep(CartoonStyle copy) =>
        copy with { MaxPhaseDuration = MaxPhaseDuration, NeverRest = NeverRest, Friction = Friction, Rolls = Rolls, RollingFriction = RollingFriction };

    internal static void ThrowIfInvalid(in CartoonStyle style, string name)
    {
        if (!style.IsValid)
        {
            throw new ArgumentException($"{name} is not a valid CartoonStyle (use the constructor or a preset such as CartoonStyle.Figure1).", name);
        }
    }
}
