using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Xml.Linq;

namespace CartoonSim.PackageTests;

/// <summary>Facts about the repository the package tests read: its root, its one version, its package ids.</summary>
internal static class Repository
{
    /// <summary>The folder holding CartoonSim.sln, above the test's output.</summary>
    public static string Root()
    {
        var dir = new DirectoryInfo(AppContext.BaseDirectory);
        while (dir is not null && !File.Exists(Path.Combine(dir.FullName, "CartoonSim.sln")))
        {
            dir = dir.Parent;
        }

        return dir?.FullName ?? throw new InvalidOperationException("CartoonSim.sln not found above " + AppContext.BaseDirectory);
    }

    /// <summary>The one package version, from Directory.Build.props.</summary>
    public static string Version(string root) =>
        XDocument.Load(Path.Combine(root, "Directory.Build.props")).Descendants("Version").Single().Value.Trim();

    /// <summary>The PackageId of every project under src/.</summary>
    public static IReadOnlyList<string> PackageIds(string root) =>
        Directory.GetFiles(Path.Combine(root, "src"), "*.csproj", SearchOption.AllDirectories)
            .Select(p => XDocument.Load(p).Descendants("PackageId").Select(e => e.Value.Trim()).SingleOrDefault() ?? Path.GetFileNameWithoutExtension(p))
            .Order(StringComparer.Ordinal)
            .ToArray();
}
