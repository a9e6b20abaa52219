using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using CartoonSim.Demo;
using CartoonSim.Scenes;
using NUnit.Framework;

namespace CartoonSim.Samples.Tests;

/// <summary>simulate's replay: --save-at/--snapshot writes a snapshot mid-run, --from resumes it, and the resumed trace is the uninterrupted trace's tail.</summary>
[TestFixture]
public sealed class SimulateReplayTests
{
    private string _dir = null!;
    private StringWriter _out = null!;
    private StringWriter _err = null!;

    [SetUp]
    public void SetUp()
    {
        _dir = Path.Combine(Path.GetTempPath(), "cartoonsim-replay-" + Guid.NewGuid().ToString("N"));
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

    private static string Shipped(string name) => Path.Combine(RepoPaths.FindScenesDirectory(TestContext.CurrentContext.TestDirectory)!, name);

    private int Run(params string[] args) => CommandDispatcher.Run(args, _out, _err);

    [TestCase("playground.json", "2.5")]
    [TestCase("sweeping-paddle.json", "1.2")]
    [TestCase("windmill.json", "3")]
    public void ResumedTrace_IsTheTailOfTheUninterruptedTrace(string scene, string saveAt)
    {
        string full = Path.Combine(_dir, "full.csv");
        string snapshot = Path.Combine(_dir, "at.snapshot");
        string tail = Path.Combine(_dir, "tail.csv");
        string fullEvents = Path.Combine(_dir, "full-events.csv");
        string tailEvents = Path.Combine(_dir, "tail-events.csv");

        int saving = Run("simulate", "--scene", Shipped(scene), "--seconds", "6", "--fps", "60", "--hitch", "4:0.2", "--trace", full, "--events", fullEvents, "--save-at", saveAt, "--snapshot", snapshot);
        Assert.That(saving, Is.EqualTo(ExitCodes.Ok), _err.ToString());
        Assert.That(_out.ToString(), Does.Contain("snapshot: " + Path.GetFullPath(snapshot)));
        int resuming = Run("simulate", "--scene", Shipped(scene), "--seconds", "6", "--fps", "60", "--hitch", "4:0.2", "--trace", tail, "--events", tailEvents, "--from", snapshot);
        Assert.That(resuming, Is.EqualTo(ExitCodes.Ok), _err.ToString());

        string[] fullLines = File.ReadAllLines(full);
        string[] tailLines = File.ReadAllLines(tail);
        Assert.That(tailLines, Has.Length.GreaterThan(1), _out.ToString());
        double at = double.Parse(saveAt, System.Globalization.CultureInfo.InvariantCulture);
        double first = double.Parse(tailLines[1].Split(',')[0], System.Globalization.CultureInfo.InvariantCulture);
        Assert.That(first, Is.GreaterThan(at).And.LessThan(at + 1.5 / 60.0), "the resumed trace starts at the frame after the snapshot");
        Assert.That(tailLines.Length, Is.LessThan(fullLines.Length));
        Assert.That(tailLines[0], Is.EqualTo(fullLines[0]), "same header");
        Assert.That(tailLines[1..], Is.EqualTo(fullLines[^(tailLines.Length - 1)..]), "row for row the uninterrupted trace's tail");

        string[] fullEventLines = File.ReadAllLines(fullEvents);
        string[] tailEventLines = File.ReadAllLines(tailEvents);
        Assert.That(tailEventLines[1..], Is.EqualTo(fullEventLines[^(tailEventLines.Length - 1)..]));
    }

    [Test]
    public void SaveAt_WithoutSnapshot_IsAUsageError()
    {
        int code = Run("simulate", "--scene", Shipped("figure1.json"), "--seconds", "2", "--save-at", "1");
        Assert.That(code, Is.EqualTo(ExitCodes.Usage));
        Assert.That(_err.ToString(), Does.Contain("--save-at T and --snapshot FILE go together"));
    }

    [Test]
    public void SaveAt_PastTheRun_IsAUsageError()
    {
        int code = Run("simulate", "--scene", Shipped("figure1.json"), "--seconds", "2", "--save-at", "3", "--snapshot", Path.Combine(_dir, "s.bin"));
        Assert.That(code, Is.EqualTo(ExitCodes.Usage));
        Assert.That(_err.ToString(), Does.Contain("--save-at"));
    }

    [Test]
    public void From_ACorruptedFile_FailsNamingTheFault()
    {
        string snapshot = Path.Combine(_dir, "s.bin");
        Assert.That(Run("simulate", "--scene", Shipped("figure1.json"), "--seconds", "2", "--save-at", "1", "--snapshot", snapshot), Is.EqualTo(ExitCodes.Ok), _err.ToString());
        byte[] bytes = File.ReadAllBytes(snapshot);
        bytes[^1] ^= 0xFF;
        File.WriteAllBytes(snapshot, bytes);

        int code = Run("simulate", "--scene", Shipped("figure1.json"), "--seconds", "2", "--from", snapshot);

        Assert.That(code, Is.EqualTo(ExitCodes.Failure));
        Assert.That(_err.ToString(), Does.Contain("checksum"));
    }

    [Test]
    public void From_ASnapshotPastTheRun_IsAUsageError()
    {
        string snapshot = Path.Combine(_dir, "s.bin");
        Assert.That(Run("simulate", "--scene", Shipped("figure1.json"), "--seconds", "2", "--save-at", "2", "--snapshot", snapshot), Is.EqualTo(ExitCodes.Ok), _err.ToString());

        int code = Run("simulate", "--scene", Shipped("figure1.json"), "--seconds", "1", "--from", snapshot);

        Assert.That(code, Is.EqualTo(ExitCodes.Usage));
        Assert.That(_err.ToString(), Does.Contain("past the run's last"));
    }
}
