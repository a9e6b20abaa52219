using System;
using System.Collections.Generic;

namespace CartoonSim.Scenes;

/// <summary>The named <see cref="CartoonStyle"/> presets a scene file may use instead of spelling out a style.</summary>
public static class StylePresets
{
    private static readonly (string Name, CartoonStyle Style)[] Presets =
    [
        ("figure1", CartoonStyle.Figure1),
        ("stiff", CartoonStyle.Stiff),
        ("soft", CartoonStyle.Soft),
        ("lightAndRigid", CartoonStyle.LightAndRigid),
        ("softAndHeavy", CartoonStyle.SoftAndHeavy),
        ("rigid", CartoonStyle.Rigid),
    ];

    /// <summary>The preset names, in documentation order.</summary>
    public static IReadOnlyList<string> Names { get; } = Array.ConvertAll(Presets, p => p.Name);

    /// <summary>Finds the preset called <paramref name="name"/> (case-sensitive, as written in scene files).</summary>
    public static bool TryGetStyle(string name, out CartoonStyle style)
    {
        foreach (var (presetName, presetStyle) in Presets)
        {
            if (string.Equals(presetName, name, StringComparison.Ordinal))
            {
                style = presetStyle;
                return true;
            }
        }

        style = default;
        return false;
    }

    /// <summary>Finds the name of the preset whose every parameter equals <paramref name="style"/>'s.</summary>
    public static bool TryGetName(in CartoonStyle style, out string name)
    {
        foreach (var (presetName, presetStyle) in Presets)
        {
            if (presetStyle == style)
            {
                name = presetName;
                return true;
            }
        }

        name = string.Empty;
        return false;
    }
}
