using System;
using System.Collections.Generic;
using System.IO;
using System.Text.RegularExpressions;
using CartoonSim.Docs.Tests.Markdown;
using NUnit.Framework;

namespace CartoonSim.Docs.Tests;

/// <summary>Every relative link of README.md, CONTRIBUTING.md and docs/*.md names a file or folder of the repository.</summary>
public sealed partial class LinkTests
{
    [Test]
    public void RelativeLinks_NameExistingFiles()
    {
        var broken = new List<string>();
        int checkedLinks = 0;
        foreach (string file in FencedBlocks.CheckedFiles(RepoRoot.Path))
        {
            string dir = Path.GetDirectoryName(Path.Combine(RepoRoot.Path, file))!;
            string[] lines = File.ReadAllLines(Path.Combine(RepoRoot.Path, file));
            bool inFence = false;
            for (int i = 0; i < lines.Length; i++)
            {
                if (lines[i].TrimStart().StartsWith("```", StringComparison.Ordinal))
                {
                    inFence = !inFence;
                }

                if (inFence)
                {
                    continue;
                }

                foreach (Match m in Link().Matches(lines[i]))
                {
                    string target = m.Groups["target"].Value.Split('#')[0];
                    if (target.Length == 0 || target.Contains("://", StringComparison.Ordinal) || target.StartsWith("mailto:", StringComparison.Ordinal))
                    {
                        continue;
                    }

                    checkedLinks++;
                    string path = Path.GetFullPath(Path.Combine(dir, target));
                    if (!File.Exists(path) && !Directory.Exists(path))
                    {
                        broken.Add($"{file}:{i + 1}: {m.Groups["target"].Value}");
                    }
                }
            }
        }

        Assert.That(checkedLinks, Is.GreaterThan(20), "the docs' relative links were found");
        Assert.That(broken, Is.Empty, "links to files that do not exist");
    }

    /// <summary>
    /// A page named in running text ("see reliability.md", "as DESIGN.md requires") is a reference too, though no link
    /// checks it: every name ending in .md outside code blocks is a file beside the page, under the repository root, or
    /// under docs/.
    /// </summary>
    [Test]
    public void MentionedMarkdownFiles_Exist_WhetherLinkedOrNot()
    {
        var missing = new List<string>();
        int mentions = 0;
        foreach (string file in FencedBlocks.CheckedFiles(RepoRoot.Path))
        {
            string dir = Path.GetDirectoryName(Path.Combine(RepoRoot.Path, file))!;
            string[] lines = File.ReadAllLines(Path.Combine(RepoRoot.Path, file));
            bool inFence = false;
            for (int i = 0; i < lines.Length; i++)
            {
                if (lines[i].TrimStart().StartsWith("```", StringComparison.Ordinal))
                {
                    inFence = !inFence;
                }

                if (inFence)
                {
                    continue;
                }

                foreach (Match m in MarkdownName().Matches(lines[i]))
                {
                    string name = m.Value;
                    if (name.Contains("://", StringComparison.Ordinal))
                    {
                        continue;
                    }

                    mentions++;
                    string[] candidates = [Path.Combine(dir, name), Path.Combine(RepoRoot.Path, name), Path.Combine(RepoRoot.Path, "docs", name)];
                    if (!Array.Exists(candidates, File.Exists))
                    {
                        missing.Add($"{file}:{i + 1}: {name}");
                    }
                }
            }
        }

        Assert.That(mentions, Is.GreaterThan(20), "the docs' mentions of pages were found");
        Assert.That(missing, Is.Empty, "pages the docs name that do not exist");
    }

    [GeneratedRegex(@"\]\((?<target>[^)\s]+)\)")]
    private static partial Regex Link();

    [GeneratedRegex(@"(?<![\w./:-])[\w./-]*[\w-]\.md\b")]
    private static partial Regex MarkdownName();
}
