using System;
using System.Collections.Generic;
using System.IO;

namespace CartoonSim.Demo.Interactive;

/// <summary>One entry of the scene picker: one or more scene files shown side by side.</summary>
/// <param name="Label">Shown in the picker.</param>
/// <param name="Files">Scene files (paths or shipped names).</param>
/// <param name="Loops">Starts over once it has settled (<see cref="SceneLoop"/>), like the paper's figures.</param>
public sealed record DemoScene(string Label, IReadOnlyList<string> Files, bool Loops = false);

/// <summary>The demo's scene picker entries, all read from samples/scenes/*.json like <c>simulate</c>.</summary>
public static class DemoScenes
{
    /// <summary>The paper's scenes (they loop), the playground, the ball in a box, and the body-body scenes (ball pit, billiards: they loop); <paramref name="extra"/> (from --scene) first when given.</summary>
    public static List<DemoScene> All(string? extra)
    {
        var list = new List<DemoScene>
        {
            new("Figure 1: vertical bounce", ["figure1.json"], Loops: true),
            new("Figures 2 + 3: stiff vs soft cylinder", ["figure2.json", "figure3.json"], Loops: true),
            new("Figure 5: angled cylinder", ["figure5.json"], Loops: true),
            new("Figure 7: corner", ["figure7.json"], Loops: true),
            new("Playground: throw bodies (click)", ["playground.json"]),
            new("Ball in box", ["ball-in-box.json"]),
            new("Ball pit: 300 bodies into a box", ["ball-pit.json"], Loops: true),
            new("Billiards: the break", ["billiards.json"], Loops: true),
        };
        if (extra is not null)
        {
            string[] files = extra.Split(',', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries);
            int known = list.FindIndex(s => SameFiles(s.Files, files));
            DemoScene first = known >= 0 ? list[known] : new DemoScene("File: " + Path.GetFileName(extra), files);
            if (known >= 0)
            {
                list.RemoveAt(known); // a shipped scene named by --scene keeps its label and its looping
            }

            list.Insert(0, first);
        }

        return list;
    }

    private static bool SameFiles(IReadOnlyList<string> a, IReadOnlyList<string> b)
    {
        if (a.Count != b.Count)
        {
            return false;
        }

        for (int i = 0; i < a.Count; i++)
        {
            if (Path.GetFullPath(SceneFiles.Resolve(a[i])) != Path.GetFullPath(SceneFiles.Resolve(b[i])))
            {
                return false;
            }
        }

        return true;
    }
}
