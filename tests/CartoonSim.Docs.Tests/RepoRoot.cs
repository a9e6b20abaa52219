using System;
using System.IO;

namespace CartoonSim.Docs.Tests;

/// <summary>The repository's root folder (the one holding CartoonSim.sln), found above the test's output folder.</summary>
public static class RepoRoot
{
    /// <summary>The root's full path.</summary>
    public static string Path { get; } = Find();

    private static string Find()
    {
        for (DirectoryInfo? d = new(AppContext.BaseDirectory); d is not null; d = d.Parent)
        {
            if (File.Exists(System.IO.Path.Combine(d.FullName, "CartoonSim.sln")))
            {
                return d.FullName;
            }
        }

        throw new DirectoryNotFoundException("CartoonSim.sln not found above " + AppContext.BaseDirectory);
    }
}
