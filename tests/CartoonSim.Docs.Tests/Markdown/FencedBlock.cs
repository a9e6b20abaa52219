using System;
using System.Collections.Generic;
using System.Linq;

namespace CartoonSim.Docs.Tests.Markdown;

/// <summary>One fenced code block of a Markdown file.</summary>
/// <param name="File">Path relative to the repository root, with forward slashes (e.g. <c>docs/model.md</c>).</param>
/// <param name="Line">1-based line of the block's first content line (the line after the opening fence).</param>
/// <param name="Language">The fence's info string up to the first space (<c>csharp</c>, <c>sh</c>, ...); empty when unlabelled.</param>
/// <param name="Code">The content, with the fence's indentation removed and <c>\n</c> line ends.</param>
/// <param name="Marker">The text of an HTML comment on the line before the opening fence (<c>snippet: run</c>), or null.</param>
public sealed record FencedBlock(string File, int Line, string Language, string Code, string? Marker)
{
    /// <summary>Where the block is, as <c>FILE:LINE</c> (the line of its first content line).</summary>
    public string Where => $"{File}:{Line}";

    /// <summary>The block's lines.</summary>
    public IReadOnlyList<string> Lines => Code.Split('\n');

    /// <summary>The words of a <c>snippet: ...</c> marker (<c>run</c>, <c>template=NAME</c>); empty without one.</summary>
    public IReadOnlyList<string> SnippetOptions =>
        Marker is { } m && m.StartsWith("snippet:", StringComparison.Ordinal)
            ? m["snippet:".Length..].Split(' ', StringSplitOptions.RemoveEmptyEntries)
            : [];

    /// <summary>The value of a <c>KEY=VALUE</c> snippet option, or null.</summary>
    public string? Option(string key) =>
        SnippetOptions.Where(o => o.StartsWith(key + "=", StringComparison.Ordinal)).Select(o => o[(key.Length + 1)..]).SingleOrDefault();

    /// <summary>Whether the snippet marker has the bare option <paramref name="flag"/>.</summary>
    public bool Has(string flag) => SnippetOptions.Contains(flag);

    /// <summary>The reason of a <c>not compiled: REASON</c> marker, or null when the block is not so marked.</summary>
    public string? NotCompiledReason =>
        Marker is { } m && m.StartsWith("not compiled:", StringComparison.Ordinal) ? m["not compiled:".Length..].Trim() : null;

    /// <inheritdoc />
    public override string ToString() => $"{Where} ```{Language}";
}
