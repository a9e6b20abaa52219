using System;
using System.Collections.Generic;
using System.IO;
using System.Numerics;
using CartoonSim.Scenes;
using NUnit.Framework;

namespace CartoonSim.Scenes.Tests;

/// <summary>The scene-format fields added for kinematic scripts, the extra style settings, mass and filters, and the text and file contracts.</summary>
[TestFixture]
public sealed class SceneFormatExtensionTests
{
    private const string FileName = "scripted.json";

    /// <summary>A valid scene using every new field; each malformed case changes one thing.</summary>
    private const string Valid = """
        {
          "name": "scripted",
          "bodies": [
            { "shape": { "kind": "sphere", "radius": 0.5 }, "position": [0, 4, 0],
              "style": { "preset": "soft", "maxPhaseDuration": 2.5, "neverRest": true, "friction": 0.9, "rolls": true, "rollingFriction": 0.2 },
              "mass": 3, "density": 2, "filter": { "category": 2, "mask": 4294967293, "group": -1 } },
            { "shape": { "kind": "sphere", "radius": 0.5 }, "position": [3, 4, 0], "style": { "restitution": 0.3, "maxPhaseDuration": "infinity" } }
          ],
          "colliders": [
            { "kind": "box", "center": [0, 0, 0], "halfExtents": [5, 0.5, 5], "filter": { "mask": 1 } },
            { "kind": "box", "center": [-4, 1, 0], "halfExtents": [1, 0.1, 1], "kinematic": true,
              "motion": { "kind": "path", "waypoints": [
                { "time": 1, "position": [0, 1, 0] },
                { "time": 2, "position": [0, 1.5, 0], "orientation": [0, 0, 0.38268343, 0.9238795] }
              ] } },
            { "kind": "halfSpace", "normal": [-1, 0, 0], "point": [6, 0, 0], "kinematic": true, "motion": { "kind": "velocity", "linear": [-0.5, 0, 0] } },
            { "kind": "box", "center": [0, 3, 0], "halfExtents": [1, 0.1, 0.5], "kinematic": true, "motion": { "kind": "velocity", "angular": [0, 0, 1.5] } }
          ]
        }
        """;

    private static IEnumerable<TestCaseData> MalformedCases()
    {
        static TestCaseData Case(string name, string find, string replace, string path, string expected) =>
            new TestCaseData(find, replace, path, expected).SetName($"Parse_Rejects_When{name}");

        yield return Case("MotionKindUnknown", "\"kind\": \"path\"", "\"kind\": \"spline\"", "colliders[1].motion.kind", "expected one of velocity, path; got \"spline\"");
        yield return Case("WaypointTimesDoNotIncrease", "\"time\": 2", "\"time\": 1", "colliders[1].motion.waypoints[1].time", "times increase strictly");
        yield return Case("WaypointTimeIsZero", "\"time\": 1,", "\"time\": 0,", "colliders[1].motion.waypoints[0].time", "finite and > 0 (time 0 is the collider's own pose)");
        yield return Case("WaypointTimeIsAString", "\"time\": 1,", "\"time\": \"soon\",", "colliders[1].motion.waypoints[0].time", "expected a number, got the string \"soon\"");
        yield return Case("WaypointTimeMissing", "{ \"time\": 1, \"position\"", "{ \"position\"", "colliders[1].motion.waypoints[0].time", "missing required field");
        yield return Case("WaypointHasUnknownProperty", "\"time\": 1,", "\"time\": 1, \"speed\": 2,", "colliders[1].motion.waypoints[0].speed", "unknown property; expected one of time, position, orientation");
        yield return Case("WaypointOrientationNotUnit", "[0, 0, 0.38268343, 0.9238795]", "[0, 0, 0.5, 0.5]", "colliders[1].motion.waypoints[1].orientation", "unit quaternion");
        yield return Case("WaypointLegTooFast", "\"time\": 1,", "\"time\": 1e-6,", "colliders[1].motion.waypoints[0]", "the limits are 100000 m/s");
        yield return Case("WaypointPositionTooFar", "\"position\": [0, 1, 0] }", "\"position\": [0, 1e8, 0] }", "colliders[1].motion.waypoints[0].position", "within +-10000000 m");
        yield return Case("MotionOnStaticCollider", "\"filter\": { \"mask\": 1 }", "\"motion\": { \"kind\": \"velocity\", \"linear\": [1, 0, 0] }", "colliders[0].motion", "needs a kinematic collider (kinematic: true)");
        yield return Case("HalfSpaceTurns", "\"linear\": [-0.5, 0, 0]", "\"angular\": [0, 1, 0]", "colliders[2].motion.angular", "half-spaces move but do not turn");
        yield return Case("AngularOverLimit", "\"angular\": [0, 0, 1.5]", "\"angular\": [0, 0, 2e4]", "colliders[3].motion.angular", "at most 10000 rad/s");
        yield return Case("VelocityHasWaypoints", "\"angular\": [0, 0, 1.5]", "\"waypoints\": []", "colliders[3].motion.waypoints", "unknown property; expected one of kind, linear, angular");
        yield return Case("FrictionOutOfRange", "\"friction\": 0.9", "\"friction\": 11", "bodies[0].style.friction", "must be in [0, 10]");
        yield return Case("RollingFrictionNegative", "\"rollingFriction\": 0.2", "\"rollingFriction\": -1", "bodies[0].style.rollingFriction", "must be in [0, 10]");
        yield return Case("RollsNotBool", "\"rolls\": true", "\"rolls\": 1", "bodies[0].style.rolls", "expected true or false");
        yield return Case("NeverRestNotBool", "\"neverRest\": true", "\"neverRest\": \"yes\"", "bodies[0].style.neverRest", "expected true or false");
        yield return Case("MaxPhaseDurationZero", "\"maxPhaseDuration\": 2.5", "\"maxPhaseDuration\": 0", "bodies[0].style.maxPhaseDuration", "must be > 0 (seconds) or \"infinity\"");
        yield return Case("MaxPhaseDurationWord", "\"maxPhaseDuration\": \"infinity\"", "\"maxPhaseDuration\": \"forever\"", "bodies[1].style.maxPhaseDuration", "expected a number > 0 or \"infinity\" (no cap), got the string \"forever\"");
        yield return Case("MassNegative", "\"mass\": 3", "\"mass\": -3", "bodies[0].mass", "mass must be finite and >= 0");
        yield return Case("DensityZero", "\"density\": 2", "\"density\": 0", "bodies[0].density", "density must be finite and > 0");
        yield return Case("FilterMaskNegative", "\"mask\": 4294967293", "\"mask\": -3", "bodies[0].filter.mask", "unsigned 32-bit integer in [0, 4294967295]");
        yield return Case("FilterCategoryTooLarge", "\"category\": 2", "\"category\": 4294967296", "bodies[0].filter.category", "unsigned 32-bit integer");
        yield return Case("FilterHasUnknownProperty", "\"filter\": { \"mask\": 1 }", "\"filter\": { \"layer\": 1 }", "colliders[0].filter.layer", "unknown property; expected one of category, mask, group");
    }

    [TestCaseSource(nameof(MalformedCases))]
    public void Parse_Throws_WhenNewFieldIsMalformed(string find, string replace, string path, string expected)
    {
        Assert.That(Valid.Contains(find, StringComparison.Ordinal), Is.True, "the case must change the base document");
        string json = Valid.Replace(find, replace);

        var ex = Assert.Throws<SceneFormatException>(() => SceneReader.Parse(json, FileName))!;

        Assert.That(ex.JsonPath, Is.EqualTo(path), ex.Message);
        Assert.That(ex.Problem, Does.Contain(expected));
        Assert.That(ex.Message, Does.StartWith($"{FileName}: {path}: "));
    }

    [Test]
    public void Parse_Throws_WhenPathHasNoWaypoints()
    {
        const string json = """
            { "colliders": [ { "kind": "box", "center": [0, 0, 0], "halfExtents": [1, 1, 1], "kinematic": true, "motion": { "kind": "path", "waypoints": [] } } ] }
            """;

        var ex = Assert.Throws<SceneFormatException>(() => SceneReader.Parse(json, FileName))!;

        Assert.That(ex.JsonPath, Is.EqualTo("colliders[0].motion.waypoints"), ex.Message);
        Assert.That(ex.Problem, Does.Contain("at least one waypoint"));
    }

    [Test]
    public void Parse_ReadsEveryNewField_WhenDocumentUsesThem()
    {
        SceneDef scene = SceneReader.Parse(Valid, FileName);

        CartoonStyle expectedStyle = CartoonStyle.Soft.WithMaxPhaseDuration(2.5f).WithNeverRest(true).WithFriction(0.9f).WithRolling(true, 0.2f);
        Assert.That(scene.Bodies[0].Style, Is.EqualTo(expectedStyle));
        Assert.That(scene.Bodies[0].Mass, Is.EqualTo(3f));
        Assert.That(scene.Bodies[0].Density, Is.EqualTo(2f));
        Assert.That(scene.Bodies[0].Filter, Is.EqualTo(new CollisionFilter(2u, 4294967293u, -1)));
        Assert.That(scene.Bodies[1].Style.MaxPhaseDuration, Is.EqualTo(float.PositiveInfinity));
        Assert.That(scene.Bodies[1].Style.Restitution, Is.EqualTo(0.3f));
        Assert.That(scene.Bodies[1].Filter, Is.EqualTo(CollisionFilter.Default));
        Assert.That(scene.Bodies[1].Density, Is.EqualTo(1f), "density defaults to 1");
        Assert.That(scene.Colliders[0].Filter, Is.EqualTo(CollisionFilter.Default with { Mask = 1u }), "omitted filter fields keep the default's");
        KinematicMotion path = scene.Colliders[1].Motion!;
        Assert.That(path.Kind, Is.EqualTo(KinematicMotionKind.Path));
        Assert.That(path.Waypoints, Is.EqualTo(new[]
        {
            new KinematicWaypoint(1.0, new Vector3(0f, 1f, 0f)),
            new KinematicWaypoint(2.0, new Vector3(0f, 1.5f, 0f), new Quaternion(0f, 0f, 0.38268343f, 0.9238795f)),
        }));
        Assert.That(scene.Colliders[2].Motion, Is.EqualTo(KinematicMotion.Velocity(new Vector3(-0.5f, 0f, 0f), Vector3.Zero)));
        Assert.That(scene.Colliders[3].Motion, Is.EqualTo(KinematicMotion.Velocity(Vector3.Zero, new Vector3(0f, 0f, 1.5f))), "linear defaults to zero");
    }

    [Test]
    public void CreateWorld_PassesMassFilterAndVelocityToTheWorld_WhenBuilt()
    {
        SceneInstance instance = SceneReader.Parse(Valid, FileName).CreateWorld();
        CartoonWorld world = instance.World;

        Assert.That(world.GetMass(instance.Bodies[0]), Is.EqualTo(3f));
        Assert.That(world.GetMass(instance.Bodies[1]), Is.EqualTo(4f / 3f * MathF.PI * 0.125f).Within(1e-6f), "density 1 times the sphere's volume");
        Assert.That(world.GetFilter(instance.Bodies[0]), Is.EqualTo(new CollisionFilter(2u, 4294967293u, -1)));
        Assert.That(world.GetStyle(instance.Bodies[0]).Rolls, Is.True);
        instance.Step(0.5f);
        Assert.That(world.GetColliderVelocity(instance.Colliders[2]), Is.EqualTo(new Vector3(-0.5f, 0f, 0f)));
        Assert.That(world.GetColliderAngularVelocity(instance.Colliders[3]), Is.EqualTo(new Vector3(0f, 0f, 1.5f)));
        Assert.That(world.GetColliderPose(instance.Colliders[1]).Position, Is.EqualTo(new Vector3(-2f, 1f, 0f)), "half-way along the first leg");
    }

    [Test]
    public void Parse_Throws_WhenPlanarScriptMovesInZ()
    {
        string json = Valid.Replace("\"name\": \"scripted\",", "\"name\": \"scripted\", \"deformation\": \"planar\",")
            .Replace("\"position\": [0, 1, 0] }", "\"position\": [0, 1, 1] }");

        var ex = Assert.Throws<SceneFormatException>(() => SceneReader.Parse(json, FileName))!;

        Assert.That(ex.JsonPath, Is.EqualTo("colliders[1].motion.waypoints[0].position"));
        Assert.That(ex.Problem, Does.Contain("keep the collider's z (0) for planar deformation"));
    }

    [Test]
    public void Parse_Throws_WhenPlanarHalfSpaceIsTilted()
    {
        string json = """{ "deformation": "planar", "colliders": [ { "kind": "halfSpace", "normal": [0, 1, 1], "point": [0, 0, 0] } ] }""";

        var ex = Assert.Throws<SceneFormatException>(() => SceneReader.Parse(json, FileName))!;

        Assert.That(ex.JsonPath, Is.EqualTo("colliders[0].normal"));
        Assert.That(ex.Problem, Does.Contain("z = 0 for planar"));
    }

    [TestCase("""{ "name": "a\uD800b" }""", "name", "lone surrogate escape")]
    [TestCase("""{ "name": "a\uDC00" }""", "name", "lone surrogate escape")]
    [TestCase("""{ "deformation": "\uD83D" }""", "deformation", "lone surrogate escape")]
    [TestCase("""{ "bodies": [ { "shape": { "kind": "sphere", "radius": 1 }, "position": [0, 0, 0], "style": "fig\uDE00" } ] }""", "bodies[0].style", "lone surrogate escape")]
    [TestCase("""{ "na\uDC00me": "x" }""", "$", "property name has a lone surrogate escape")]
    public void Parse_ThrowsSceneFormatException_WhenAStringEscapesALoneSurrogate(string json, string path, string expected)
    {
        var ex = Assert.Throws<SceneFormatException>(() => SceneReader.Parse(json, FileName))!;

        Assert.That(ex.JsonPath, Is.EqualTo(path));
        Assert.That(ex.Problem, Does.Contain(expected));
    }

    [Test]
    public void Parse_ThrowsSceneFormatException_WhenTheTextHoldsALoneSurrogate()
    {
        string json = "{\n  \"name\": \"ab\uD800c\"\n}";

        var ex = Assert.Throws<SceneFormatException>(() => SceneReader.Parse(json, FileName))!;

        Assert.That(ex.JsonPath, Is.EqualTo("line 2, column 14"));
        Assert.That(ex.Problem, Does.Contain("lone UTF-16 surrogate U+D800"));
    }

    [Test]
    public void Parse_KeepsSurrogatePairs_WhenEscapedCorrectly()
    {
        SceneDef scene = SceneReader.Parse("""{ "name": "ball \uD83C\uDFC0" }""", FileName);

        Assert.That(scene.Name, Is.EqualTo("ball \U0001F3C0"));
    }

    [Test]
    public void SceneDef_Throws_WhenNameHasALoneSurrogate()
    {
        var ex = Assert.Throws<ArgumentException>(() => new SceneDef("bad\uD800", Vector3.Zero, DeformationMode.Volume, [], []))!;

        Assert.That(ex.ParamName, Is.EqualTo("name"));
        Assert.That(ex.Message, Does.Contain("lone surrogate U+D800 at index 3"));
    }

    [Test]
    public void Load_ThrowsIOException_WhenPathIsADirectory()
    {
        string dir = Path.Combine(Path.GetTempPath(), "cartoonsim-dir-" + Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(dir);
        try
        {
            Assert.That(() => SceneReader.Load(dir), Throws.InstanceOf<IOException>().With.Message.Contains("is a directory"));
            Assert.That(() => TraceReader.Load(dir), Throws.InstanceOf<IOException>().With.Message.Contains("is a directory"));
            Assert.That(() => EventReader.Load(dir), Throws.InstanceOf<IOException>().With.Message.Contains("is a directory"));
        }
        finally
        {
            Directory.Delete(dir);
        }
    }

    [Test]
    public void Load_ThrowsIOException_WhenFileIsMissing()
    {
        string path = Path.Combine(Path.GetTempPath(), "cartoonsim-missing-" + Guid.NewGuid().ToString("N") + ".json");

        Assert.That(() => SceneReader.Load(path), Throws.InstanceOf<IOException>());
    }
}
