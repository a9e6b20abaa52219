using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;

namespace CartoonSim.Docs.Tests.Markdown;

/// <summary>Reads the fenced code blocks of the checked Markdown files (CommonMark fences: ``` or ~~~, possibly indented in a list).</summary>
public static partial class FencedBlocks
{
    /// <summary>The Markdown files whose blocks are checked: the README, CONTRIBUTING and every page of docs/.</summary>
    public static IReadOnlyList<string> CheckedFiles(string root) =>
        new[] { "README.md", "CONTRIBUTING.md" }
            .Concat(Directory.GetFiles(Path.Combine(root, "docs"), "*.md").Select(f => "docs/" + Path.GetFileName(f)).Order(StringComparer.Ordinal))
            .ToArray();

    /// <summary>Every fenced block of every checked file.</summary>
    public static IReadOnlyList<FencedBlock> All(string root) => CheckedFiles(root).SelectMany(f => Read(root, f)).ToArray();

    /// <summary>The fenced blocks of one file (<paramref name="relativePath"/> from <paramref name="root"/>).</summary>
    public static IReadOnlyList<FencedBlock> Read(string root, string relativePath)
    {
        string[] lines = File.ReadAllText(Path.Combine(root, relativePath)).ReplaceLineEndings("\n").Split('\n');
        var blocks = new List<FencedBlock>();
        for (int i = 0; i < lines.Length; i++)
        {
            Match open = Fence().Match(lines[i]);
            if (!open.Success)
            {
                continue;
            }

            string indent = open.Groups["indent"].Value, fence = open.Groups["fence"].Value;
            string language = open.Groups["info"].Value.Trim().Split(' ', 2)[0];
            string? marker = MarkerBefore(lines, i);
            var content = new List<string>();
            int j = i + 1;
            for (; j < lines.Length; j++)
            {
                Match close = Fence().Match(lines[j]);
                if (close.Success && close.Groups["fence"].Value.StartsWith(fence, StringComparison.Ordinal) && close.Groups["info"].Value.Trim().Length == 0)
                {
                    break;
                }

                content.Add(lines[j].StartsWith(indent, StringComparison.Ordinal) ? lines[j][indent.Length..] : lines[j].TrimStart());
            }

            if (j == lines.Length)
            {
                throw new FormatException($"{relativePath}:{i + 1}: the fence {fence} is never closed.");
            }

            blocks.Add(new FencedBlock(relativePath, i + 2, language, content.Count == 0 ? "" : string.Join('\n', content) + "\n", marker));
            i = j;
        }

        return blocks;
    }

    /// <summary>The HTML comment on the last non-blank line before line <paramref name="fence"/>, without its delimiters.</summary>
    private static string? MarkerBefore(string[] lines, int fence)
    {
        for (int k = fence - 1; k >= 0; k--)
        {
            string line = lines[k].Trim();
            if (line.Length == 0)
            {
                continue;
            }

            Match m = Comment().Match(line);
            return m.Success ? m.Groups["text"].Value.Trim() : null;
        }

        return null;
    }

    [GeneratedRegex(@"^(?<indent>\s*)(?<fence>```+|~~~+)(?<info>[^`]*)$")]
    private static partial Regex Fence();

    [GeneratedRegex(@"^<!--(?<text>.*)-->$")]
    private static partial Regex Comment();
}
