using System;
using System.IO;

namespace CartoonSim.Demo;

/// <summary>Finds repository folders from wherever the program runs (bin/, tests, the repo root).</summary>
public static class RepoPaths
{
    /// <summary>The nearest <c>samples/scenes</c> folder at or above <paramref name="start"/> (default: the app's base directory), or null.</summary>
    public static string? FindScenesDirectory(string? start = null)
    {
        for (var dir = new DirectoryInfo(start ?? AppContext.BaseDirectory); dir is not null; dir = dir.Parent)
        {
            string candidate = Path.Combine(dir.FullName, "samples", "scenes");
            if (Directory.Exists(candidate))
            {
                return candidate;
            }
        }

        return null;
    }
}
