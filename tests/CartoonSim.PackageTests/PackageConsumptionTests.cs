using System;
using System.Diagnostics;
using System.IO;
using System.IO.Compression;
using System.Linq;
using System.Xml.Linq;
using NUnit.Framework;

namespace CartoonSim.PackageTests;

/// <summary>
/// Packs the real CartoonSim nupkg, then builds a throwaway console project outside the repository that consumes it
/// from a local folder feed and steps a world: the package is proven, not assumed.
/// </summary>
[Category("Package")]
public class PackageConsumptionTests
{
    private static string RepositoryRoot()
    {
        var dir = new DirectoryInfo(AppContext.BaseDirectory);
        while (dir is not null && !File.Exists(Path.Combine(dir.FullName, "CartoonSim.sln")))
        {
            dir = dir.Parent;
        }

        return dir?.FullName ?? throw new InvalidOperationException("CartoonSim.sln not found above " + AppContext.BaseDirectory);
    }

    private static (int Code, string Output) Run(string workingDirectory, string arguments)
    {
        var info = new ProcessStartInfo("dotnet", arguments)
        {
            WorkingDirectory = workingDirectory,
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            UseShellExecute = false,
        };
        info.Environment["DOTNET_CLI_TELEMETRY_OPTOUT"] = "1";
        info.Environment["DOTNET_NOLOGO"] = "1";
        using var process = Process.Start(info)!;
        string stdout = process.StandardOutput.ReadToEnd();
        string stderr = process.StandardError.ReadToEnd();
        process.WaitForExit();
        return (process.ExitCode, stdout + stderr);
    }

    private static (int Code, string Output) Git(string workingDirectory, string arguments)
    {
        var info = new ProcessStartInfo("git", arguments)
        {
            WorkingDirectory = workingDirectory,
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            UseShellExecute = false,
        };
        using var process = Process.Start(info)!;
        string output = process.StandardOutput.ReadToEnd() + process.StandardError.ReadToEnd();
        process.WaitForExit();
        return (process.ExitCode, output);
    }

    /// <summary>The one package version, from Directory.Build.props.</summary>
    private static string RepositoryVersion(string root)
    {
        XElement? version = XDocument.Load(Path.Combine(root, "Directory.Build.props")).Descendants("Version").SingleOrDefault();
        Assert.That(version, Is.Not.Null, "Directory.Build.props sets <Version>");
        return version!.Value.Trim();
    }

    [Test]
    public void EveryPackage_HasTheRepositoryVersion_WhenNoProjectSetsItsOwn()
    {
        string root = RepositoryRoot();
        string version = RepositoryVersion(root);
        string[] projects = Directory.GetFiles(Path.Combine(root, "src"), "*.csproj", SearchOption.AllDirectories);
        Assert.That(projects, Has.Length.GreaterThanOrEqualTo(6), "the core, the scene package, the three engine shims and the Jitter2 binding");
        foreach (string project in projects)
        {
            Assert.That(XDocument.Load(project).Descendants("Version"), Is.Empty, $"{project} leaves <Version> to Directory.Build.props");
            var evaluated = Run(root, $"msbuild \"{project}\" -getProperty:PackageVersion -getProperty:IsPackable");
            Assert.That(evaluated.Code, Is.EqualTo(0), evaluated.Output);
            Assert.That(evaluated.Output, Does.Contain($"\"PackageVersion\": \"{version}\""), project);
            Assert.That(evaluated.Output, Does.Contain("\"IsPackable\": \"true\""), project);
        }
    }

    [Test]
    public void ScenePackage_DependsOnTheCoreAtItsOwnVersion_WhenPackedWithoutOverride()
    {
        string root = RepositoryRoot();
        string version = RepositoryVersion(root);
        string feed = Path.Combine(Path.GetTempPath(), "cartoonsim-version-" + Guid.NewGuid().ToString("N")[..8]);
        try
        {
            var pack = Run(root, $"pack src/CartoonSim.Scenes/CartoonSim.Scenes.csproj -c Release -o \"{feed}\"");
            Assert.That(pack.Code, Is.EqualTo(0), pack.Output);
            string nupkg = Path.Combine(feed, $"CartoonSim.Scenes.{version}.nupkg");
            Assert.That(File.Exists(nupkg), Is.True, $"{nupkg} (found: {string.Join(", ", Directory.GetFiles(feed).Select(Path.GetFileName))})");
            using ZipArchive zip = ZipFile.OpenRead(nupkg);
            using var reader = new StreamReader(zip.Entries.First(e => e.FullName.EndsWith(".nuspec", StringComparison.Ordinal)).Open());
            XDocument spec = XDocument.Parse(reader.ReadToEnd());
            XNamespace ns = spec.Root!.Name.Namespace;
            Assert.That(spec.Descendants(ns + "version").First().Value, Is.EqualTo(version));
            string[] coreVersions = spec.Descendants(ns + "dependency").Where(d => (string?)d.Attribute("id") == "CartoonSim").Select(d => (string)d.Attribute("version")!).Distinct().ToArray();
            Assert.That(coreVersions, Is.EqualTo(new[] { version }), "every target framework depends on the same core version");
        }
        finally
        {
            try
            {
                Directory.Delete(feed, recursive: true);
            }
            catch (IOException)
            {
                // Best effort: a leftover temp folder does not change the result.
            }
        }
    }

    [Test]
    public void Symbols_CarrySourceLink_WhenRepositoryHasGitHubRemote()
    {
        // SourceLink maps sources through the repository's origin remote; a checkout without a public remote (like
        // CI's local clone) has nothing to map. Prove it works by packing a clone of HEAD whose origin is GitHub.
        string root = RepositoryRoot();
        string work = Path.Combine(Path.GetTempPath(), "cartoonsim-sourcelink-" + Guid.NewGuid().ToString("N")[..8]);
        string clone = Path.Combine(work, "repo");
        string feed = Path.Combine(work, "feed");
        try
        {
            Assert.That(Git(root, $"clone -q \"{root}\" \"{clone}\"").Code, Is.EqualTo(0));
            Assert.That(Git(clone, "remote set-url origin https://github.com/cartoonsim/cartoonsim.git").Code, Is.EqualTo(0));
            var pack = Run(clone, $"pack src/CartoonSim/CartoonSim.csproj -c Release -o \"{feed}\" -p:Version=0.1.0-sourcelink");
            Assert.That(pack.Code, Is.EqualTo(0), pack.Output);
            using ZipArchive symbols = ZipFile.OpenRead(Path.Combine(feed, "CartoonSim.0.1.0-sourcelink.snupkg"));
            using var pdb = new MemoryStream();
            symbols.GetEntry("lib/net10.0/CartoonSim.pdb")!.Open().CopyTo(pdb);
            string text = System.Text.Encoding.UTF8.GetString(pdb.ToArray());
            Assert.That(text, Does.Contain("https://raw.githubusercontent.com/cartoonsim/cartoonsim/"), "the PDB's Source Link map points at the repository");
        }
        finally
        {
            try
            {
                Directory.Delete(work, recursive: true);
            }
            catch (IOException)
            {
                // Best effort.
            }
            catch (UnauthorizedAccessException)
            {
                // git marks pack files read-only; a leftover temp folder does not change the result.
            }
        }
    }

    [Test]
    public void JitterPackage_IsConsumable_FromLocalFeed_AndSquashesAJitterBall()
    {
        string root = RepositoryRoot();
        string work = Path.Combine(Path.GetTempPath(), "cartoonsim-jitter-" + Guid.NewGuid().ToString("N")[..8]);
        string feed = Path.Combine(work, "feed");
        string app = Path.Combine(work, "app");
        Directory.CreateDirectory(app);
        string version = "0.1.0-ci." + DateTime.UtcNow.ToString("yyyyMMddHHmmssfff", System.Globalization.CultureInfo.InvariantCulture);
        try
        {
            foreach (string project in new[] { "src/CartoonSim/CartoonSim.csproj", "src/CartoonSim.Jitter2/CartoonSim.Jitter2.csproj" })
            {
                var pack = Run(root, $"pack {project} -c Release -o \"{feed}\" -p:Version={version}");
                Assert.That(pack.Code, Is.EqualTo(0), pack.Output);
            }

            Assert.That(File.Exists(Path.Combine(feed, $"CartoonSim.Jitter2.{version}.nupkg")), Is.True, "Jitter2 binding package produced");
            // Only the binding is referenced: the core and Jitter2 2.13 come in as its dependencies (Jitter2 from the
            // machine's own package source, which this consumer keeps).
            var run = RunConsumer(app, feed, "CartoonSim.Jitter2", version, keepMachineSources: true, """
                using System;
                using System.Numerics;
                using CartoonSim;
                using CartoonSim.Jitter2;
                using Jitter2.Collision.Shapes;
                using Jitter2.Dynamics;
                using Jitter2.LinearMath;

                var jitter = new Jitter2.World { Gravity = new JVector(0f, -9.81f, 0f) };
                var cartoon = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
                using var binding = new JitterBinding(jitter, cartoon);
                RigidBody floor = jitter.CreateRigidBody();
                floor.AddShape(new BoxShape(20f, 1f, 20f));
                floor.Position = new JVector(0f, -0.5f, 0f);
                floor.MotionType = MotionType.Static;
                binding.AddStaticColliders(floor);
                RigidBody ball = jitter.CreateRigidBody();
                ball.AddShape(new SphereShape(0.5f));
                ball.Position = new JVector(0f, 5.5f, 0f);
                ball.Restitution = 0.5f;
                floor.Restitution = 0.5f;
                BodyId id = binding.Bind(ball, CartoonStyle.Figure1);
                int impacts = 0;
                float least = float.MaxValue;
                for (int i = 0; i < 480; i++)
                {
                    binding.Step(1f / 240f);
                    foreach (CartoonEvent e in cartoon.Events) impacts += e.Kind == CartoonEventKind.Impact ? 1 : 0;
                    least = MathF.Min(least, cartoon.GetPose(id).Stretch);
                }
                Console.WriteLine($"impacts={Math.Min(impacts, 1)} squashed={(least < 0.9f ? "yes" : "no")}");
                """);
            Assert.That(run.Code, Is.EqualTo(0), run.Output);
            Assert.That(run.Output, Does.Contain("impacts=1 squashed=yes"), "the Jitter2 ball hit the floor and its cartoon pose squashed");
        }
        finally
        {
            DeleteQuietly(work);
        }
    }

    [Test]
    public void Package_IsConsumable_FromLocalFeed_AndStepsAWorld()
    {
        string root = RepositoryRoot();
        string work = Path.Combine(Path.GetTempPath(), "cartoonsim-consume-" + Guid.NewGuid().ToString("N")[..8]);
        string feed = Path.Combine(work, "feed");
        string app = Path.Combine(work, "app");
        Directory.CreateDirectory(app);
        // A unique version per run, so the machine's package cache can never serve an older build.
        string version = "0.1.0-ci." + DateTime.UtcNow.ToString("yyyyMMddHHmmssfff", System.Globalization.CultureInfo.InvariantCulture);
        try
        {
            var pack = Run(root, $"pack src/CartoonSim/CartoonSim.csproj -c Release -o \"{feed}\" -p:Version={version}");
            Assert.That(pack.Code, Is.EqualTo(0), pack.Output);

            string nupkg = Path.Combine(feed, $"CartoonSim.{version}.nupkg");
            Assert.That(File.Exists(nupkg), Is.True, "nupkg produced");
            Assert.That(File.Exists(Path.Combine(feed, $"CartoonSim.{version}.snupkg")), Is.True, "symbols package produced");
            using (ZipArchive zip = ZipFile.OpenRead(nupkg))
            {
                string[] entries = zip.Entries.Select(e => e.FullName).ToArray();
                Assert.That(entries, Does.Contain("README.md"));
                Assert.That(entries, Does.Contain("LICENSE"));
                Assert.That(entries, Does.Contain("lib/net8.0/CartoonSim.dll"));
                Assert.That(entries, Does.Contain("lib/net10.0/CartoonSim.dll"));
                Assert.That(entries, Does.Contain("lib/net10.0/CartoonSim.xml"), "XML docs shipped");
                using var nuspec = new StreamReader(zip.Entries.First(e => e.FullName.EndsWith(".nuspec", StringComparison.Ordinal)).Open());
                string spec = nuspec.ReadToEnd();
                Assert.That(spec, Does.Contain("<license type=\"expression\">MIT</license>"));
                Assert.That(spec, Does.Contain("<repository type=\"git\""));
            }

            var run = RunConsumer(app, feed, "CartoonSim", version, keepMachineSources: false, """
                using System;
                using System.Numerics;
                using CartoonSim;
                using CartoonSim.Colliders;

                var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
                world.AddCollider(ColliderDef.Floor());
                BodyId ball = world.CreateBody(new BodyDef { Position = new Vector3(0f, 10.5f, 0f), Style = CartoonStyle.Figure1 });
                int impacts = 0;
                for (int i = 0; i < 120; i++)
                {
                    world.Step(1f / 60f);
                    foreach (CartoonEvent e in world.Events) impacts += e.Kind == CartoonEventKind.Impact ? 1 : 0;
                }
                Console.WriteLine($"impacts={impacts} y={world.GetPose(ball).Center.Y:F3}");
                """);
            Assert.That(run.Code, Is.EqualTo(0), run.Output);
            Assert.That(run.Output, Does.Contain("impacts=1"));
        }
        finally
        {
            DeleteQuietly(work);
        }
    }

    /// <summary>
    /// Builds and runs a throwaway app in <paramref name="app"/> that references <paramref name="packageId"/> at
    /// <paramref name="version"/> from the local <paramref name="feed"/> (warnings as errors) and runs <paramref name="program"/>.
    /// With <paramref name="keepMachineSources"/> the machine's package sources stay on for the package's own dependencies.
    /// </summary>
    private static (int Code, string Output) RunConsumer(string app, string feed, string packageId, string version, bool keepMachineSources, string program)
    {
        File.WriteAllText(Path.Combine(app, "Consumer.csproj"), $"""
            <Project Sdk="Microsoft.NET.Sdk">
              <PropertyGroup>
                <OutputType>Exe</OutputType>
                <TargetFramework>net10.0</TargetFramework>
                <Nullable>enable</Nullable>
                <TreatWarningsAsErrors>true</TreatWarningsAsErrors>
              </PropertyGroup>
              <ItemGroup>
                <PackageReference Include="{packageId}" Version="{version}" />
              </ItemGroup>
            </Project>
            """);
        string clear = keepMachineSources ? "" : "<clear />";
        File.WriteAllText(Path.Combine(app, "nuget.config"), $"""
            <?xml version="1.0" encoding="utf-8"?>
            <configuration>
              <packageSources>
                {clear}
                <add key="local" value="{feed}" />
              </packageSources>
            </configuration>
            """);
        File.WriteAllText(Path.Combine(app, "Program.cs"), program);
        return Run(app, "run -c Release");
    }

    private static void DeleteQuietly(string folder)
    {
        try
        {
            Directory.Delete(folder, recursive: true);
        }
        catch (IOException)
        {
            // Best effort: a leftover temp folder does not change the result.
        }
    }
}
