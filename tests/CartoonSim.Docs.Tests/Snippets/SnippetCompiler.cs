using System;
using System.Collections.Generic;
using System.Collections.Immutable;
using System.IO;
using System.Linq;
using CartoonSim.Docs.Tests.Markdown;
using Microsoft.CodeAnalysis;
using Microsoft.CodeAnalysis.CSharp;
using Microsoft.CodeAnalysis.CSharp.Syntax;

namespace CartoonSim.Docs.Tests.Snippets;

/// <summary>
/// Compiles a ```csharp block of the docs with Roslyn, as a game project of this repository would compile it: C#
/// latest, nullable on, warnings reported, against the core, the scene package, the engine shims and their engine
/// packages (every assembly this test loads except the sample programs). A block is a whole file (usings, then
/// top-level statements or types) unless its marker names a template (<c>snippet: template=NAME</c>): the file
/// <c>tests/CartoonSim.Docs.Tests/Templates/NAME.cs</c>, whose line <c>// &lt;snippet /&gt;</c> the block replaces.
/// Snippet lines carry <c>#line</c> directives, so every problem is reported at its line in the Markdown file.
/// </summary>
public sealed class SnippetCompiler
{
    /// <summary>The line of a template that the snippet replaces.</summary>
    public const string Placeholder = "// <snippet />";

    /// <summary>Assemblies of this test's output that snippets do not see: the sample programs and the test itself.</summary>
    private static readonly string[] HiddenPrefixes = ["CartoonSim.Demo", "CartoonSim.Breakout", "CartoonSim.MonoGameSample", "CartoonSim.JitterDemo", "CartoonSim.Rendering", "CartoonSim.Docs.Tests"];

    /// <summary>
    /// Warnings a snippet may raise: a variable a snippet declares to show a value (<c>Matrix4x4 model = ...</c>) that
    /// the snippet then leaves to the reader's code (CS0219, CS0168), and a template's helper a given snippet does not
    /// call (CS8321).
    /// </summary>
    private static readonly ImmutableDictionary<string, ReportDiagnostic> Allowed = new Dictionary<string, ReportDiagnostic>
    {
        ["CS0219"] = ReportDiagnostic.Suppress,
        ["CS0168"] = ReportDiagnostic.Suppress,
        ["CS8321"] = ReportDiagnostic.Suppress,
    }.ToImmutableDictionary();

    private static readonly Lazy<MetadataReference[]> s_references = new(() =>
        ((string)AppContext.GetData("TRUSTED_PLATFORM_ASSEMBLIES")!).Split(Path.PathSeparator)
            .Where(p => p.EndsWith(".dll", StringComparison.OrdinalIgnoreCase))
            .Where(p => !HiddenPrefixes.Any(h => Path.GetFileName(p).StartsWith(h, StringComparison.Ordinal)))
            .Select(p => (MetadataReference)MetadataReference.CreateFromFile(p))
            .ToArray());

    private readonly string _root;

    /// <summary>A compiler for the docs of the repository at <paramref name="root"/>.</summary>
    public SnippetCompiler(string root) => _root = root;

    /// <summary>Compiles <paramref name="block"/> (a ```csharp block).</summary>
    public SnippetBuild Compile(FencedBlock block)
    {
        ArgumentNullException.ThrowIfNull(block);
        string snippet = $"#line {block.Line} \"{block.File}\"\n{block.Code}#line default\n";
        string source, path;
        if (block.Option("template") is { } template)
        {
            path = Path.Combine(_root, "tests", "CartoonSim.Docs.Tests", "Templates", template + ".cs");
            if (!File.Exists(path))
            {
                return new SnippetBuild([$"{block.Where}: the marker names template '{template}', but {path} does not exist."], [], false, "");
            }

            string text = File.ReadAllText(path).ReplaceLineEndings("\n");
            if (!text.Contains(Placeholder, StringComparison.Ordinal))
            {
                return new SnippetBuild([$"{block.Where}: template {path} has no line '{Placeholder}'."], [], false, text);
            }

            source = text.Replace(Placeholder, snippet, StringComparison.Ordinal);
        }
        else
        {
            path = block.File;
            source = snippet;
        }

        var options = new CSharpParseOptions(LanguageVersion.Latest);
        SyntaxTree tree = CSharpSyntaxTree.ParseText(source, options, path);
        bool isProgram = tree.GetRoot().DescendantNodes().OfType<GlobalStatementSyntax>().Any();
        var compilation = CSharpCompilation.Create(
            "Snippet_" + Path.GetFileNameWithoutExtension(block.File).Replace('-', '_') + "_" + block.Line,
            [tree],
            s_references.Value,
            new CSharpCompilationOptions(isProgram ? OutputKind.ConsoleApplication : OutputKind.DynamicallyLinkedLibrary)
                .WithNullableContextOptions(NullableContextOptions.Enable)
                .WithSpecificDiagnosticOptions(Allowed)
                .WithOptimizationLevel(OptimizationLevel.Debug));

        using var image = new MemoryStream();
        var emit = compilation.Emit(image);
        string[] problems = emit.Diagnostics
            .Where(d => d.Severity is DiagnosticSeverity.Error or DiagnosticSeverity.Warning)
            .Select(Describe)
            .ToArray();
        return new SnippetBuild(problems, emit.Success ? image.ToArray() : [], isProgram, source);
    }

    private string Describe(Diagnostic d)
    {
        FileLinePositionSpan at = d.Location.GetMappedLineSpan();
        string file = at.Path.StartsWith(_root, StringComparison.Ordinal) ? Path.GetRelativePath(_root, at.Path).Replace('\\', '/') : at.Path;
        string severity = d.Severity == DiagnosticSeverity.Error ? "error" : "warning";
        return $"{file}:{at.StartLinePosition.Line + 1}: {severity} {d.Id}: {d.GetMessage(System.Globalization.CultureInfo.InvariantCulture)}";
    }
}
