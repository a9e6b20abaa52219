using System;
using System.IO;
using System.Linq;
using CartoonSim.Demo;
using CartoonSim.Scenes;
using NUnit.Framework;

namespace CartoonSim.Samples.Tests;

[TestFixture]
public sealed class DemoCommandTests
{
    private string _dir = null!;
    private StringWriter _out = null!;
    private StringWriter _err = null!;

    [SetUp]
    public void SetUp()
    {
        _dir = Path.Combine(Path.GetTempPath(), "cartoonsim-demo-" + Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(_dir);
        _out = new StringWriter();
        _err = new StringWriter();
    }

    [TearDown]
    public void TearDown()
    {
        Directory.Delete(_dir, recursive: true);
        _out.Dispose();
        _err.Dispose();
    }

    private string Figure1Path() => Path.Combine(RepoPaths.FindScenesDirectory(TestContext.CurrentContext.TestDirectory)!, "figure1.json");

    private int Run(params string[] args) => CommandDispatcher.Run(args, _out, _err);

    [Test]
    public void Simulate_WritesFramesTimesBodiesRowsWithImpact_WhenRunOnFigure1()
    {
        string trace = Path.Combine(_dir, "sub", "figure1.csv");

        int code = Run("simulate", "--scene", Figure1Path(), "--seconds", "3", "--fps", "50", "--trace", trace);

        Assert.That(code, Is.EqualTo(ExitCodes.Ok), _err.ToString());
        var rows = TraceReader.Load(trace);
        Assert.That(rows, Has.Count.EqualTo(150 * 1));
        Assert.That(rows.Any(r => r.EventNames.Contains("impact")), Is.True);
        Assert.That(rows[^1].Time, Is.EqualTo(3.0).Within(1e-5));
        Assert.That(Directory.GetFiles(Path.GetDirectoryName(trace)!), Has.Length.EqualTo(1), "no temporary file is left");
        Assert.That(_out.ToString(), Does.Contain("simulated 150 frames").And.Contain("events: impact 1 max_squash 1 takeoff 1"));
    }

    [Test]
    public void Simulate_WritesOneRowPerBodyPerFrame_WhenSceneHasManyBodies()
    {
        string scene = Path.Combine(_dir, "box.json");
        SceneWriter.Save(SceneLibrary.BallInBox(7, 3), scene);
        string trace = Path.Combine(_dir, "box.csv");

        int code = Run("simulate", "--scene", scene, "--seconds", "0.5", "--fps", "30", "--trace", trace);

        Assert.That(code, Is.EqualTo(ExitCodes.Ok), _err.ToString());
        var rows = TraceReader.Load(trace);
        Assert.That(rows, Has.Count.EqualTo(15 * 7));
        Assert.That(rows.Take(7).Select(r => r.Body), Is.EqualTo(Enumerable.Range(0, 7)));
    }

    [TestCase(new[] { "--seconds", "1" }, "missing required option '--scene'")]
    [TestCase(new[] { "--scene", "x.json", "--fps", "0" }, "'--fps' must be an integer in [1, 10000]")]
    [TestCase(new[] { "--scene", "x.json", "--seconds", "abc" }, "'--seconds' must be a number")]
    [TestCase(new[] { "--scene", "x.json", "--seconds", "NaN" }, "'--seconds' must be a number in [0, 86400]")]
    [TestCase(new[] { "--scene", "x.json", "--seconds", "0" }, "'--seconds' must be > 0")]
    [TestCase(new[] { "--scene", "x.json", "--seconds", "0.001", "--fps", "60" }, "less than one frame")]
    [TestCase(new[] { "--scene", "x.json", "--speed", "2" }, "unknown option '--speed'")]
    [TestCase(new[] { "--scene", "x.json", "--scene", "y.json" }, "given twice")]
    [TestCase(new[] { "--scene" }, "'--scene' needs a value")]
    public void Simulate_ReturnsUsageError_WhenArgumentsAreInvalid(string[] args, string expected)
    {
        int code = Run(["simulate", .. args]);

        Assert.That(code, Is.EqualTo(ExitCodes.Usage));
        Assert.That(_err.ToString(), Does.Contain(expected));
    }

    [Test]
    public void Simulate_ReportsPathAndKeepsOldTrace_WhenSceneIsInvalid()
    {
        string scene = Path.Combine(_dir, "bad.json");
        File.WriteAllText(scene, SceneWriter.Write(SceneLibrary.Figure1()).Replace("\"radius\": 0.5", "\"radius\": -1"));
        string trace = Path.Combine(_dir, "old.csv");
        File.WriteAllText(trace, "previous run");

        int code = Run("simulate", "--scene", scene, "--trace", trace);

        Assert.That(code, Is.EqualTo(ExitCodes.BadScene));
        Assert.That(_err.ToString(), Does.Contain("bad.json: bodies[0].shape.radius: radius must be finite and > 0"));
        Assert.That(File.ReadAllText(trace), Is.EqualTo("previous run"));
        Assert.That(Directory.GetFiles(_dir), Has.Length.EqualTo(2));
    }

    [Test]
    public void Simulate_ReturnsFailure_WhenSceneFileIsMissing()
    {
        int code = Run("simulate", "--scene", Path.Combine(_dir, "none.json"));

        Assert.That(code, Is.EqualTo(ExitCodes.Failure));
        Assert.That(_err.ToString(), Does.Contain("cannot read scene"));
    }

    [Test]
    public void Dispatcher_ReturnsUsageError_WhenCommandIsUnknown()
    {
        int code = Run("fly");

        Assert.That(code, Is.EqualTo(ExitCodes.Usage));
        Assert.That(_err.ToString(), Does.Contain("unknown command 'fly'").And.Contain("simulate --scene FILE"));
    }

    private static string[] CommandNames() => CommandDispatcher.Commands.Select(c => c.Name).ToArray();

    [TestCaseSource(nameof(CommandNames))]
    public void Command_PrintsItsUsageAndExitsOk_WhenGivenHelp(string name)
    {
        foreach (string flag in new[] { "--help", "-h" })
        {
            _out.GetStringBuilder().Clear();
            int code = Run(name, flag);

            Assert.That(code, Is.EqualTo(ExitCodes.Ok), $"{name} {flag}: {_err}");
            string usage = CommandDispatcher.Commands.Single(c => c.Name == name).Usage;
            Assert.That(_out.ToString(), Does.StartWith($"usage: CartoonSim.Demo {usage}"), $"{name} {flag}");
            Assert.That(_err.ToString(), Is.Empty, $"{name} {flag}");
        }
    }

    [Test]
    public void Command_PrintsUsage_WhenHelpFollowsOtherOptions()
    {
        int code = Run("render", "--scene", "figure1", "--help");

        Assert.That(code, Is.EqualTo(ExitCodes.Ok), _err.ToString());
        Assert.That(_out.ToString(), Does.StartWith("usage: CartoonSim.Demo render"));
    }

    [Test]
    public void Export_WritesShippedScenes_WhenGivenDirectory()
    {
        string target = Path.Combine(_dir, "scenes");

        int code = Run("export", "--out", target);

        Assert.That(code, Is.EqualTo(ExitCodes.Ok), _err.ToString());
        foreach (var (fileName, build) in ShippedScenes.All)
        {
            Assert.That(SceneReader.Load(Path.Combine(target, fileName)), Is.EqualTo(build()), fileName);
        }

        Assert.That(Directory.GetFiles(target), Has.Length.EqualTo(ShippedScenes.All.Count), "no temporary files are left");
    }

    [Test]
    public void Export_ReturnsUsageError_WhenOutIsMissing()
    {
        Assert.That(Run("export"), Is.EqualTo(ExitCodes.Usage));
        Assert.That(_err.ToString(), Does.Contain("missing required option '--out'"));
    }
}
