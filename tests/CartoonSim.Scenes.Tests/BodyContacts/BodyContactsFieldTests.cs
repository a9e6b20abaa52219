using System.Numerics;
using CartoonSim.Scenes;
using NUnit.Framework;

namespace CartoonSim.Scenes.Tests.BodyContacts;

/// <summary>The scene's <c>bodyContacts</c> field (<see cref="SceneDef.BodyContacts"/>, the world's <see cref="WorldDef.BodyContacts"/>).</summary>
[TestFixture]
public sealed class BodyContactsFieldTests
{
    private const string Base = """
        {
          "name": "pair",
          "gravity": [0, 0, 0],
          "bodies": [
            { "shape": { "kind": "sphere", "radius": 0.5 }, "position": [-2, 0, 0], "velocity": [4, 0, 0] },
            { "shape": { "kind": "sphere", "radius": 0.5 }, "position": [2, 0, 0], "velocity": [-4, 0, 0] }
          ]
        }
        """;

    private static string WithField(string value) => Base.Replace("\"name\": \"pair\",", $"\"name\": \"pair\", \"bodyContacts\": {value},");

    [Test]
    public void Parse_LeavesBodyContactsOff_WhenTheFieldIsMissing()
    {
        SceneDef scene = SceneReader.Parse(Base, "pair.json");

        Assert.That(scene.BodyContacts, Is.False);
        Assert.That(scene.CreateWorld().World.BodyContacts, Is.False);
    }

    [TestCase("true", true)]
    [TestCase("false", false)]
    public void Parse_SetsTheWorldsBodyContacts_WhenTheFieldIsGiven(string value, bool expected)
    {
        SceneDef scene = SceneReader.Parse(WithField(value), "pair.json");

        Assert.That(scene.BodyContacts, Is.EqualTo(expected));
        Assert.That(scene.CreateWorld().World.BodyContacts, Is.EqualTo(expected));
        Assert.That(scene.CreateWorld(workerCount: 2).World.BodyContacts, Is.EqualTo(expected));
    }

    [TestCase("\"yes\"", "the string \"yes\"")]
    [TestCase("1", "the number 1")]
    [TestCase("null", "null")]
    public void Parse_Throws_WhenBodyContactsIsNotABoolean(string value, string got)
    {
        var ex = Assert.Throws<SceneFormatException>(() => SceneReader.Parse(WithField(value), "pair.json"))!;

        Assert.That(ex.JsonPath, Is.EqualTo("bodyContacts"));
        Assert.That(ex.Message, Is.EqualTo($"pair.json: bodyContacts: expected true or false, got {got}"));
    }

    [Test]
    public void Parse_Throws_WhenBodyContactsIsGivenTwice()
    {
        string json = WithField("true").Replace("\"bodyContacts\": true,", "\"bodyContacts\": true, \"bodyContacts\": false,");

        var ex = Assert.Throws<SceneFormatException>(() => SceneReader.Parse(json, "pair.json"))!;

        Assert.That(ex.JsonPath, Is.EqualTo("bodyContacts"));
        Assert.That(ex.Problem, Does.Contain("duplicate property"));
    }

    [Test]
    public void Write_WritesBodyContacts_OnlyWhenOn()
    {
        SceneDef off = SceneReader.Parse(Base, "pair.json");
        SceneDef on = off.WithBodyContacts(true);

        string onJson = SceneWriter.Write(on);

        Assert.That(SceneWriter.Write(off), Does.Not.Contain("bodyContacts"));
        Assert.That(onJson, Does.Contain("\n  \"bodyContacts\": true,\n"));
        Assert.That(SceneReader.Parse(onJson, "on.json"), Is.EqualTo(on));
        Assert.That(SceneReader.Parse(onJson, "on.json").BodyContacts, Is.True);
    }

    [Test]
    public void Equals_IsFalse_WhenOnlyBodyContactsDiffers()
    {
        SceneDef off = SceneReader.Parse(Base, "pair.json");
        SceneDef on = off.WithBodyContacts(true);

        Assert.That(on, Is.Not.EqualTo(off));
        Assert.That(on.WithBodyContacts(false), Is.EqualTo(off));
        Assert.That(off.WithBodyContacts(false), Is.SameAs(off));
        Assert.That(on.Bodies, Is.EqualTo(off.Bodies));
        Assert.That(on.Name, Is.EqualTo("pair"));
    }

    [Test]
    public void CreateWorld_BouncesTheBallsOffEachOther_OnlyWhenBodyContactsAreOn()
    {
        // Head on at 4 m/s each, 3 m between their surfaces: they meet at x = 0 after 0.375 s; 1 s later, with
        // contacts on they have swapped velocities (equal masses, r = 0.5 of Figure 1 halves the speed: 2 m/s back),
        // with contacts off they have passed through each other and keep 4 m/s.
        SceneDef off = SceneReader.Parse(Base, "pair.json");
        SceneInstance a = off.WithBodyContacts(true).CreateWorld(), b = off.CreateWorld();
        for (int i = 0; i < 60; i++)
        {
            a.Step(1f / 60f);
            b.Step(1f / 60f);
        }

        Assert.That(b.World.GetMotion(b.Bodies[0]).Velocity.X, Is.EqualTo(4f));
        Assert.That(b.World.GetPose(b.Bodies[0]).Center.X, Is.GreaterThan(1.9f), "passed through");
        Assert.That(a.World.GetMotion(a.Bodies[0]).Velocity.X, Is.LessThan(0f), "bounced back");
        Assert.That(a.World.GetPose(a.Bodies[0]).Center.X, Is.LessThan(-0.5f));
        Assert.That(a.World.GetPose(a.Bodies[1]).Center.X, Is.GreaterThan(0.5f));
    }

    [Test]
    public void ShippedBodyBodyScenes_SwitchBodyContactsOn_AndTheOthersLeaveThemOff()
    {
        Assert.That(SceneLibrary.BallPit(10, seed: 1).BodyContacts, Is.True);
        Assert.That(SceneLibrary.Billiards().BodyContacts, Is.True);
        Assert.That(SceneLibrary.Figure1().BodyContacts, Is.False);
        Assert.That(SceneLibrary.BallInBox(10, 1, 0.8f).BodyContacts, Is.False);
        Assert.That(SceneLibrary.BreakoutField(3, 10, 1).BodyContacts, Is.False);
    }
}
