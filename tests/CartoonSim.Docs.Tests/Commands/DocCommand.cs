using System;
using System.Collections.Generic;
using System.Linq;
using CartoonSim.Docs.Tests.Markdown;

namespace CartoonSim.Docs.Tests.Commands;

/// <summary>One shell command of a ```sh block: a line (with <c>\</c> continuations joined), without its trailing <c># comment</c>.</summary>
/// <param name="Where">The Markdown file and line (<c>docs/figures.md:8</c>).</param>
/// <param name="Text">The command as written, trimmed, spaces inside it kept.</param>
public sealed record DocCommand(string Where, string Text)
{
    /// <summary>The shell languages whose blocks hold commands.</summary>
    public static readonly string[] ShellLanguages = ["sh", "bash", "console", "shell"];

    /// <summary>Every command of every shell block of the checked docs.</summary>
    public static IReadOnlyList<DocCommand> All(IEnumerable<FencedBlock> blocks) =>
        blocks.Where(b => ShellLanguages.Contains(b.Language)).SelectMany(Of).ToArray();

    /// <summary>The commands of one block.</summary>
    public static IEnumerable<DocCommand> Of(FencedBlock block)
    {
        ArgumentNullException.ThrowIfNull(block);
        IReadOnlyList<string> lines = block.Lines;
        for (int i = 0; i < lines.Count; i++)
        {
            int first = i;
            string text = lines[i];
            while (text.EndsWith('\\') && i + 1 < lines.Count)
            {
                text = text[..^1] + " " + lines[++i].Trim();
            }

            text = StripComment(text).Trim();
            if (text.Length > 0)
            {
                yield return new DocCommand($"{block.File}:{block.Line + first}", text);
            }
        }
    }

    /// <summary>The words of the command (single and double quotes group, and are removed).</summary>
    public IReadOnlyList<string> Words()
    {
        var words = new List<string>();
        var word = new System.Text.StringBuilder();
        char quote = '\0';
        bool inWord = false;
        foreach (char c in Text)
        {
            if (quote != '\0')
            {
                if (c == quote)
                {
                    quote = '\0';
                }
                else
                {
                    word.Append(c);
                }
            }
            else if (c is '\'' or '"')
            {
                quote = c;
                inWord = true;
            }
            else if (char.IsWhiteSpace(c))
            {
                if (inWord)
                {
                    words.Add(word.ToString());
                    word.Clear();
                    inWord = false;
                }
            }
            else
            {
                word.Append(c);
                inWord = true;
            }
        }

        if (inWord)
        {
            words.Add(word.ToString());
        }

        return words;
    }

    /// <summary>The line up to a <c>#</c> that starts a word outside quotes.</summary>
    private static string StripComment(string line)
    {
        char quote = '\0';
        for (int i = 0; i < line.Length; i++)
        {
            char c = line[i];
            if (quote != '\0')
            {
                quote = c == quote ? '\0' : quote;
            }
            else if (c is '\'' or '"')
            {
                quote = c;
            }
            else if (c == '#' && (i == 0 || char.IsWhiteSpace(line[i - 1])))
            {
                return line[..i];
            }
        }

        return line;
    }
}
