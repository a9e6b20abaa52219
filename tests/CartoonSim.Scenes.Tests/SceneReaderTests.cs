using System.Collections.Generic;
using CartoonSim.Scenes;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Scenes.Tests;

[TestFixture]
public sealed class SceneReaderTests
{
    private const string FileName = "broken.json";

    /// <summary>A valid scene with three bodies; each malformed case changes one thing.</summary>
    private const string Valid = """
        {
          "version": 1,
          "name": "base",
          "gravity": [0, -9.81, 0],
          "deformation": "volume",
          "bodies": [
            { "shape": { "kind": "sphere", "radius": 0.5 }, "position": [0, 2, 0], "style": "figure1" },
            { "shape": { "kind": "cylinder", "radius": 0.4, "halfLength": 0.6, "sides": 0 }, "position": [1, 2, 0], "velocity": [1, 0, 0] },
            { "shape": { "kind": "box", "halfExtents": [0.5, 0.4, 0.3] }, "position": [2, 2, 0], "orientation": [0, 0, 0, 1],
              "style": { "restitution": 0.5, "maxStretch": 2, "minSquash": 0.5, "stretchRate": 0.1, "squashRate": 1, "restSpeed": 0.5 }, "userTag": 7 }
          ],
          "colliders": [
            { "kind": "halfSpace", "normal": [0, 1, 0], "point": [0, 0, 0] },
            { "kind": "box", "center": [0, -5, 0], "halfExtents": [1, 1, 1], "kinematic": true, "userTag": 3 }
          ]
        }
        """;

    private static IEnumerable<TestCaseData> MalformedCases()
    {
        static TestCaseData Case(string name, string find, string replace, string path, string expected) =>
            new TestCaseData(find, replace, path, expected).SetName($"Parse_Rejects_When{name}");

        yield return Case("RadiusIsAString", "\"radius\": 0.5", "\"radius\": \"big\"", "bodies[0].shape.radius", "expected a number, got the string \"big\"");
        yield return Case("BodyHasUnknownProperty", "\"style\": \"figure1\"", "\"style\": \"figure1\", \"colour\": 1", "bodies[0].colour", "unknown property; expected one of shape, position");
        yield return Case("ValueOverflowsFloat", "\"radius\": 0.5", "\"radius\": 1e39", "bodies[0].shape.radius", "expected a finite number");
        yield return Case("ValueIsNaNString", "\"restitution\": 0.5", "\"restitution\": \"NaN\"", "bodies[2].style.restitution", "expected a number");
        yield return Case("RestitutionOutOfRange", "\"restitution\": 0.5", "\"restitution\": 1.5", "bodies[2].style.restitution", "must be in [0, 1]");
        yield return Case("MinSquashZero", "\"minSquash\": 0.5", "\"minSquash\": 0", "bodies[2].style.minSquash", "must be in [0.01, 1]");
        yield return Case("PositionMissing", "\"position\": [0, 2, 0], ", "", "bodies[0].position", "missing required field");
        yield return Case("ShapeKindUnknown", "\"kind\": \"sphere\"", "\"kind\": \"torus\"", "bodies[0].shape.kind", "expected one of sphere, box, cylinder, hull; got \"torus\"");
        yield return Case("ShapeKindMissing", "{ \"kind\": \"sphere\", \"radius\": 0.5 }", "{ \"radius\": 0.5 }", "bodies[0].shape.kind", "missing required field");
        yield return Case("PropertyOfAnotherShapeKind", "\"halfExtents\": [0.5, 0.4, 0.3] }", "\"halfExtents\": [0.5, 0.4, 0.3], \"radius\": 1 }", "bodies[2].shape.radius", "unknown property");
        yield return Case("RadiusNegative", "\"radius\": 0.4", "\"radius\": -0.4", "bodies[1].shape.radius", "must be finite and > 0");
        yield return Case("SidesTooFew", "\"sides\": 0", "\"sides\": 2", "bodies[1].shape.sides", "sides must be 0 (analytic) or in [3, 256]");
        yield return Case("SidesNotInteger", "\"sides\": 0", "\"sides\": 2.5", "bodies[1].shape.sides", "expected a 32-bit integer, got 2.5");
        yield return Case("StylePresetUnknown", "\"style\": \"figure1\"", "\"style\": \"bouncy\"", "bodies[0].style", "one of the presets figure1, stiff, soft, lightAndRigid, softAndHeavy, rigid");
        yield return Case("GravityHasTwoComponents", "\"gravity\": [0, -9.81, 0]", "\"gravity\": [0, -9.81]", "gravity", "expected an array of 3 numbers [x, y, z], got an array of 2");
        yield return Case("VectorComponentIsNull", "\"position\": [1, 2, 0]", "\"position\": [1, null, 0]", "bodies[1].position[1]", "expected a number, got null");
        yield return Case("OrientationNotUnit", "\"orientation\": [0, 0, 0, 1]", "\"orientation\": [0, 0, 0, 2]", "bodies[2].orientation", "unit quaternion");
        yield return Case("HalfSpaceNormalZero", "\"normal\": [0, 1, 0]", "\"normal\": [0, 0, 0]", "colliders[0].normal", "non-zero");
        yield return Case("KinematicNotBool", "\"kinematic\": true", "\"kinematic\": \"yes\"", "colliders[1].kinematic", "expected true or false");
        yield return Case("ColliderKindUnknown", "\"kind\": \"halfSpace\"", "\"kind\": \"plane\"", "colliders[0].kind", "expected one of halfSpace, box, hull");
        yield return Case("ColliderBoxExtentNegative", "\"halfExtents\": [1, 1, 1]", "\"halfExtents\": [1, -1, 1]", "colliders[1].halfExtents", "finite components > 0");
        yield return Case("DeformationUnknown", "\"deformation\": \"volume\"", "\"deformation\": \"flat\"", "deformation", "expected \"volume\" or \"planar\"");
        yield return Case("VersionUnsupported", "\"version\": 1", "\"version\": 2", "version", "expected format version 1, got 2");
        yield return Case("PropertyDuplicated", "\"name\": \"base\"", "\"name\": \"base\", \"name\": \"again\"", "name", "duplicate property");
        yield return Case("NameNotString", "\"name\": \"base\"", "\"name\": 5", "name", "expected a string, got the number 5");
        yield return Case("HullHasTooFewPoints", "{ \"kind\": \"sphere\", \"radius\": 0.5 }", "{ \"kind\": \"hull\", \"points\": [[0, 0, 0], [1, 0, 0], [0, 1, 0]] }", "bodies[0].shape.points", "at least 4 points; got 3");
        yield return Case("PlanarBodyMovesInZ", "\"deformation\": \"volume\"", "\"deformation\": \"planar\"", "bodies[1].velocity", "z = 0 for planar");
        yield return Case("UserTagTooLarge", "\"userTag\": 7", "\"userTag\": 3000000000", "bodies[2].userTag", "expected a 32-bit integer");
    }

    [TestCaseSource(nameof(MalformedCases))]
    public void Parse_Throws_WhenFieldIsMalformed(string find, string replace, string path, string expected)
    {
        Assert.That(Valid.Contains(find, System.StringComparison.Ordinal), Is.True, "the case must change the base document");
        string json = Valid.Replace(find, replace);
        if (path == "bodies[1].velocity")
        {
            json = json.Replace("\"velocity\": [1, 0, 0]", "\"velocity\": [1, 0, 2]");
        }

        var ex = Assert.Throws<SceneFormatException>(() => SceneReader.Parse(json, FileName))!;

        Assert.That(ex.Message, Does.StartWith($"{FileName}: {path}: "));
        Assert.That(ex.JsonPath, Is.EqualTo(path));
        Assert.That(ex.Problem, Does.Contain(expected));
    }

    [Test]
    public void Parse_AcceptsBaseDocument_WhenNothingIsChanged()
    {
        SceneDef scene = SceneReader.Parse(Valid, FileName);

        Assert.That(scene.Bodies, Has.Count.EqualTo(3));
        Assert.That(scene.Colliders, Has.Count.EqualTo(2));
        Assert.That(scene.Bodies[1].Shape.Kind, Is.EqualTo(ShapeKind.Cylinder));
        Assert.That(scene.Bodies[1].Style, Is.EqualTo(CartoonStyle.Default), "style defaults to figure1");
        Assert.That(scene.Bodies[2].UserTag, Is.EqualTo(7));
        Assert.That(scene.Colliders[1].IsKinematic, Is.True);
    }

    [Test]
    public void Parse_Throws_WhenJsonIsInvalid()
    {
        string json = Valid.Replace("\"restitution\": 0.5", "\"restitution\": NaN");

        var ex = Assert.Throws<SceneFormatException>(() => SceneReader.Parse(json, FileName))!;

        Assert.That(ex.Message, Does.StartWith($"{FileName}: line 10, column "));
        Assert.That(ex.Problem, Does.StartWith("invalid JSON"));
    }

    [Test]
    public void Parse_Throws_WhenRootIsNotAnObject()
    {
        var ex = Assert.Throws<SceneFormatException>(() => SceneReader.Parse("[1, 2]", FileName))!;

        Assert.That(ex.Message, Is.EqualTo($"{FileName}: $: expected an object, got an array"));
    }

    [Test]
    public void Parse_AppliesPresetAndOverrides_WhenStyleObjectNamesPreset()
    {
        string json = Valid.Replace("\"style\": \"figure1\"", "\"style\": { \"preset\": \"soft\", \"restitution\": 0.9 }");

        SceneDef scene = SceneReader.Parse(json, FileName);

        Assert.That(scene.Bodies[0].Style, Is.EqualTo(CartoonStyle.Soft.WithRestitution(0.9f)));
    }

    [Test]
    public void Parse_SkipsComments_WhenFileHasThem()
    {
        string json = Valid.Replace("\"name\": \"base\",", "// a hand-written note\n  \"name\": \"base\",");

        Assert.That(SceneReader.Parse(json, FileName).Name, Is.EqualTo("base"));
    }

    [Test]
    public void Load_NamesFile_WhenFileIsMalformed()
    {
        string path = System.IO.Path.Combine(System.IO.Path.GetTempPath(), $"cartoonsim-{System.Guid.NewGuid():N}.json");
        System.IO.File.WriteAllText(path, Valid.Replace("\"radius\": 0.5", "\"radius\": false"));
        try
        {
            var ex = Assert.Throws<SceneFormatException>(() => SceneReader.Load(path))!;

            Assert.That(ex.FileName, Is.EqualTo(System.IO.Path.GetFileName(path)));
            Assert.That(ex.Message, Does.Contain("bodies[0].shape.radius: expected a number, got false"));
        }
        finally
        {
            System.IO.File.Delete(path);
        }
    }
}
