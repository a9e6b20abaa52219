using System;
using System.Collections.Generic;
using System.IO;

namespace CartoonSim.Demo.Interactive;

/// <summary>One entry of the scene picker: one or more scene files shown side by side.</summary>
/// <param name="Label">Shown in the picker.</param>
/// <param name="Files">Scene files (paths or shipped names).</param>
public sealed record DemoScene(string Label, IReadOnlyList<string> Files);

/// <summary>The demo's scene picker entries, all read from samples/scenes/*.json like <c>simulate</c>.</summary>
public static class DemoScenes
{
    /// <summary>The paper's scenes and the playground; <paramref name="extra"/> (from --scene) first when given.</summary>
    public static List<DemoScene> All(string? extra)
    {
        var list = new List<DemoScene>
        {
            new("Figure 1: vertical bounce", ["figure1.json"]),
            new("Figures 2 + 3: stiff vs soft cylinder", ["figure2.json", "figure3.json"]),
            new("Figure 5: angled cylinder", ["figure5.json"]),
            new("Figure 7: corner", ["figure7.json"]),
            new("Playground: throw bodies (click)", ["playground.json"]),
            new("Ball in box", ["ball-in-box.json"]),
        };
        if (extra is not null)
        {
            list.Insert(0, new DemoScene("File: " + Path.GetFileName(extra), extra.Split(',', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries)));
        }

        return list;
    }
}
