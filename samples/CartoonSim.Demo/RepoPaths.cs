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

    /// <summary>The folder <paramref name="relative"/> (e.g. <c>docs/data/benchmarks</c>) of the nearest repository at or above <paramref name="start"/>, or null.</summary>
    public static string? FindRepositoryFolder(string relative, string? start = null)
    {
        for (var dir = new DirectoryInfo(start ?? AppContext.BaseDirectory); dir is not null; dir = dir.Parent)
        {
            string candidate = Path.Combine(dir.FullName, relative);
            if (Directory.Exists(candidate))
            {
                return candidate;
            }
        }

        return null;
    }
}
