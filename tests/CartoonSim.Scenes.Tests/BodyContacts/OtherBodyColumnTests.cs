using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Numerics;
using CartoonSim.Scenes;
using NUnit.Framework;

namespace CartoonSim.Scenes.Tests.BodyContacts;

/// <summary>The <c>other</c> column of the trace and events CSV: the other body of a body–body event.</summary>
[TestFixture]
public sealed class OtherBodyColumnTests
{
    private const float Dt = 1f / 60f;

    /// <summary>
    /// Rigid balls 0 and 1 (no stretch) meet head on at x = 0 when their 3 m gap has closed at 8 m/s (t = 0.375 s);
    /// ball 2 hits the wall x = 6 (collider 0).
    /// </summary>
    private static SceneInstance Pair()
    {
        SceneBody[] bodies =
        [
            new(SceneShape.Sphere(0.5f), new Vector3(-2f, 0f, 0f), new Vector3(4f, 0f, 0f), CartoonStyle.Rigid),
            new(SceneShape.Sphere(0.5f), new Vector3(2f, 0f, 0f), new Vector3(-4f, 0f, 0f), CartoonStyle.Rigid),
            new(SceneShape.Sphere(0.5f), new Vector3(3.5f, 5f, 0f), new Vector3(4f, 0f, 0f), CartoonStyle.Figure1),
        ];
        SceneCollider[] colliders = [SceneCollider.HalfSpace(-Vector3.UnitX, new Vector3(6f, 0f, 0f))];
        return new SceneDef("pair", Vector3.Zero, DeformationMode.Volume, bodies, colliders, bodyContacts: true).CreateWorld();
    }

    private static int IndexOf(IReadOnlyList<BodyId> bodies, BodyId id)
    {
        for (int i = 0; i < bodies.Count; i++)
        {
            if (bodies[i] == id)
            {
                return i;
            }
        }

        return -1;
    }

    [Test]
    public void EventReader_ReadsTheOtherBodyOfEveryEvent_AsTheWorldReportedIt()
    {
        SceneInstance instance = Pair();
        var expected = new List<EventRow>();
        using var text = new StringWriter();
        using (var events = new EventWriter(text, instance, leaveOpen: true))
        {
            for (int frame = 0; frame < 60; frame++)
            {
                instance.Step(Dt);
                foreach (CartoonEvent e in instance.World.Events)
                {
                    int? collider = e.Collider.IsNull ? null : 0;
                    int? other = e.OtherBody.IsNull ? null : IndexOf(instance.Bodies, e.OtherBody);
                    expected.Add(new EventRow(e.Time, IndexOf(instance.Bodies, e.Body), e.Kind, collider, e.Point, e.Normal, e.Speed) { OtherBody = other });
                }

                events.WriteEvents(instance.World);
            }
        }

        IReadOnlyList<EventRow> rows = EventReader.Parse(text.ToString());

        Assert.That(rows, Is.EqualTo(expected));
        EventRow first = rows.First(r => r.Kind == CartoonEventKind.Impact && r.Body == 0);
        EventRow second = rows.First(r => r.Kind == CartoonEventKind.Impact && r.Body == 1);
        EventRow wall = rows.First(r => r.Kind == CartoonEventKind.Impact && r.Body == 2);
        Assert.That((first.OtherBody, first.Collider), Is.EqualTo(((int?)1, (int?)null)));
        Assert.That((second.OtherBody, second.Collider), Is.EqualTo(((int?)0, (int?)null)));
        Assert.That((wall.OtherBody, wall.Collider), Is.EqualTo(((int?)null, (int?)0)));
        Assert.That(first.Time, Is.EqualTo(0.375).Within(1e-5), "3 m closed at 8 m/s");
        Assert.That(text.ToString(), Does.Contain(",impact,,"), "a body-body impact has no collider");
    }

    [Test]
    public void TraceWriter_NamesTheOtherBodyOfEachEvent_InTheOrderOfTheEventColumn()
    {
        SceneInstance instance = Pair();
        var expectedOthers = new List<string>();
        using var text = new StringWriter();
        using (var trace = new TraceWriter(text, instance.Bodies, leaveOpen: true))
        {
            for (int frame = 0; frame < 60; frame++)
            {
                instance.Step(Dt);
                for (int b = 0; b < 3; b++)
                {
                    var entries = new List<string>();
                    foreach (CartoonEvent e in instance.World.Events)
                    {
                        if (e.Body == instance.Bodies[b])
                        {
                            entries.Add(e.OtherBody.IsNull ? "" : IndexOf(instance.Bodies, e.OtherBody).ToString(System.Globalization.CultureInfo.InvariantCulture));
                        }
                    }

                    expectedOthers.Add(entries.Any(x => x.Length > 0) ? string.Join(';', entries) : "");
                }

                trace.WriteFrame(instance.World);
            }
        }

        IReadOnlyList<TraceRow> rows = TraceReader.Parse(text.ToString());

        Assert.That(rows.Select(r => r.OtherBodies), Is.EqualTo(expectedOthers));
        TraceRow meet = rows.First(r => r.Body == 0 && r.EventNames.Contains("impact"));
        int at = Array.IndexOf(meet.EventNames, "impact");
        Assert.That(meet.OtherBodyIndices[at], Is.EqualTo(1));
        TraceRow wall = rows.First(r => r.Body == 2 && r.EventNames.Contains("impact"));
        Assert.That(wall.OtherBodies, Is.Empty, "a wall impact names no other body");
        Assert.That(wall.OtherBodyIndices, Has.All.Null);
        Assert.That(rows.Where(r => r.EventNames.Length == 0), Has.All.Matches<TraceRow>(r => r.OtherBodies.Length == 0));
    }

    [Test]
    public void Writers_LeaveTheOtherColumnEmpty_WhenTheOtherBodyIsNotListed()
    {
        SceneInstance instance = Pair();
        using var traceText = new StringWriter();
        using var eventText = new StringWriter();
        using (var trace = new TraceWriter(traceText, [instance.Bodies[0]], leaveOpen: true))
        using (var events = new EventWriter(eventText, [instance.Bodies[0]], instance.Colliders, leaveOpen: true))
        {
            for (int frame = 0; frame < 30; frame++)
            {
                instance.Step(Dt);
                trace.WriteFrame(instance.World);
                events.WriteEvents(instance.World);
            }
        }

        IReadOnlyList<EventRow> rows = EventReader.Parse(eventText.ToString());
        Assert.That(rows, Has.Some.Matches<EventRow>(r => r.Kind == CartoonEventKind.Impact), "ball 0 met ball 1 at 0.375 s");
        Assert.That(rows, Has.All.Matches<EventRow>(r => r.OtherBody == null));
        Assert.That(TraceReader.Parse(traceText.ToString()), Has.All.Matches<TraceRow>(r => r.OtherBodies.Length == 0));
    }

    [Test]
    public void Readers_ReadFilesWrittenBeforeTheOtherColumn_WithNoOtherBodies()
    {
        string trace = TraceWriter.HeaderWithoutOther + "\n0.5,0,collision,1,2,3,0,0,0,1,0.8,0,0,0,impact\n";
        string events = EventWriter.HeaderWithoutOther + "\n0.5,0,impact,1,0,0,0,0,1,0,4\n";

        TraceRow row = TraceReader.Parse(trace).Single();
        EventRow e = EventReader.Parse(events).Single();

        Assert.That(row.Center, Is.EqualTo(new Vector3(1f, 2f, 3f)));
        Assert.That(row.Events, Is.EqualTo("impact"));
        Assert.That(row.OtherBodies, Is.Empty);
        Assert.That(e.Collider, Is.EqualTo(1));
        Assert.That(e.OtherBody, Is.Null);
        Assert.That(e.Speed, Is.EqualTo(4f));
    }

    [TestCase("impact;max_squash", "1", "line 2, column other: expected one entry per event (2), got 1")]
    [TestCase("impact", "x", "line 2, column other: expected body indices joined with ';', got 'x'")]
    [TestCase("", "1", "line 2, column other: expected one entry per event (0), got 1")]
    public void TraceReader_Throws_WhenTheOtherColumnIsMalformed(string eventNames, string others, string expected)
    {
        string csv = TraceWriter.Header + $"\n0.5,0,collision,1,2,3,0,0,0,1,0.8,0,0,0,{eventNames},{others}\n";

        var ex = Assert.Throws<FormatException>(() => TraceReader.Parse(csv))!;

        Assert.That(ex.Message, Is.EqualTo(expected + "."));
    }

    [Test]
    public void EventReader_Throws_WhenTheOtherColumnIsNotABodyIndex()
    {
        string csv = EventWriter.Header + "\n0.5,0,impact,,0,0,0,1,0,0,4,-1\n";

        var ex = Assert.Throws<FormatException>(() => EventReader.Parse(csv))!;

        Assert.That(ex.Message, Does.StartWith("line 2, column other: expected a non-negative integer, got '-1'"));
    }
}
