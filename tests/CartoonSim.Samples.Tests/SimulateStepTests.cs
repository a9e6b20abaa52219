using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using CartoonSim.Demo;
using CartoonSim.Demo.Commands;
using CartoonSim.Scenes;
using NUnit.Framework;

namespace CartoonSim.Samples.Tests;

/// <summary>simulate's --dt, --hitch and --events options, and scripted scenes.</summary>
[TestFixture]
public sealed class SimulateStepTests
{
    private string _dir = null!;
    private StringWriter _out = null!;
    private StringWriter _err = null!;

    [SetUp]
    public void SetUp()
    {
        _dir = Path.Combine(Path.GetTempPath(), "cartoonsim-simulate-" + Guid.NewGuid().ToString("N"));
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

    [Test]
    public void Simulate_StepsAtDt_WhenDtIsGiven()
    {
        string trace = Path.Combine(_dir, "dt.csv");

        int code = Run("simulate", "--scene", Shipped("figure1.json"), "--seconds", "3", "--dt", "0.25", "--trace", trace);

        Assert.That(code, Is.EqualTo(ExitCodes.Ok), _err.ToString());
        IReadOnlyList<TraceRow> rows = TraceReader.Load(trace);
        Assert.That(rows, Has.Count.EqualTo(12));
        Assert.That(rows.Select(r => r.Time), Is.EqualTo(Enumerable.Range(1, 12).Select(i => 0.25 * i)), "0.25 is exact in binary");
        Assert.That(_out.ToString(), Does.Contain("simulated 12 frames of 0.25 s (3 s)"));
    }

    [Test]
    public void Simulate_TakesOneLongStep_WhenDtIsTenSeconds()
    {
        string events = Path.Combine(_dir, "events.csv");

        int code = Run("simulate", "--scene", Shipped("figure1.json"), "--dt", "10", "--events", events);

        Assert.That(code, Is.EqualTo(ExitCodes.Ok), _err.ToString());
        IReadOnlyList<EventRow> rows = EventReader.Load(events);
        Assert.That(_out.ToString(), Does.Contain("simulated 1 frames of 10 s (10 s)"));
        Assert.That(rows.Count(r => r.Kind == CartoonEventKind.Impact), Is.GreaterThan(1), "several bounces inside the one step");
        Assert.That(rows.Select(r => r.Time), Is.Ordered.And.All.InRange(0.0, 10.0));
    }

    [Test]
    public void Simulate_ReplacesTheSteadyStepsAHitchCovers_WhenHitchIsGiven()
    {
        string trace = Path.Combine(_dir, "hitch.csv");

        int code = Run("simulate", "--scene", Shipped("figure1.json"), "--seconds", "2", "--dt", "0.125", "--hitch", "0.5:0.25", "--trace", trace);

        Assert.That(code, Is.EqualTo(ExitCodes.Ok), _err.ToString());
        double[] times = TraceReader.Load(trace).Select(r => r.Time).ToArray();
        double[] steps = times.Select((t, i) => t - (i == 0 ? 0.0 : times[i - 1])).ToArray();
        // 4 steady steps to 0.5 s, the hitch to 0.75 s, then round(1.25 / 0.125) = 10 steady steps to 2 s.
        Assert.That(steps, Is.EqualTo(Enumerable.Repeat(0.125, 4).Append(0.25).Concat(Enumerable.Repeat(0.125, 10))));
        Assert.That(times[^1], Is.EqualTo(2.0));
        Assert.That(_out.ToString(), Does.Contain("simulated 15 frames of 0.125 s (2 s, 1 hitch step)"));
    }

    [Test]
    public void Simulate_TakesEveryHitch_WhenSeveralAreListed()
    {
        string trace = Path.Combine(_dir, "hitches.csv");

        int code = Run("simulate", "--scene", Shipped("figure1.json"), "--seconds", "1", "--fps", "8", "--hitch", "0:0.5,0.75:0.0625", "--trace", trace);

        Assert.That(code, Is.EqualTo(ExitCodes.Ok), _err.ToString());
        double[] times = TraceReader.Load(trace).Select(r => r.Time).ToArray();
        // The first hitch at once, round(0.25 x 8) = 2 steady steps, the second hitch, then round(0.1875 x 8) = 2 (banker's rounding of 1.5) steady steps.
        Assert.That(times, Is.EqualTo(new[] { 0.5, 0.625, 0.75, 0.8125, 0.9375, 1.0625 }));
        Assert.That(_out.ToString(), Does.Contain("2 hitch steps"));
    }

    [Test]
    public void Simulate_WritesOneRowPerEventMatchingTheTrace_WhenEventsIsGiven()
    {
        string trace = Path.Combine(_dir, "figure7.csv");
        string events = Path.Combine(_dir, "out", "figure7-events.csv");

        int code = Run("simulate", "--scene", Shipped("figure7.json"), "--seconds", "3", "--trace", trace, "--events", events);

        Assert.That(code, Is.EqualTo(ExitCodes.Ok), _err.ToString());
        IReadOnlyList<TraceRow> frames = TraceReader.Load(trace);
        IReadOnlyList<EventRow> rows = EventReader.Load(events);
        Assert.That(File.ReadAllText(events), Does.StartWith(EventWriter.Header + "\n"));
        Assert.That(rows.Select(r => TraceWriter.EventName(r.Kind)), Is.EqualTo(frames.SelectMany(f => f.EventNames)), "the same events, in order, as the trace's event column");
        Assert.That(rows.First(r => r.Kind == CartoonEventKind.Impact).Collider, Is.EqualTo(0), "floor");
        Assert.That(rows.First(r => r.Kind == CartoonEventKind.ContactQueued).Collider, Is.EqualTo(1), "wall");
        for (int i = 0, f = 0; i < rows.Count; i++)
        {
            while (frames[f].EventNames.Length == 0 || frames[f].Time < rows[i].Time)
            {
                f++;
            }

            Assert.That(rows[i].Time, Is.GreaterThan(frames[f].Time - 1.0 / 60.0 - 1e-9).And.LessThanOrEqualTo(frames[f].Time), $"event {i} lies inside its frame");
        }

        Assert.That(Directory.GetFiles(Path.GetDirectoryName(events)!), Has.Length.EqualTo(1), "no temporary file is left");
        Assert.That(_out.ToString(), Does.Contain($"events: {events} ({rows.Count} rows)"));
    }

    [Test]
    public void Simulate_PlaysThePaddleScript_WhenSceneHasWaypoints()
    {
        string events = Path.Combine(_dir, "paddle.csv");

        int code = Run("simulate", "--scene", Shipped("sweeping-paddle.json"), "--seconds", "2", "--events", events);

        Assert.That(code, Is.EqualTo(ExitCodes.Ok), _err.ToString());
        EventRow first = EventReader.Load(events).First(r => r.Kind == CartoonEventKind.Impact);
        Assert.That(first.Collider, Is.EqualTo(1), "the ball lands on the paddle the script swept under it");
        Assert.That(first.Time, Is.InRange(0.8, 1.2));
    }

    [Test]
    public void Simulate_KeepsOldEventsAndTrace_WhenSceneIsInvalid()
    {
        string scene = Path.Combine(_dir, "bad.json");
        File.WriteAllText(scene, SceneWriter.Write(SceneLibrary.SweepingPaddle()).Replace("\"time\": 1.2", "\"time\": 0.5"));
        string events = Path.Combine(_dir, "old-events.csv");
        File.WriteAllText(events, "previous events");

        int code = Run("simulate", "--scene", scene, "--events", events);

        Assert.That(code, Is.EqualTo(ExitCodes.BadScene));
        Assert.That(_err.ToString(), Does.Contain("bad.json: colliders[1].motion.waypoints[1].time: time must be finite and greater than the previous waypoint's (0.8)"));
        Assert.That(File.ReadAllText(events), Is.EqualTo("previous events"));
        Assert.That(Directory.GetFiles(_dir), Has.Length.EqualTo(2));
    }

    [TestCase(new[] { "--dt", "0.1", "--fps", "30" }, "give --fps or --dt, not both")]
    [TestCase(new[] { "--dt", "0" }, "'--dt' must be a number of seconds in (0, 3600]; got '0'")]
    [TestCase(new[] { "--dt", "1e-50" }, "'--dt' must be a number of seconds in (0, 3600]")]
    [TestCase(new[] { "--dt", "3601" }, "'--dt' must be a number of seconds in (0, 3600]")]
    [TestCase(new[] { "--dt", "fast" }, "'--dt' must be a number of seconds")]
    [TestCase(new[] { "--dt", "1e-9", "--seconds", "86400" }, "more than 1000000000 steps")]
    [TestCase(new[] { "--seconds", "1", "--dt", "4" }, "less than one step")]
    [TestCase(new[] { "--hitch", "1" }, "'--hitch' must be AT:DT[,AT:DT...]")]
    [TestCase(new[] { "--hitch", "-1:0.1" }, "'--hitch' must be AT:DT[,AT:DT...] with AT in [0, 86400]")]
    [TestCase(new[] { "--hitch", "1:0" }, "'--hitch' must be a number of seconds in (0, 3600]; got '0'")]
    [TestCase(new[] { "--hitch", "2:0.1,1:0.1" }, "increasing time order; 1:0.1 follows 2:0.1")]
    [TestCase(new[] { "--hitch", "10:0.1" }, "--hitch at 10 s is not inside the run (--seconds 10)")]
    [TestCase(new[] { "--hitch", "1:2,2:0.1" }, "--hitch at 2 s starts inside the previous hitch, which ends at 3 s")]
    [TestCase(new[] { "--trace", "same.csv", "--events", "same.csv" }, "--trace and --events must be different files")]
    [TestCase(new[] { "--events" }, "'--events' needs a value")]
    public void Simulate_ReturnsUsageError_WhenStepOptionsAreInvalid(string[] args, string expected)
    {
        int code = Run(["simulate", "--scene", "x.json", .. args]);

        Assert.That(code, Is.EqualTo(ExitCodes.Usage), _out.ToString());
        Assert.That(_err.ToString(), Does.Contain(expected));
    }

    [Test]
    public void StepPlan_CountsStepsAsBefore_WhenOnlyFpsIsGiven()
    {
        // 0.025 s x 60 fps = 1.5 frames rounds to 2 (banker's rounding), as simulate always did.
        StepPlan plan = StepPlan.Create(0.025, 1f / 60f, [], fps: 60);

        Assert.That(plan.StepCount, Is.EqualTo((long)Math.Round(0.025 * 60)));
        Assert.That(plan.StepLength(0), Is.EqualTo(1f / 60f));
    }

    [Test]
    public void StepPlan_PutsHitchesAtTheirSteps_WhenPlanned()
    {
        StepPlan plan = StepPlan.Create(10, 0.5f, [new Hitch(1.0, 2f), new Hitch(5.0, 0.25f)]);

        // 2 steady, hitch to 3 s, 4 steady to 5 s, hitch to 5.25 s, round(4.75 / 0.5) = 10 (banker's) steady.
        Assert.That(plan.StepCount, Is.EqualTo(2 + 1 + 4 + 1 + 10));
        Assert.That(Enumerable.Range(0, (int)plan.StepCount).Select(i => plan.StepLength(i)).Where(l => l != 0.5f), Is.EqualTo(new[] { 2f, 0.25f }));
        Assert.That(plan.StepLength(2), Is.EqualTo(2f));
        Assert.That(plan.StepLength(7), Is.EqualTo(0.25f));
    }
}
