using System.Collections.Generic;

namespace CartoonSim.Docs.Tests.Snippets;

/// <summary>The result of compiling one C# snippet.</summary>
/// <param name="Problems">Errors and warnings, each as <c>FILE:LINE: error CSxxxx: message</c>, located in the Markdown file for snippet lines.</param>
/// <param name="Image">The compiled assembly (empty when there are errors).</param>
/// <param name="IsProgram">Whether the snippet has top-level statements (so it can run).</param>
/// <param name="Source">The C# text handed to the compiler (template and snippet), for failure messages.</param>
public sealed record SnippetBuild(IReadOnlyList<string> Problems, byte[] Image, bool IsProgram, string Source);
