using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using CartoonSim.Docs.Tests.Commands;
using CartoonSim.Docs.Tests.Markdown;
using CartoonSim.Scenes;
using NUnit.Framework;

namespace CartoonSim.Docs.Tests;

/// <summary>The data examples of docs/scene-format.md are what the readers accept and what the demo writes.</summary>
public sealed class DataBlockTests
{
    private static IReadOnlyList<FencedBlock> Blocks { get; } = FencedBlocks.Read(RepoRoot.Path, "docs/scene-format.md");

    public static IEnumerable<TestCaseData> JsonBlocks() =>
        Blocks.Where(b => b.Language == "json").Select(b => new TestCaseData(b).SetArgDisplayNames(b.Where));

    [TestCaseSource(nameof(JsonBlocks))]
    public void SceneFormatJsonExample_ReadsAsAScene_AndBuildsAWorld(FencedBlock block)
    {
        SceneDef scene = SceneReader.Parse(block.Code, block.Where);
        SceneInstance instance = scene.CreateWorld();

        Assert.That(instance.Bodies, Has.Count.EqualTo(scene.Bodies.Count).And.Count.GreaterThan(0), block.Where);
        Assert.That(instance.Colliders, Has.Count.EqualTo(scene.Colliders.Count).And.Count.GreaterThan(0), block.Where);
    }

    [Test]
    public void SceneFormatTraceExample_ReadsAsATrace()
    {
        FencedBlock trace = Blocks.Single(b => b.Language == "csv" && b.Code.StartsWith("time,body,mode,", StringComparison.Ordinal));
        IReadOnlyList<TraceRow> rows = TraceReader.Parse(trace.Code);

        Assert.That(rows, Has.Count.EqualTo(trace.Lines.Count(l => l.Length > 0) - 1), $"{trace.Where}: every example row reads");
        Assert.That(rows.Select(r => r.Events), Is.EqualTo(new[] { "impact", "takeoff;impact" }), trace.Where);
    }

    [Test]
    public void SceneFormatEventsExample_IsTheFirstRowOfTheCommandItNames()
    {
        FencedBlock events = Blocks.Single(b => b.Language == "csv" && b.Code.StartsWith("time,body,kind,", StringComparison.Ordinal));
        Assert.That(EventReader.Parse(events.Code), Has.Count.EqualTo(1), events.Where);
        string work = Path.Combine(Path.GetTempPath(), "cartoonsim-doc-events-" + Guid.NewGuid().ToString("N")[..8]);
        try
        {
            Directory.CreateDirectory(work);
            var command = new DocCommand(events.Where, $"dotnet run --project samples/CartoonSim.Demo -- simulate --scene {Path.Combine(RepoRoot.Path, "samples", "scenes", "sweeping-paddle.json")} --events out/paddle.csv");
            (int code, string output, _) = SampleInvocation.Parse(command)!.Run(work, TimeSpan.FromSeconds(60));
            Assert.That(code, Is.Zero, output);

            string[] written = File.ReadAllLines(Path.Combine(work, "out", "paddle.csv"));
            Assert.That(written.Take(2), Is.EqualTo(events.Lines.Take(2)), $"{events.Where}: the example is the first rows `simulate --scene samples/scenes/sweeping-paddle.json --events out/paddle.csv` writes");
        }
        finally
        {
            Directory.Delete(work, recursive: true);
        }
    }
}
