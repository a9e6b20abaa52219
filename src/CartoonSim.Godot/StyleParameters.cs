using System;
using System.Collections.Generic;
using System.Globalization;

namespace CartoonSim.Godot;

/// <summary>
/// The six style parameters of the paper as plain values, the way an inspector edits them (any value can be typed),
/// with the accepted ranges and readable problems. <see cref="CartoonStyleResource"/> stores these; this struct holds
/// the checks so they run without the engine.
/// </summary>
/// <param name="Restitution">Fraction of normal speed kept in a collision, in [0, 1].</param>
/// <param name="MaxStretch">Maximum stretch in flight, in [1, 100].</param>
/// <param name="MinSquash">Minimum squash in a collision, in [0.01, 1].</param>
/// <param name="StretchRate">How quickly stretch approaches its maximum with speed (s/m), in [0, 1000].</param>
/// <param name="SquashRate">Collision timing scale, in [0.01, 100].</param>
/// <param name="RestSpeed">Normal impact speed (m/s) under which a collision brings the body to rest, in [0, 1000].</param>
public readonly record struct StyleParameters(float Restitution, float MaxStretch, float MinSquash, float StretchRate, float SquashRate, float RestSpeed)
{
    /// <summary>Accepted range of <see cref="Restitution"/>.</summary>
    public static readonly (float Min, float Max) RestitutionRange = (0f, 1f);

    /// <summary>Accepted range of <see cref="MaxStretch"/>.</summary>
    public static readonly (float Min, float Max) MaxStretchRange = (1f, CartoonStyle.MaxStretchLimit);

    /// <summary>Accepted range of <see cref="MinSquash"/>.</summary>
    public static readonly (float Min, float Max) MinSquashRange = (CartoonStyle.MinSquashLimit, 1f);

    /// <summary>Accepted range of <see cref="StretchRate"/>.</summary>
    public static readonly (float Min, float Max) StretchRateRange = (0f, 1000f);

    /// <summary>Accepted range of <see cref="SquashRate"/>.</summary>
    public static readonly (float Min, float Max) SquashRateRange = (CartoonStyle.MinSquashRate, 100f);

    /// <summary>Accepted range of <see cref="RestSpeed"/>.</summary>
    public static readonly (float Min, float Max) RestSpeedRange = (0f, 1000f);

    /// <summary>The parameters of <paramref name="style"/>.</summary>
    public static StyleParameters From(in CartoonStyle style) =>
        new(style.Restitution, style.MaxStretch, style.MinSquash, style.StretchRate, style.SquashRate, style.RestSpeed);

    /// <summary>
    /// One line per parameter outside its range (empty when the style is valid), each naming the parameter, its
    /// accepted range and the value, e.g. <c>MaxStretch must be in [1, 100]; got 0.5.</c>
    /// </summary>
    public IReadOnlyList<string> Problems()
    {
        var problems = new List<string>();
        Check(problems, nameof(Restitution), Restitution, RestitutionRange);
        Check(problems, nameof(MaxStretch), MaxStretch, MaxStretchRange);
        Check(problems, nameof(MinSquash), MinSquash, MinSquashRange);
        Check(problems, nameof(StretchRate), StretchRate, StretchRateRange);
        Check(problems, nameof(SquashRate), SquashRate, SquashRateRange);
        Check(problems, nameof(RestSpeed), RestSpeed, RestSpeedRange);
        return problems;
    }

    /// <summary>The core style for these parameters.</summary>
    /// <exception cref="ArgumentOutOfRangeException">A parameter is outside its range (or NaN); the message lists every problem and the parameter name is the first bad one.</exception>
    public CartoonStyle ToStyle()
    {
        IReadOnlyList<string> problems = Problems();
        if (problems.Count > 0)
        {
            string first = problems[0];
            throw new ArgumentOutOfRangeException(first[..first.IndexOf(' ', StringComparison.Ordinal)], "Invalid cartoon style: " + string.Join(" ", problems));
        }

        return new CartoonStyle(Restitution, MaxStretch, MinSquash, StretchRate, SquashRate, RestSpeed);
    }

    private static void Check(List<string> problems, string name, float value, (float Min, float Max) range)
    {
        if (!(value >= range.Min && value <= range.Max))
        {
            problems.Add(string.Create(CultureInfo.InvariantCulture, $"{name} must be in [{range.Min}, {range.Max}]; got {value}."));
        }
    }
}
