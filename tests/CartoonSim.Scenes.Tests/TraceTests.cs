using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using CartoonSim.Scenes;
using NUnit.Framework;

namespace CartoonSim.Scenes.Tests;

[TestFixture]
public sealed class TraceTests
{
    [Test]
    public void TraceReader_ReturnsWorldValues_WhenReadingFigure1Trace()
    {
        SceneInstance instance = SceneLibrary.Figure1().CreateWorld();
        CartoonWorld world = instance.World;
        BodyId ball = instance.Bodies[0];
        var expected = new List<TraceRow>();
        using var text = new StringWriter();
        using (var trace = new TraceWriter(text, instance.Bodies, leaveOpen: true))
        {
            for (int frame = 0; frame < 120; frame++)
            {
                world.Step(1f / 60f);
                var names = new List<string>();
                foreach (CartoonEvent e in world.Events)
                {
                    names.Add(TraceWriter.EventName(e.Kind));
                }

                BodyPose pose = world.GetPose(ball);
                expected.Add(new TraceRow(world.Time, 0, pose.Mode, pose.Center, pose.Orientation, pose.Stretch, world.GetMotion(ball).Velocity, string.Join(';', names)));
                trace.WriteFrame(world);
            }

            Assert.That(trace.FrameCount, Is.EqualTo(120));
            Assert.That(trace.RowCount, Is.EqualTo(120));
        }

        IReadOnlyList<TraceRow> rows = TraceReader.Parse(text.ToString());

        Assert.That(rows, Is.EqualTo(expected));
        Assert.That(rows, Has.Some.Matches<TraceRow>(r => r.Events == "impact"));
        Assert.That(rows, Has.Some.Matches<TraceRow>(r => r.Mode == BodyMode.Collision));
    }

    [Test]
    public void TraceWriter_WritesHeaderAndInvariantNumbers_WhenCultureUsesCommas()
    {
        var culture = System.Globalization.CultureInfo.CurrentCulture;
        System.Globalization.CultureInfo.CurrentCulture = new System.Globalization.CultureInfo("de-DE");
        try
        {
            SceneInstance instance = SceneLibrary.FreeFlight(2, 1).CreateWorld();
            using var text = new StringWriter();
            using (var trace = new TraceWriter(text, instance.Bodies, leaveOpen: true))
            {
                instance.World.Step(0.1f);
                trace.WriteFrame(instance.World);
            }

            string[] lines = text.ToString().Split('\n', StringSplitOptions.RemoveEmptyEntries);
            Assert.That(lines[0], Is.EqualTo("time,body,mode,cx,cy,cz,qx,qy,qz,qw,stretch,vx,vy,vz,event,other"));
            Assert.That(lines, Has.Length.EqualTo(3));
            Assert.That(lines[1].Split(','), Has.Length.EqualTo(16));
            Assert.That(lines[2], Does.StartWith("0.10000000149011612,1,free,"));
        }
        finally
        {
            System.Globalization.CultureInfo.CurrentCulture = culture;
        }
    }

    [Test]
    public void TraceWriter_JoinsEventNames_WhenBodyHasSeveralEventsInOneFrame()
    {
        SceneInstance instance = SceneLibrary.Figure1().CreateWorld();
        using var text = new StringWriter();
        using (var trace = new TraceWriter(text, instance.Bodies, leaveOpen: true))
        {
            // One long frame holds the impact, the maximum squash and the take-off of the first bounce.
            instance.World.Step(2f);
            trace.WriteFrame(instance.World);
        }

        TraceRow row = TraceReader.Parse(text.ToString())[0];

        Assert.That(row.EventNames, Is.EqualTo(new[] { "impact", "max_squash", "takeoff" }));
    }

    [TestCase("time,body\n", "line 1: expected the header")]
    [TestCase("time,body,mode,cx,cy,cz,qx,qy,qz,qw,stretch,vx,vy,vz,event\n0,0,free,1,2,3\n", "line 2: expected 15 columns, got 6")]
    [TestCase("time,body,mode,cx,cy,cz,qx,qy,qz,qw,stretch,vx,vy,vz,event\n0,0,flying,0,0,0,0,0,0,1,1,0,0,0,\n", "line 2, column mode: expected free, collision, rest or slide")]
    [TestCase("time,body,mode,cx,cy,cz,qx,qy,qz,qw,stretch,vx,vy,vz,event\n0,0,free,0,x,0,0,0,0,1,1,0,0,0,\n", "line 2, column cy")]
    public void TraceReader_Throws_WhenTraceIsMalformed(string csv, string expected)
    {
        var ex = Assert.Throws<FormatException>(() => TraceReader.Parse(csv))!;

        Assert.That(ex.Message, Does.StartWith(expected));
    }

    /// <summary>A 0.5 m ball skimming a floor at 4 m/s: it bounces twice, then slides (from about 1.26 s) and rests.</summary>
    private static SceneDef Skimming() => new(
        "skim", SceneLibrary.EarthGravity, DeformationMode.Volume,
        [new SceneBody(SceneShape.Sphere(0.5f), new System.Numerics.Vector3(0f, 0.6f, 0f), new System.Numerics.Vector3(4f, 0f, 0f), CartoonStyle.Figure1)],
        [SceneCollider.HalfSpace(System.Numerics.Vector3.UnitY, System.Numerics.Vector3.Zero)]);

    [Test]
    public void TraceWriter_WritesSlideMode_WhenBodySlides()
    {
        SceneInstance instance = Skimming().CreateWorld();
        var modes = new List<BodyMode>();
        using var text = new StringWriter();
        using (var trace = new TraceWriter(text, instance.Bodies, leaveOpen: true))
        {
            for (int frame = 0; frame < 120; frame++)
            {
                instance.Step(1f / 60f);
                modes.Add(instance.World.GetMode(instance.Bodies[0]));
                trace.WriteFrame(instance.World);
            }
        }

        IReadOnlyList<TraceRow> rows = TraceReader.Parse(text.ToString());

        Assert.That(modes, Has.Member(BodyMode.Slide));
        Assert.That(rows.Select(r => r.Mode), Is.EqualTo(modes));
        Assert.That(text.ToString(), Does.Contain(",slide,"));
        Assert.That(rows.First(r => r.Mode == BodyMode.Slide).EventNames, Does.Contain("slide"));
    }

    [TestCase(BodyMode.FreeSpace, "free")]
    [TestCase(BodyMode.Collision, "collision")]
    [TestCase(BodyMode.Rest, "rest")]
    [TestCase(BodyMode.Slide, "slide")]
    public void ModeName_IsTheTraceName_ForEveryMode(BodyMode mode, string name)
    {
        Assert.That(TraceWriter.ModeName(mode), Is.EqualTo(name));
    }

    [Test]
    public void ModeName_Throws_WhenModeIsUndefined()
    {
        Assert.That(() => TraceWriter.ModeName((BodyMode)9), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("mode"));
    }

    [Test]
    public void TraceWriter_Throws_WhenBodyIsListedTwice()
    {
        SceneInstance instance = SceneLibrary.Figure1().CreateWorld();

        Assert.That(() => new TraceWriter(TextWriter.Null, [instance.Bodies[0], instance.Bodies[0]]), Throws.ArgumentException);
    }
}
