using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Numerics;
using CartoonSim.Scenes;
using NUnit.Framework;

namespace CartoonSim.Scenes.Tests;

[TestFixture]
public sealed class SceneRoundTripTests
{
    private static IEnumerable<TestCaseData> Scenes()
    {
        yield return new TestCaseData(SceneLibrary.Figure1()).SetArgDisplayNames("figure1");
        yield return new TestCaseData(SceneLibrary.Figure2()).SetArgDisplayNames("figure2");
        yield return new TestCaseData(SceneLibrary.Figure5()).SetArgDisplayNames("figure5");
        yield return new TestCaseData(SceneLibrary.Figure7()).SetArgDisplayNames("figure7");
        yield return new TestCaseData(SceneLibrary.BallInBox(20, 3, 0.7f)).SetArgDisplayNames("ballInBox");
        yield return new TestCaseData(SceneLibrary.FreeFlight(30, 4)).SetArgDisplayNames("freeFlight");
        yield return new TestCaseData(SceneLibrary.FloorDrop(25, 5)).SetArgDisplayNames("floorDrop");
        yield return new TestCaseData(SceneLibrary.BreakoutField(3, 250, 6)).SetArgDisplayNames("breakout");
        yield return new TestCaseData(EveryFeature()).SetArgDisplayNames("everyFeature");
        yield return new TestCaseData(SceneLibrary.SweepingPaddle()).SetArgDisplayNames("sweepingPaddle");
        yield return new TestCaseData(SceneLibrary.Windmill()).SetArgDisplayNames("windmill");
        yield return new TestCaseData(EveryScriptedFeature()).SetArgDisplayNames("everyScriptedFeature");
        yield return new TestCaseData(SceneLibrary.Billiards()).SetArgDisplayNames("billiards");
        yield return new TestCaseData(SceneLibrary.BallPit(40, seed: 3)).SetArgDisplayNames("ballPit");
    }

    /// <summary>Every kinematic script form, style setting, mass and filter, with awkward values.</summary>
    private static SceneDef EveryScriptedFeature()
    {
        Vector3[] points = [new(0, 0, 0), new(1, 0, 0), new(0, 1, 0), new(0, 0, 1)];
        var q = Quaternion.Normalize(new Quaternion(0.1f, -0.2f, 0.3f, 0.9f));
        CartoonStyle custom = new CartoonStyle(0.123456789f, 1.7f, 0.33333334f, 1e-7f, 2.5f, 0f)
            .WithMaxPhaseDuration(float.PositiveInfinity).WithNeverRest(true).WithFriction(1f / 3f).WithRolling(true, 0f);
        SceneBody[] bodies =
        [
            new(SceneShape.Sphere(0.5f), Vector3.Zero, Vector3.Zero, custom) { Mass = 1f / 7f, Filter = new CollisionFilter(4u, 0u, int.MinValue) },
            new(SceneShape.Sphere(0.5f), Vector3.One, Vector3.Zero, CartoonStyle.Stiff.WithFriction(0f)) { Density = 1e-3f },
            new(SceneShape.Sphere(0.5f), Vector3.UnitY, Vector3.Zero, CartoonStyle.Figure1.WithMaxPhaseDuration(1e-3f).WithRolling(false, 10f)),
        ];
        SceneCollider[] colliders =
        [
            SceneCollider.HalfSpace(Vector3.UnitY, Vector3.Zero, isKinematic: true)
                .WithMotion(KinematicMotion.Path([new(1.0 / 3.0, new Vector3(0f, 0.1f, 0f)), new(1e-3 + 1.0, new Vector3(-0f, 0f, 1e-7f))])),
            SceneCollider.Box(new Vector3(1, 2, 3), new Vector3(0.5f, 0.25f, 0.125f), q, isKinematic: true, userTag: 9)
                .WithMotion(KinematicMotion.Velocity(new Vector3(1f / 3f, 0f, -2f), new Vector3(0.1f, 0.2f, 0.3f)))
                .WithFilter(new CollisionFilter(uint.MaxValue, 2u, 5)),
            SceneCollider.Hull(points, new Vector3(5, 0, 0), Quaternion.Identity, isKinematic: true)
                .WithMotion(KinematicMotion.Path([new(0.1, new Vector3(5, 0, 0), q), new(1e6, new Vector3(6, 0, 0)), new(1e6 + 0.5, new Vector3(6, 1, 0), Quaternion.Identity)])),
        ];
        return new SceneDef("scripted", Vector3.Zero, DeformationMode.Volume, bodies, colliders);
    }

    [Test]
    public void Write_LeavesNewFieldsOut_WhenTheyHaveTheirDefaults()
    {
        string json = SceneWriter.Write(SceneLibrary.Figure7());

        foreach (string field in new[] { "motion", "filter", "mass", "density", "friction", "rolls", "neverRest", "maxPhaseDuration", "bodyContacts" })
        {
            Assert.That(json, Does.Not.Contain($"\"{field}\""), field);
        }
    }

    [Test]
    public void Write_NamesPresetWithExtraSettings_WhenOnlyTheExtrasDiffer()
    {
        var body = new SceneBody(SceneShape.Sphere(1f), Vector3.Zero, Vector3.Zero, CartoonStyle.Soft.WithFriction(0.25f).WithMaxPhaseDuration(float.PositiveInfinity));

        string json = SceneWriter.Write(new SceneDef("s", Vector3.Zero, DeformationMode.Volume, [body], []));

        Assert.That(json, Does.Contain("\"preset\": \"soft\""));
        Assert.That(json, Does.Contain("\"friction\": 0.25"));
        Assert.That(json, Does.Contain("\"maxPhaseDuration\": \"infinity\""));
        Assert.That(json, Does.Not.Contain("\"restitution\""), "the six paper parameters are the preset's");
    }

    [Test]
    public void Equals_IsFalse_WhenOnlyANewFieldDiffers()
    {
        SceneBody a = SceneLibrary.Figure1().Bodies[0];
        SceneCollider box = SceneCollider.Box(Vector3.Zero, Vector3.One, isKinematic: true);
        KinematicMotion path = KinematicMotion.Path([new(1.0, Vector3.One)]);

        Assert.That(new SceneBody(a.Shape, a.Position, a.Velocity, a.Style) { Mass = 2f }, Is.Not.EqualTo(a));
        Assert.That(new SceneBody(a.Shape, a.Position, a.Velocity, a.Style) { Filter = CollisionFilter.Default with { Group = 1 } }, Is.Not.EqualTo(a));
        Assert.That(box.WithMotion(path), Is.Not.EqualTo(box));
        Assert.That(box.WithMotion(path), Is.EqualTo(box.WithMotion(KinematicMotion.Path([new(1.0, Vector3.One)]))));
        Assert.That(box.WithMotion(path), Is.Not.EqualTo(box.WithMotion(KinematicMotion.Path([new(1.0, Vector3.One, Quaternion.Identity)]))), "an omitted orientation is kept as omitted");
        Assert.That(box.WithFilter(CollisionFilter.Default with { Mask = 1u }), Is.Not.EqualTo(box));
    }

    /// <summary>Every shape, collider kind and a non-preset style, with awkward float values.</summary>
    private static SceneDef EveryFeature()
    {
        Vector3[] points = [new(0, 0, 0), new(1, 0, 0), new(0, 1, 0), new(0, 0, 1), new(0.1f, 0.2f, 0.3f)];
        var custom = new CartoonStyle(0.123456789f, 1.7f, 0.33333334f, 1e-7f, 2.5f, 0f);
        var q = Quaternion.Normalize(new Quaternion(0.1f, -0.2f, 0.3f, 0.9f));
        SceneBody[] bodies =
        [
            new(SceneShape.Sphere(1e-3f), new Vector3(-0f, 1e20f, 3.1415927f), new Vector3(1f / 3f, 0f, -2f), q, custom, -5),
            new(SceneShape.Box(new Vector3(0.1f, 0.2f, 0.3f)), Vector3.One, Vector3.Zero, CartoonStyle.SoftAndHeavy),
            new(SceneShape.Cylinder(0.4f, 0.6f, 12), Vector3.One, Vector3.Zero, CartoonStyle.LightAndRigid),
            new(SceneShape.Hull(points), Vector3.One, Vector3.Zero, CartoonStyle.Rigid, int.MaxValue),
        ];
        SceneCollider[] colliders =
        [
            SceneCollider.HalfSpace(new Vector3(0f, 2f, 0f), new Vector3(0f, -1f, 0f)),
            SceneCollider.Box(new Vector3(1, 2, 3), new Vector3(0.5f, 0.25f, 0.125f), q, isKinematic: true, userTag: 9),
            SceneCollider.Hull(points, new Vector3(5, 0, 0), Quaternion.Identity, userTag: int.MinValue),
        ];
        return new SceneDef("every \"feature\" \u00e9", new Vector3(0.5f, -9.81f, 0f), DeformationMode.Volume, bodies, colliders);
    }

    [TestCaseSource(nameof(Scenes))]
    public void Parse_ReturnsEqualScene_WhenReadingWriterOutput(SceneDef scene)
    {
        string json = SceneWriter.Write(scene);

        SceneDef read = SceneReader.Parse(json, "roundtrip.json");

        Assert.That(read, Is.EqualTo(scene));
        Assert.That(SceneWriter.Write(read), Is.EqualTo(json));
    }

    [Test]
    public void Equals_IsFalse_WhenOneBodyDiffers()
    {
        SceneDef a = SceneLibrary.BallInBox(5, 1);
        SceneDef b = SceneLibrary.BallInBox(5, 1, restitution: 0.9f);

        Assert.That(a, Is.EqualTo(SceneLibrary.BallInBox(5, 1)));
        Assert.That(a, Is.Not.EqualTo(b));
    }

    [Test]
    public void Write_NamesPreset_WhenStyleEqualsPreset()
    {
        string json = SceneWriter.Write(SceneLibrary.Figure3());

        Assert.That(json, Does.Contain("\"style\": \"soft\""));
        Assert.That(json, Does.Not.Contain("\r"));
    }

    private static string RepoRoot()
    {
        for (var dir = new DirectoryInfo(TestContext.CurrentContext.TestDirectory); dir is not null; dir = dir.Parent)
        {
            if (File.Exists(Path.Combine(dir.FullName, "CartoonSim.sln")))
            {
                return dir.FullName;
            }
        }

        throw new DirectoryNotFoundException("CartoonSim.sln not found above the test directory");
    }

    [Test]
    public void DocsExample_Parses_WhenReadFromSceneFormatDoc()
    {
        string docs = Path.Combine(RepoRoot(), "docs", "scene-format.md");
        string text = File.ReadAllText(docs);
        int start = text.IndexOf("```json\n", StringComparison.Ordinal) + "```json\n".Length;
        int end = text.IndexOf("```", start, StringComparison.Ordinal);

        SceneDef scene = SceneReader.Parse(text[start..end], "scene-format.md");

        Assert.That(scene.Bodies, Has.Count.EqualTo(2));
        Assert.That(scene.Bodies[0].Style, Is.EqualTo(CartoonStyle.Soft.WithRestitution(0.7f)));
        Assert.That(scene.Colliders, Has.Count.EqualTo(3));
    }

    /// <summary>The bodies of the doc's fenced blocks of language <paramref name="language"/> ("" for plain blocks), in order.</summary>
    private static List<string> DocBlocks(string language)
    {
        string[] lines = File.ReadAllText(Path.Combine(RepoRoot(), "docs", "scene-format.md")).Split('\n');
        var blocks = new List<string>();
        string? open = null;
        var body = new System.Text.StringBuilder();
        foreach (string line in lines)
        {
            if (!line.StartsWith("```", StringComparison.Ordinal))
            {
                body.Append(line).Append('\n');
            }
            else if (open is null)
            {
                open = line[3..];
                body.Clear();
            }
            else
            {
                if (open == language)
                {
                    blocks.Add(body.ToString());
                }

                open = null;
            }
        }

        return blocks;
    }

    [Test]
    public void DocsScriptExample_Parses_WithAPathAndAVelocity()
    {
        List<string> blocks = DocBlocks("json");

        Assert.That(blocks, Has.Count.EqualTo(2));
        SceneDef scene = SceneReader.Parse(blocks[1], "scene-format.md");
        Assert.That(scene.Colliders[1].Motion!.Kind, Is.EqualTo(KinematicMotionKind.Path));
        Assert.That(scene.Colliders[1].Motion!.Waypoints, Has.Count.EqualTo(3));
        Assert.That(scene.Colliders[2].Motion, Is.EqualTo(KinematicMotion.Velocity(Vector3.Zero, new Vector3(0f, 0f, -2f))));
        Assert.That(scene.CreateWorld().HasPaths, Is.True);
    }

    [Test]
    public void DocsCsvExamples_Parse_WhenReadWithTheirReaders()
    {
        List<string> blocks = DocBlocks("csv");

        string trace = blocks.Find(b => b.StartsWith(TraceWriter.Header + "\n", StringComparison.Ordinal))!;
        string events = blocks.Find(b => b.StartsWith(EventWriter.Header + "\n", StringComparison.Ordinal))!;
        Assert.That(TraceReader.Parse(trace), Has.Count.EqualTo(2));
        EventRow row = EventReader.Parse(events).Single();
        Assert.That(row.Kind, Is.EqualTo(CartoonEventKind.Impact));
        Assert.That(row.Collider, Is.EqualTo(1));
    }
}
