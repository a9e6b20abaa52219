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
    public bool IsValid => MaxStretch >= 1f && MinSquash > 0f && SquashRate > 0f;

    /// <summary>Returns a copy with a different restitution.</summary>
    public CartoonStyle WithRestitution(float restitution) => new(restitution, MaxStretch, MinSquash, StretchRate, SquashRate, RestSpeed);

    /// <summary>Returns a copy with different stretch and squash limits.</summary>
    public CartoonStyle WithLimits(float maxStretch, float minSquash) => new(Restitution, maxStretch, minSquash, StretchRate, SquashRate, RestSpeed);

    /// <summary>Returns a copy with different stretch and squash rates.</summary>
    public CartoonStyle WithRates(float stretchRate, float squashRate) => new(Restitution, MaxStretch, MinSquash, stretchRate, squashRate, RestSpeed);

    /// <summary>Returns a copy with a different rest speed.</summary>
    public CartoonStyle WithRestSpeed(float restSpeed) => new(Restitution, MaxStretch, MinSquash, StretchRate, SquashRate, restSpeed);

    internal static void ThrowIfInvalid(in CartoonStyle style, string name)
    {
        if (!style.IsValid)
        {
            throw new ArgumentException($"{name} is not a valid CartoonStyle (use the constructor or a preset such as CartoonStyle.Figure1).", name);
        }
    }
}
