using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;

namespace CartoonSim.Docs.Tests.Commands;

/// <summary>
/// One command of commands-not-run.txt: a documented command that the docs tests do not run, with the reason. A reason
/// <c>ci: ...</c> says .ci/run runs it (checked: .ci/run contains the command); <c>test: FILE NAME ...</c> says another
/// test runs it (checked: FILE exists and contains NAME); any other reason says why it cannot run here.
/// </summary>
/// <param name="Command">The command exactly as the docs write it (without its trailing comment).</param>
/// <param name="Reason">Why the docs tests do not run it.</param>
/// <param name="Line">Its 1-based line in the list.</param>
public sealed record NotRunEntry(string Command, string Reason, int Line)
{
    /// <summary>The list's path from the repository root.</summary>
    public const string ListPath = "tests/CartoonSim.Docs.Tests/commands-not-run.txt";

    /// <summary>Reads the list: a command line, then its reason on the next line, indented and starting with <c>-&gt;</c>; <c>#</c> lines are comments.</summary>
    public static IReadOnlyList<NotRunEntry> Read(string root)
    {
        string[] lines = File.ReadAllText(Path.Combine(root, ListPath)).ReplaceLineEndings("\n").Split('\n');
        var entries = new List<NotRunEntry>();
        for (int i = 0; i < lines.Length; i++)
        {
            string line = lines[i];
            if (line.Trim().Length == 0 || line.StartsWith('#'))
            {
                continue;
            }

            if (char.IsWhiteSpace(line[0]) || i + 1 >= lines.Length || !lines[i + 1].TrimStart().StartsWith("->", StringComparison.Ordinal))
            {
                throw new FormatException($"{ListPath}:{i + 1}: expected a command followed by an indented '-> reason' line; got '{line}'.");
            }

            entries.Add(new NotRunEntry(line.Trim(), lines[i + 1].TrimStart()[2..].Trim(), i + 1));
            i++;
        }

        return entries;
    }

    /// <summary>Whether the reason says .ci/run runs the command.</summary>
    public bool IsRunByCi => Reason.StartsWith("ci:", StringComparison.Ordinal);

    /// <summary>For a <c>test: FILE NAME</c> reason, the file and the test's name; else null.</summary>
    public (string File, string Test)? RunByTest =>
        Reason.StartsWith("test:", StringComparison.Ordinal) && Reason[5..].Trim().Split(' ') is [var file, var test, ..] ? (file, test) : null;
}
