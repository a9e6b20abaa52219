using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using System.Xml.Linq;
using NUnit.Framework;

namespace CartoonSim.PackageTests;

/// <summary>
/// The README's Install section, run as written: its first ```sh block in the repository (packing every package into
/// ~/cartoonsim-feed), the next in a temporary folder (a new console app that adds the feed and the packages), with
/// HOME set to a temporary folder (so ~ is fresh) and the consumer's package cache empty (so only the feed can serve
/// CartoonSim); then the README's quick start is that app's Program.cs and must run.
/// </summary>
[Category("Package")]
public sealed partial class ReadmeInstallTests
{
    [Test]
    public void ReadmeInstall_PacksAndConsumesThePackages_FromALocalFeed()
    {
        string root = Repository.Root();
        string readme = File.ReadAllText(Path.Combine(root, "README.md")).ReplaceLineEndings("\n");
        string install = Section(readme, "## Install");
        string[] blocks = ShellBlock().Matches(install).Select(m => m.Groups["code"].Value).ToArray();
        Assert.That(blocks, Has.Length.EqualTo(2), "README's Install section: one block to pack (in the repository), one to consume (in the game's folder)");
        string quickStart = CSharpBlock().Match(Section(readme, "## Quick start")).Groups["code"].Value;
        Assert.That(quickStart, Does.Contain("new CartoonWorld("), "README's quick start");

        string work = Path.Combine(Path.GetTempPath(), "cartoonsim-readme-" + Guid.NewGuid().ToString("N")[..8]);
        string home = Path.Combine(work, "home");
        Directory.CreateDirectory(home);
        string machineCache = Environment.GetEnvironmentVariable("NUGET_PACKAGES") is { Length: > 0 } set
            ? set
            : Path.Combine(Environment.GetFolderPath(Environment.SpecialFolder.UserProfile), ".nuget", "packages");
        string consumerCache = Path.Combine(work, "packages");
        try
        {
            // In the clone: the engine shims' build-time packages come from the machine's cache, as on a developer's machine.
            var pack = Bash(blocks[0], root, home, machineCache);
            Assert.That(pack.Code, Is.Zero, pack.Output);
            string version = Repository.Version(root);
            string[] packages = Directory.GetFiles(Path.Combine(home, "cartoonsim-feed"), "*.nupkg").Select(Path.GetFileName).Order(StringComparer.Ordinal).ToArray()!;
            string[] expected = Repository.PackageIds(root).Select(id => $"{id}.{version}.nupkg").Order(StringComparer.Ordinal).ToArray();
            Assert.That(packages, Is.EqualTo(expected), "the feed holds every package of src/ at the repository's version");

            AssertReadmesLinkIntoTheRepository(root, Path.Combine(home, "cartoonsim-feed"));

            var consume = Bash(blocks[1], work, home, consumerCache);
            Assert.That(consume.Code, Is.Zero, consume.Output);
            string app = Path.Combine(work, "MyGame");
            XDocument project = XDocument.Load(Path.Combine(app, "MyGame.csproj"));
            var references = project.Descendants("PackageReference").ToDictionary(r => (string)r.Attribute("Include")!, r => (string?)r.Attribute("Version"));
            Assert.That(references, Is.EquivalentTo(new Dictionary<string, string?> { ["CartoonSim"] = version, ["CartoonSim.Scenes"] = version }));
            Assert.That(Directory.Exists(Path.Combine(consumerCache, "cartoonsim", version)), Is.True, "restored from the feed into the empty cache");

            File.WriteAllText(Path.Combine(app, "Program.cs"), quickStart);
            var run = Bash("dotnet run", app, home, consumerCache);
            Assert.That(run.Code, Is.Zero, "the README's quick start runs against the packages:\n" + run.Output);
        }
        finally
        {
            try
            {
                Directory.Delete(work, recursive: true);
            }
            catch (IOException)
            {
                // Best effort: a leftover temp folder does not change the result.
            }
        }
    }

    [Test]
    public void Readme_NamesEveryPackage_OfTheRepository()
    {
        string root = Repository.Root();
        string install = Section(File.ReadAllText(Path.Combine(root, "README.md")).ReplaceLineEndings("\n"), "## Install");

        foreach (string id in Repository.PackageIds(root))
        {
            Assert.That(install, Does.Contain($"`{id}`"), $"README's Install section names the package {id}");
        }
    }

    [Test]
    public void PackagesSolutionFilter_ListsEveryProjectOfSrc()
    {
        string root = Repository.Root();
        string filter = File.ReadAllText(Path.Combine(root, "CartoonSim.Packages.slnf"));
        string[] listed = Regex.Matches(filter, "\"(src[^\"]+\\.csproj)\"").Select(m => m.Groups[1].Value.Replace("\\\\", "/", StringComparison.Ordinal)).Order(StringComparer.Ordinal).ToArray();
        string[] projects = Directory.GetFiles(Path.Combine(root, "src"), "*.csproj", SearchOption.AllDirectories)
            .Select(p => Path.GetRelativePath(root, p).Replace('\\', '/')).Order(StringComparer.Ordinal).ToArray();

        Assert.That(listed, Is.EqualTo(projects), "CartoonSim.Packages.slnf (what README's dotnet pack packs) lists every package project");
    }

    /// <summary>
    /// Each package's README (its PackageReadmeFile, a page of this repository) has only absolute links, and each that
    /// points into the repository (RepositoryUrl/blob/main/PATH or /raw/main/PATH) names a file that exists.
    /// </summary>
    private static void AssertReadmesLinkIntoTheRepository(string root, string feed)
    {
        string repository = XDocument.Load(Path.Combine(root, "Directory.Build.props")).Descendants("RepositoryUrl").Single().Value.Trim().TrimEnd('/');
        var problems = new List<string>();
        int links = 0;
        foreach (string nupkg in Directory.GetFiles(feed, "*.nupkg"))
        {
            using System.IO.Compression.ZipArchive zip = System.IO.Compression.ZipFile.OpenRead(nupkg);
            using var nuspecReader = new StreamReader(zip.Entries.Single(e => e.FullName.EndsWith(".nuspec", StringComparison.Ordinal)).Open());
            XDocument nuspec = XDocument.Parse(nuspecReader.ReadToEnd());
            string readmeName = nuspec.Descendants(nuspec.Root!.Name.Namespace + "readme").Single().Value;
            using var readme = new StreamReader(zip.GetEntry(readmeName)!.Open());
            foreach (Match link in MarkdownLink().Matches(readme.ReadToEnd()))
            {
                links++;
                string target = link.Groups["target"].Value;
                Match inRepo = Regex.Match(target, "^" + Regex.Escape(repository) + "/(blob|raw)/main/(?<path>[^#]+)");
                if (!target.StartsWith("https://", StringComparison.Ordinal))
                {
                    problems.Add($"{Path.GetFileName(nupkg)} {readmeName}: relative link {target}");
                }
                else if (inRepo.Success && !File.Exists(Path.GetFullPath(Path.Combine(root, inRepo.Groups["path"].Value))))
                {
                    problems.Add($"{Path.GetFileName(nupkg)} {readmeName}: {target} names no file of the repository");
                }
            }
        }

        Assert.That(links, Is.GreaterThan(10), "the package READMEs have links");
        Assert.That(problems, Is.Empty, $"package READMEs link absolutely into {repository} (Directory.Build.targets rewrites them at pack time)");
    }

    private static string Section(string markdown, string heading)
    {
        int start = markdown.IndexOf("\n" + heading + "\n", StringComparison.Ordinal);
        Assert.That(start, Is.GreaterThanOrEqualTo(0), $"README.md has a section '{heading}'");
        int end = markdown.IndexOf("\n## ", start + heading.Length + 1, StringComparison.Ordinal);
        return end < 0 ? markdown[start..] : markdown[start..end];
    }

    private static (int Code, string Output) Bash(string script, string workingDirectory, string home, string packages)
    {
        var info = new ProcessStartInfo("bash") { WorkingDirectory = workingDirectory, RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false };
        info.ArgumentList.Add("-euo");
        info.ArgumentList.Add("pipefail");
        info.ArgumentList.Add("-c");
        info.ArgumentList.Add(script);
        info.Environment["HOME"] = home;
        info.Environment["NUGET_PACKAGES"] = packages;
        info.Environment["DOTNET_CLI_TELEMETRY_OPTOUT"] = "1";
        info.Environment["DOTNET_NOLOGO"] = "1";
        info.Environment["MSBUILDDISABLENODEREUSE"] = "1";
        using var process = Process.Start(info)!;
        var stdout = process.StandardOutput.ReadToEndAsync();
        var stderr = process.StandardError.ReadToEndAsync();
        if (!process.WaitForExit(TimeSpan.FromMinutes(5)))
        {
            process.Kill(entireProcessTree: true);
            return (-1, "timed out after 5 minutes:\n" + script + "\n" + stdout.Result + stderr.Result);
        }

        return (process.ExitCode, "$ " + script + "\n" + stdout.Result + stderr.Result);
    }

    [GeneratedRegex(@"\]\((?<target>[^)\s]+)\)")]
    private static partial Regex MarkdownLink();

    [GeneratedRegex(@"```sh\n(?<code>.*?)```", RegexOptions.Singleline)]
    private static partial Regex ShellBlock();

    [GeneratedRegex(@"```csharp\n(?<code>.*?)```", RegexOptions.Singleline)]
    private static partial Regex CSharpBlock();
}
