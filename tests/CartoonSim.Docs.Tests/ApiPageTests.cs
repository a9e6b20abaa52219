using System;
using System.Collections.Generic;
using System.IO;
using System.Text.RegularExpressions;
using NUnit.Framework;

namespace CartoonSim.Docs.Tests;

/// <summary>
/// docs/api.md is the core on one page: every public type and every public member of <c>CartoonWorld</c> that the
/// compiler's tracked list (PublicAPI.Unshipped.txt) holds is named on it, in backticks.
/// </summary>
public sealed partial class ApiPageTests
{
    private static readonly string Page = File.ReadAllText(Path.Combine(RepoRoot.Path, "docs", "api.md"));

    private static readonly string[] Tracked = File.ReadAllLines(Path.Combine(RepoRoot.Path, "src", "CartoonSim", "PublicAPI.Unshipped.txt"));

    [Test]
    public void ApiPage_NamesEveryCartoonWorldMember_TheCompilerTracks()
    {
        var members = new SortedSet<string>(StringComparer.Ordinal);
        foreach (string line in Tracked)
        {
            Match m = WorldMember().Match(line);
            if (m.Success)
            {
                members.Add(m.Groups["name"].Value);
            }
        }

        var missing = new List<string>();
        foreach (string name in members)
        {
            string shown = name == "CartoonWorld" ? "CartoonWorld(" : name;
            if (!Page.Contains("`" + shown, StringComparison.Ordinal))
            {
                missing.Add(name);
            }
        }

        Assert.That(members, Has.Count.GreaterThan(60), "CartoonWorld's members were read from PublicAPI.Unshipped.txt");
        Assert.That(missing, Is.Empty, "public CartoonWorld members not named on docs/api.md");
    }

    [Test]
    public void ApiPage_NamesEveryPublicType_TheCompilerTracks()
    {
        var missing = new List<string>();
        int types = 0;
        foreach (string line in Tracked)
        {
            // A type's own line is its full name alone: no member arrow, no parameters, no modifiers.
            if (line.Length == 0 || line.StartsWith('#') || line.Contains(' ', StringComparison.Ordinal) || line.Contains('(', StringComparison.Ordinal))
            {
                continue;
            }

            string name = line["CartoonSim.".Length..];
            if (name.StartsWith("CartoonWorld.", StringComparison.Ordinal))
            {
                name = name["CartoonWorld.".Length..];
            }

            types++;
            if (!Page.Contains("`" + name + "`", StringComparison.Ordinal))
            {
                missing.Add(name);
            }
        }

        Assert.That(types, Is.GreaterThan(25), "the public types were read from PublicAPI.Unshipped.txt");
        Assert.That(missing, Is.Empty, "public types not named on docs/api.md");
    }

    // "CartoonSim.CartoonWorld.Name(...", "CartoonSim.CartoonWorld.Name.get", "const CartoonSim.CartoonWorld.Name = ..."
    [GeneratedRegex(@"^(?:const |static )?CartoonSim\.CartoonWorld\.(?<name>[A-Za-z]+)(?:[.( ]|$)")]
    private static partial Regex WorldMember();
}
