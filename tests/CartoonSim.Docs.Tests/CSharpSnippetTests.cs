using System;
using System.Collections.Generic;
using System.Linq;
using CartoonSim.Docs.Tests.Markdown;
using CartoonSim.Docs.Tests.Snippets;
using NUnit.Framework;

namespace CartoonSim.Docs.Tests;

/// <summary>
/// Every ```csharp block of README.md, CONTRIBUTING.md and docs/*.md compiles (and runs where marked), so no snippet
/// can drift from the API. The convention, an HTML comment on the line before the fence:
/// <list type="bullet">
/// <item>no comment: the block is a whole C# file (its usings, then top-level statements or types);</item>
/// <item><c>&lt;!-- snippet: template=NAME --&gt;</c>: the block is spliced into Templates/NAME.cs, which declares what
/// the block uses without showing it (usings, the game's own <c>Draw</c>, ...);</item>
/// <item><c>&lt;!-- snippet: run --&gt;</c> (with or without a template): the program also runs, and its console output
/// must equal the next ```text block marked <c>&lt;!-- snippet: output --&gt;</c>, when the doc states one;</item>
/// <item><c>&lt;!-- not compiled: REASON --&gt;</c>: a deliberately partial block, listed with its reason.</item>
/// </list>
/// </summary>
public sealed class CSharpSnippetTests
{
    /// <summary>The blocks marked as not compiled, each with why (adding one is a deliberate change of this list).</summary>
    private static readonly string[] ExpectedNotCompiled = ["docs/engines.md: Stride.Engine"];

    private static readonly SnippetCompiler Compiler = new(RepoRoot.Path);

    private static IReadOnlyList<FencedBlock> Blocks { get; } = FencedBlocks.All(RepoRoot.Path);

    public static IEnumerable<TestCaseData> CompiledBlocks() =>
        Blocks.Where(b => b.Language == "csharp" && b.NotCompiledReason is null).Select(b => new TestCaseData(b).SetArgDisplayNames(b.Where));

    public static IEnumerable<TestCaseData> RunBlocks() =>
        Blocks.Where(b => b.Language == "csharp" && b.Has("run")).Select(b => new TestCaseData(b).SetArgDisplayNames(b.Where));

    [TestCaseSource(nameof(CompiledBlocks))]
    public void Snippet_Compiles_WithoutErrorsOrWarnings(FencedBlock block)
    {
        SnippetBuild build = Compiler.Compile(block);

        Assert.That(build.Problems, Is.Empty, $"{block.Where}: this ```csharp block does not compile (as compiled:)\n{build.Source}");
    }

    [TestCaseSource(nameof(RunBlocks))]
    public void Snippet_Runs_AndPrintsTheOutputItsDocStates(FencedBlock block)
    {
        SnippetBuild build = Compiler.Compile(block);
        Assume.That(build.Problems, Is.Empty, "compiles (see Snippet_Compiles_WithoutErrorsOrWarnings)");
        Assert.That(build.IsProgram, Is.True, $"{block.Where}: a block marked run has top-level statements");

        string output = SnippetRunner.Run(build, TimeSpan.FromSeconds(30));
        TestContext.Out.WriteLine(output);

        FencedBlock? stated = StatedOutput(block);
        if (stated is not null)
        {
            Assert.That(output, Is.EqualTo(stated.Code), $"{block.Where}: the program's output differs from the output stated at {stated.Where}");
        }
        else
        {
            Assert.That(output, Is.Empty, $"{block.Where}: the program prints, so its doc should state the output (a ```text block marked <!-- snippet: output --> after it)");
        }
    }

    [Test]
    public void OutputBlocks_EachFollowARunSnippet()
    {
        var orphans = Blocks.Where(b => b.Has("output"))
            .Where(o => Blocks.LastOrDefault(b => b.File == o.File && b.Line < o.Line && b.Language == "csharp") is not { } code || !code.Has("run") || StatedOutput(code) != o)
            .Select(o => o.Where)
            .ToArray();

        Assert.That(orphans, Is.Empty, "a block marked <!-- snippet: output --> states the output of the ```csharp block marked run just before it");
    }

    [Test]
    public void NotCompiledSnippets_AreOnlyTheListedOnes_EachWithItsReason()
    {
        FencedBlock[] marked = Blocks.Where(b => b.NotCompiledReason is not null).ToArray();
        foreach (FencedBlock b in marked)
        {
            TestContext.Out.WriteLine($"not compiled: {b.Where}: {b.NotCompiledReason}");
        }

        Assert.That(marked.Select(b => b.Language), Is.All.EqualTo("csharp"), "only C# blocks carry the not-compiled marker");
        Assert.That(marked.Select(b => b.NotCompiledReason!.Split(' ').Length), Is.All.GreaterThanOrEqualTo(5), "each says why in a sentence");
        Assert.That(
            marked.Select(b => $"{b.File}: {ExpectedNotCompiled.Select(e => e.Split(": ")[1]).FirstOrDefault(k => b.NotCompiledReason!.Contains(k, StringComparison.Ordinal)) ?? b.NotCompiledReason}"),
            Is.EquivalentTo(ExpectedNotCompiled),
            "the blocks that cannot compile here, by the thing they lack");
    }

    [Test]
    public void CodeBlocks_AreLabelledWithTheirLanguage()
    {
        string[] known = ["csharp", "sh", "json", "csv", "text"];
        string[] unlabelled = Blocks.Where(b => !known.Contains(b.Language)).Select(b => $"{b.Where} ```{b.Language}").ToArray();

        Assert.That(unlabelled, Is.Empty, $"every fenced block says what it is ({string.Join(", ", known)}), so no command or snippet escapes the docs tests");
    }

    [Test]
    public void Docs_HaveSnippets_ThatTheseTestsCompile()
    {
        Assert.That(CompiledBlocks().Count(), Is.GreaterThanOrEqualTo(8), "README, integration.md and engines.md hold at least this many C# blocks");
        Assert.That(RunBlocks().Count(), Is.GreaterThanOrEqualTo(3), "the README quick start and the integration.md loops run");
    }

    /// <summary>The output block stated for a run block: the first block after it, when marked output.</summary>
    private static FencedBlock? StatedOutput(FencedBlock code) =>
        Blocks.FirstOrDefault(b => b.File == code.File && b.Line > code.Line) is { } next && next.Has("output") ? next : null;
}
