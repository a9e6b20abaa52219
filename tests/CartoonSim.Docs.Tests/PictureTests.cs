using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using CartoonSim.Docs.Tests.Commands;
using CartoonSim.Docs.Tests.Markdown;
using CartoonSim.Docs.Tests.Pictures;
using NUnit.Framework;

namespace CartoonSim.Docs.Tests;

/// <summary>
/// Every picture of docs/images is drawn by scripts/draw-pictures.sh, and the committed one is what it draws today:
/// each of the script's commands runs (as the sample program this project built, with the script's output folder
/// in a temporary directory) and every PNG is compared with the committed one (<see cref="PictureDifference"/>:
/// re-rendering and comparing pixels, rather than hashing inputs, checks what a reader sees, whatever changed).
/// </summary>
[NonParallelizable]
public sealed partial class PictureTests
{
    private const string Script = "scripts/draw-pictures.sh";

    private static string Images => Path.Combine(RepoRoot.Path, "docs", "images");

    [Test]
    public void CommittedPictures_AreWhatTheScriptDraws()
    {
        string work = Path.Combine(Path.GetTempPath(), "cartoonsim-pictures-" + Guid.NewGuid().ToString("N")[..8]);
        string drawnDir = Path.Combine(work, "drawn");
        try
        {
            Directory.CreateDirectory(drawnDir);
            IReadOnlyList<DocCommand> commands = ScriptCommands(drawnDir);
            Assert.That(commands, Has.Count.GreaterThanOrEqualTo(2), $"{Script} runs the demo's figures and the MonoGame sample");
            foreach (DocCommand command in commands)
            {
                SampleInvocation run = SampleInvocation.Parse(command) ?? throw new AssertionException($"{command.Where}: not a sample program: {command.Text}");
                (int code, string output, TimeSpan took) = run.Run(work, TimeSpan.FromSeconds(180));
                TestContext.Out.WriteLine($"{command.Text}\n  -> exit {code} in {took.TotalSeconds:F1} s\n{output}");
                Assert.That(code, Is.Zero, $"{command.Where} failed:\n{output}");
            }

            string[] drawn = Directory.GetFiles(drawnDir, "*.png").Select(Path.GetFileName).Order(StringComparer.Ordinal).ToArray()!;
            string[] committed = Directory.GetFiles(Images, "*.png").Select(Path.GetFileName).Order(StringComparer.Ordinal).ToArray()!;
            Assert.That(committed.Except(drawn), Is.Empty, $"pictures of docs/images that {Script} does not draw (draw them there, or delete them)");
            Assert.That(drawn.Except(committed), Is.Empty, $"pictures {Script} draws that are not committed (commit them, or stop drawing them)");

            var stale = new List<string>();
            foreach (string name in committed)
            {
                PictureDifference diff = PictureDifference.Of(Path.Combine(Images, name), Path.Combine(drawnDir, name));
                TestContext.Out.WriteLine($"{name}: {diff}");
                if (!diff.IsSame)
                {
                    stale.Add($"docs/images/{name}: {diff}");
                }
            }

            Assert.That(stale, Is.Empty, $"stale pictures: redraw them with `bash {Script}`, look at each, and commit them");
        }
        finally
        {
            Directory.Delete(work, recursive: true);
        }
    }

    [Test]
    public void EveryPicture_IsShownByADoc_AndEveryPictureADocShowsExists()
    {
        var shown = new HashSet<string>(StringComparer.Ordinal);
        var missing = new List<string>();
        foreach (string file in FencedBlocks.CheckedFiles(RepoRoot.Path))
        {
            string dir = Path.GetDirectoryName(Path.Combine(RepoRoot.Path, file))!;
            string[] lines = File.ReadAllLines(Path.Combine(RepoRoot.Path, file));
            for (int i = 0; i < lines.Length; i++)
            {
                foreach (Match m in ImageLink().Matches(lines[i]))
                {
                    string target = Path.GetFullPath(Path.Combine(dir, m.Groups["path"].Value));
                    shown.Add(target);
                    if (!File.Exists(target))
                    {
                        missing.Add($"{file}:{i + 1}: {m.Groups["path"].Value}");
                    }
                }
            }
        }

        string[] unshown = Directory.GetFiles(Images, "*.png").Where(p => !shown.Contains(Path.GetFullPath(p))).Select(Path.GetFileName).ToArray()!;
        Assert.That(missing, Is.Empty, "pictures the docs show that do not exist");
        Assert.That(unshown, Is.Empty, "pictures of docs/images that no page of README.md, CONTRIBUTING.md or docs/ shows");
    }

    /// <summary>The script's commands (the lines that run a program), with its output folder replaced by <paramref name="outDir"/>.</summary>
    private static IReadOnlyList<DocCommand> ScriptCommands(string outDir)
    {
        string[] lines = File.ReadAllLines(Path.Combine(RepoRoot.Path, Script));
        var commands = new List<DocCommand>();
        for (int i = 0; i < lines.Length; i++)
        {
            string line = lines[i].Trim();
            if (line.StartsWith("dotnet ", StringComparison.Ordinal) || Regex.IsMatch(line, @"^[A-Z_]+=\S+ dotnet "))
            {
                commands.Add(new DocCommand($"{Script}:{i + 1}", line.Replace("$out", outDir, StringComparison.Ordinal)));
            }
        }

        return commands;
    }

    [GeneratedRegex(@"!\[[^\]]*\]\((?<path>[^)\s]+)\)")]
    private static partial Regex ImageLink();
}
