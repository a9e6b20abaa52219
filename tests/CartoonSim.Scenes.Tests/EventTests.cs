using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using CartoonSim.Scenes;
using NUnit.Framework;

namespace CartoonSim.Scenes.Tests;

[TestFixture]
public sealed class EventTests
{
    private const float Dt = 1f / 60f;

    [Test]
    public void EventReader_ReturnsWorldEventsExactly_WhenReadingFigure7Events()
    {
        SceneInstance instance = SceneLibrary.Figure7().CreateWorld();
        var expected = new List<EventRow>();
        using var text = new StringWriter();
        using (var events = new EventWriter(text, instance, leaveOpen: true))
        {
            for (int frame = 0; frame < 180; frame++)
            {
                instance.Step(Dt);
                foreach (CartoonEvent e in instance.World.Events)
                {
                    int? collider = e.Collider.IsNull ? null : IndexOf(instance.Colliders, e.Collider);
                    expected.Add(new EventRow(e.Time, IndexOf(instance.Bodies, e.Body), e.Kind, collider, e.Point, e.Normal, e.Speed));
                }

                events.WriteEvents(instance.World);
            }

            Assert.That(events.RowCount, Is.EqualTo(expected.Count));
        }

        IReadOnlyList<EventRow> rows = EventReader.Parse(text.ToString());

        Assert.That(rows, Is.EqualTo(expected));
        Assert.That(rows[0].Kind, Is.EqualTo(CartoonEventKind.Impact));
        Assert.That(rows[0].Collider, Is.EqualTo(0), "the floor first");
        Assert.That(rows, Has.Some.Matches<EventRow>(r => r.Kind == CartoonEventKind.ContactQueued && r.Collider == 1), "the wall is queued");
    }

    [Test]
    public void EventWriter_LeavesColliderEmpty_WhenTheGameWakesABody()
    {
        SceneInstance instance = SceneLibrary.Figure1().CreateWorld();
        for (int frame = 0; frame < 600 && instance.World.GetMode(instance.Bodies[0]) != BodyMode.Rest; frame++)
        {
            instance.Step(Dt);
        }

        Assert.That(instance.World.GetMode(instance.Bodies[0]), Is.EqualTo(BodyMode.Rest));
        using var text = new StringWriter();
        using (var events = new EventWriter(text, instance, leaveOpen: true))
        {
            instance.World.SetVelocity(instance.Bodies[0], new System.Numerics.Vector3(0f, 3f, 0f));
            instance.Step(Dt);
            events.WriteEvents(instance.World);
        }

        string[] lines = text.ToString().Split('\n', StringSplitOptions.RemoveEmptyEntries);
        Assert.That(lines[1], Does.StartWith($"{instance.World.PreviousTime.ToString("R", CultureInfo.InvariantCulture)},0,wake,,"));
        Assert.That(EventReader.Parse(text.ToString())[0].Collider, Is.Null);
    }

    [Test]
    public void EventWriter_WritesInvariantNumbers_WhenCultureUsesCommas()
    {
        CultureInfo culture = CultureInfo.CurrentCulture;
        CultureInfo.CurrentCulture = new CultureInfo("de-DE");
        try
        {
            SceneInstance instance = SceneLibrary.Figure1().CreateWorld();
            using var text = new StringWriter();
            using (var events = new EventWriter(text, instance, leaveOpen: true))
            {
                instance.Step(2f);
                events.WriteEvents(instance.World);
            }

            string[] lines = text.ToString().Split('\n', StringSplitOptions.RemoveEmptyEntries);
            Assert.That(lines[0], Is.EqualTo("time,body,kind,collider,px,py,pz,nx,ny,nz,speed,other"));
            Assert.That(lines, Has.Length.EqualTo(4), "impact, max_squash, takeoff in the one long step");
            Assert.That(lines[1].Split(','), Has.Length.EqualTo(12));
            Assert.That(lines[1], Does.Match(@"^1\.4\d*,0,impact,0,"));
        }
        finally
        {
            CultureInfo.CurrentCulture = culture;
        }
    }

    [Test]
    public void EventWriter_SkipsUnlistedBodies_AndLeavesUnlistedCollidersEmpty()
    {
        SceneInstance instance = SceneLibrary.FloorDrop(2, 1).CreateWorld();
        using var text = new StringWriter();
        using (var events = new EventWriter(text, [instance.Bodies[1]], [], leaveOpen: true))
        {
            instance.Step(3f);
            events.WriteEvents(instance.World);
        }

        IReadOnlyList<EventRow> rows = EventReader.Parse(text.ToString());
        Assert.That(rows, Is.Not.Empty);
        Assert.That(rows, Has.All.Matches<EventRow>(r => r.Body == 0 && r.Collider == null));
    }

    [Test]
    public void EventWriter_Throws_WhenAHandleIsListedTwice()
    {
        SceneInstance instance = SceneLibrary.Figure7().CreateWorld();

        Assert.That(() => new EventWriter(TextWriter.Null, [instance.Bodies[0], instance.Bodies[0]], []),
            Throws.ArgumentException.With.Property("ParamName").EqualTo("bodies"));
        Assert.That(() => new EventWriter(TextWriter.Null, instance.Bodies, [instance.Colliders[1], instance.Colliders[1]]),
            Throws.ArgumentException.With.Property("ParamName").EqualTo("colliders"));
    }

    [TestCase("time,body\n", "line 1: expected the header")]
    [TestCase("time,body,kind,collider,px,py,pz,nx,ny,nz,speed\n0,0,impact,0,1,2\n", "line 2: expected 11 columns, got 6")]
    [TestCase("time,body,kind,collider,px,py,pz,nx,ny,nz,speed\n0,0,bounce,0,0,0,0,0,1,0,1\n", "line 2, column kind: expected an event trace name (impact, max_squash, takeoff, rest, wake, pending, slide, slide_end)")]
    [TestCase("time,body,kind,collider,px,py,pz,nx,ny,nz,speed\n0,0,impact,-1,0,0,0,0,1,0,1\n", "line 2, column collider: expected a non-negative integer")]
    [TestCase("time,body,kind,collider,px,py,pz,nx,ny,nz,speed\nx,0,impact,0,0,0,0,0,1,0,1\n", "line 2, column time")]
    [TestCase("time,body,kind,collider,px,py,pz,nx,ny,nz,speed\n0,0,impact,0,0,0,0,0,1,0,fast\n", "line 2, column speed")]
    public void EventReader_Throws_WhenEventsAreMalformed(string csv, string expected)
    {
        var ex = Assert.Throws<FormatException>(() => EventReader.Parse(csv))!;

        Assert.That(ex.Message, Does.StartWith(expected));
    }

    private static int IndexOf<T>(IReadOnlyList<T> list, T item)
        where T : IEquatable<T>
    {
        for (int i = 0; i < list.Count; i++)
        {
            if (list[i].Equals(item))
            {
                return i;
            }
        }

        return -1;
    }
}
