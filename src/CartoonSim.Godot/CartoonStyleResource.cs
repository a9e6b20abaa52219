using Godot;

namespace CartoonSim.Godot;

/// <summary>
/// A body's cartoon style as an inspector-editable Resource (save it as a .tres and share it between bodies). The
/// inspector sliders use each parameter's accepted range; <see cref="ToStyle"/> rejects values typed outside it with
/// a message naming the parameter. Godot registers script classes from the game's assembly only: declare
/// <c>[GlobalClass] public partial class MyStyle : CartoonStyleResource { }</c> in the game to create one in the editor.
/// </summary>
[GlobalClass]
public partial class CartoonStyleResource : Resource
{
    /// <summary>Inspector range hint of <see cref="Restitution"/> (min, max, step).</summary>
    public const string RestitutionHint = "0,1,0.01";

    /// <summary>Inspector range hint of <see cref="MaxStretch"/>.</summary>
    public const string MaxStretchHint = "1,100,0.01";

    /// <summary>Inspector range hint of <see cref="MinSquash"/>.</summary>
    public const string MinSquashHint = "0.01,1,0.01";

    /// <summary>Inspector range hint of <see cref="StretchRate"/>.</summary>
    public const string StretchRateHint = "0,1000,0.01";

    /// <summary>Inspector range hint of <see cref="SquashRate"/>.</summary>
    public const string SquashRateHint = "0.01,100,0.01";

    /// <summary>Inspector range hint of <see cref="RestSpeed"/>.</summary>
    public const string RestSpeedHint = "0,1000,0.01";

    private static readonly StyleParameters Defaults = StyleParameters.From(CartoonStyle.Default);

    /// <summary>Fraction of normal speed kept in a collision, in [0, 1].</summary>
    [Export(PropertyHint.Range, RestitutionHint)]
    public float Restitution { get; set; } = Defaults.Restitution;

    /// <summary>Maximum stretch in flight, in [1, 100].</summary>
    [Export(PropertyHint.Range, MaxStretchHint)]
    public float MaxStretch { get; set; } = Defaults.MaxStretch;

    /// <summary>Minimum squash in a collision, in [0.01, 1].</summary>
    [Export(PropertyHint.Range, MinSquashHint)]
    public float MinSquash { get; set; } = Defaults.MinSquash;

    /// <summary>How quickly stretch approaches its maximum with speed (s/m), in [0, 1000].</summary>
    [Export(PropertyHint.Range, StretchRateHint)]
    public float StretchRate { get; set; } = Defaults.StretchRate;

    /// <summary>Collision timing scale (1 keeps the squash rate continuous, higher is snappier), in [0.01, 100].</summary>
    [Export(PropertyHint.Range, SquashRateHint)]
    public float SquashRate { get; set; } = Defaults.SquashRate;

    /// <summary>Normal impact speed (m/s) under which a collision brings the body to rest, in [0, 1000].</summary>
    [Export(PropertyHint.Range, RestSpeedHint)]
    public float RestSpeed { get; set; } = Defaults.RestSpeed;

    /// <summary>The six values as one struct (reading or writing all of them).</summary>
    public StyleParameters Parameters
    {
        get => new(Restitution, MaxStretch, MinSquash, StretchRate, SquashRate, RestSpeed);
        set
        {
            Restitution = value.Restitution;
            MaxStretch = value.MaxStretch;
            MinSquash = value.MinSquash;
            StretchRate = value.StretchRate;
            SquashRate = value.SquashRate;
            RestSpeed = value.RestSpeed;
        }
    }

    /// <summary>The core style.</summary>
    /// <exception cref="System.ArgumentOutOfRangeException">A value is outside its range; the message lists every problem.</exception>
    public CartoonStyle ToStyle() => Parameters.ToStyle();
}
