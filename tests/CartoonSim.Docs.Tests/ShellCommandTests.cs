using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using CartoonSim.Docs.Tests.Commands;
using CartoonSim.Docs.Tests.Markdown;
using CartoonSim.Docs.Tests.Pictures;
using NUnit.Framework;

namespace CartoonSim.Docs.Tests;

/// <summary>
/// Every command in a ```sh block of README.md, CONTRIBUTING.md and docs/*.md either runs here, in a fresh temporary
/// folder with a copy of samples/scenes, as the sample program this project built (the demo's <c>simulate</c>,
/// <c>render</c>, <c>figures</c>, the Breakout and MonoGame samples), or is listed in commands-not-run.txt with the
/// reason (a command .ci/run itself runs, one another test runs, or one that cannot run here). A command that writes
/// into docs/images must draw the committed picture.
/// </summary>
[NonParallelizable]
public sealed class ShellCommandTests
{
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(120);

    private static IReadOnlyList<DocCommand> Commands { get; } = DocCommand.All(FencedBlocks.All(RepoRoot.Path));

    private static IReadOnlyList<NotRunEntry> NotRun { get; } = NotRunEntry.Read(RepoRoot.Path);

    /// <summary>The commands to run: documented, not listed, one case per distinct command (first place it appears).</summary>
    public static IEnumerable<TestCaseData> RunnableCommands() =>
        Commands.Where(c => NotRun.All(e => e.Command != c.Text)).DistinctBy(c => c.Text)
            .Select(c => new TestCaseData(c).SetArgDisplayNames(c.Where));

    [Test]
    public void EveryDocumentedCommand_RunsHere_OrIsListedWithItsReason()
    {
        string[] neither = Commands
            .Where(c => NotRun.All(e => e.Command != c.Text) && SampleInvocation.Parse(c) is null)
            .Select(c => $"{c.Where}: {c.Text}")
            .ToArray();

        Assert.That(Commands, Has.Count.GreaterThanOrEqualTo(20), "the docs' commands were found");
        Assert.That(neither, Is.Empty, $"commands this test cannot run: run them as a sample program (dotnet run --project samples/NAME -- ...), or list them in {NotRunEntry.ListPath} with the reason");
    }

    [Test]
    public void NotRunList_NamesOnlyDocumentedCommands_EachOnce()
    {
        string[] unused = NotRun.Where(e => Commands.All(c => c.Text != e.Command)).Select(e => $"{NotRunEntry.ListPath}:{e.Line}: {e.Command}").ToArray();
        string[] twice = NotRun.GroupBy(e => e.Command).Where(g => g.Count() > 1).Select(g => g.Key).ToArray();

        Assert.That(unused, Is.Empty, "entries whose command no doc shows any more (remove them)");
        Assert.That(twice, Is.Empty, "commands listed twice");
        Assert.That(NotRun.Select(e => e.Reason.Split(' ').Length), Is.All.GreaterThanOrEqualTo(4), "each reason is a sentence");
    }

    [Test]
    public void NotRunList_CommandsSaidToRunInCi_AreInCiRun()
    {
        string ci = File.ReadAllText(Path.Combine(RepoRoot.Path, ".ci", "run"));
        string[] missing = NotRun.Where(e => e.IsRunByCi && !ci.Contains(e.Command, StringComparison.Ordinal)).Select(e => e.Command).ToArray();

        Assert.That(NotRun.Count(e => e.IsRunByCi), Is.GreaterThanOrEqualTo(3), "dotnet test, the docfx build and the benchmark smoke run");
        Assert.That(missing, Is.Empty, ".ci/run does not contain these commands although the list says CI runs them");
    }

    [Test]
    public void NotRunList_CommandsSaidToRunInAnotherTest_NameAnExistingTest()
    {
        var broken = new List<string>();
        foreach (NotRunEntry e in NotRun.Where(e => e.Reason.StartsWith("test:", StringComparison.Ordinal)))
        {
            string path = Path.Combine(RepoRoot.Path, e.RunByTest?.File ?? "?");
            if (e.RunByTest is not { } t || !File.Exists(path) || !File.ReadAllText(path).Contains($"void {t.Test}(", StringComparison.Ordinal))
            {
                broken.Add($"{NotRunEntry.ListPath}:{e.Line}: '{e.Reason}' names no test method (test: FILE METHOD ...)");
            }
        }

        Assert.That(broken, Is.Empty);
    }

    [Test]
    public void ContributingAptCommand_InstallsExactlyTheCiSystemPackages()
    {
        DocCommand apt = Commands.Single(c => c.Text.StartsWith("apt-get install", StringComparison.Ordinal));
        string[] documented = apt.Words().Skip(2).Where(w => !w.StartsWith('-')).ToArray();
        string[] ci = File.ReadAllLines(Path.Combine(RepoRoot.Path, ".ci", "system-packages.txt"))
            .Select(l => l.Split('#')[0].Trim()).Where(l => l.Length > 0).SelectMany(l => l.Split(' ', StringSplitOptions.RemoveEmptyEntries)).ToArray();

        Assert.That(documented, Is.EquivalentTo(ci), $"{apt.Where} installs what .ci/run installs from .ci/system-packages.txt");
    }

    [TestCaseSource(nameof(RunnableCommands))]
    public void DocumentedCommand_Succeeds_AndWritesWhatItNames(DocCommand command)
    {
        SampleInvocation run = SampleInvocation.Parse(command) ?? throw new AssertionException($"{command.Where}: not a sample program: {command.Text}");
        string work = Path.Combine(Path.GetTempPath(), "cartoonsim-doc-command-" + Guid.NewGuid().ToString("N")[..8]);
        try
        {
            CopyDirectory(Path.Combine(RepoRoot.Path, "samples", "scenes"), Path.Combine(work, "samples", "scenes"));
            Directory.CreateDirectory(Path.Combine(work, "docs", "images"));

            (int code, string output, TimeSpan took) = run.Run(work, Limit);
            TestContext.Out.WriteLine($"{command.Text}\n  -> exit {code} in {took.TotalSeconds:F1} s\n{output}");

            Assert.That(code, Is.Zero, $"{command.Where}: `{command.Text}` failed:\n{output}");
            foreach (string written in run.Outputs)
            {
                string path = Path.Combine(work, written);
                Assert.That(File.Exists(path) || Directory.Exists(path) && Directory.EnumerateFileSystemEntries(path).Any(), Is.True, $"{command.Where}: `{command.Text}` wrote nothing at {written}");
            }

            foreach (string drawn in Directory.GetFiles(Path.Combine(work, "docs", "images")))
            {
                string committed = Path.Combine(RepoRoot.Path, "docs", "images", Path.GetFileName(drawn));
                Assert.That(File.Exists(committed), Is.True, $"{command.Where} draws docs/images/{Path.GetFileName(drawn)}, which is not committed");
                PictureDifference diff = PictureDifference.Of(committed, drawn);
                Assert.That(diff.IsSame, Is.True, $"{command.Where}: `{command.Text}` draws docs/images/{Path.GetFileName(drawn)} differently from the committed picture: {diff}");
            }
        }
        finally
        {
            if (Directory.Exists(work))
            {
                Directory.Delete(work, recursive: true);
            }
        }
    }

    private static void CopyDirectory(string from, string to)
    {
        Directory.CreateDirectory(to);
        foreach (string file in Directory.GetFiles(from))
        {
            File.Copy(file, Path.Combine(to, Path.GetFileName(file)));
        }
    }
}
