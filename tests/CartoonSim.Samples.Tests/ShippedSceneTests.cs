using System;
using System.Collections.Generic;
using System.IO;
using CartoonSim.Demo;
using CartoonSim.Scenes;
using NUnit.Framework;

namespace CartoonSim.Samples.Tests;

/// <summary>The scene files shipped in samples/scenes are exactly what the demo's export command writes.</summary>
[TestFixture]
public sealed class ShippedSceneTests
{
    private static IEnumerable<TestCaseData> ShippedFiles()
    {
        foreach (var (fileName, build) in ShippedScenes.All)
        {
            yield return new TestCaseData(fileName, build).SetArgDisplayNames(fileName);
        }
    }

    private static string ScenesDirectory() =>
        RepoPaths.FindScenesDirectory(TestContext.CurrentContext.TestDirectory) ?? throw new DirectoryNotFoundException("samples/scenes not found above the test directory");

    [TestCaseSource(nameof(ShippedFiles))]
    public void ShippedFile_EqualsWriterOutput_WhenBuiltFromLibrary(string fileName, Func<SceneDef> build)
    {
        string path = Path.Combine(ScenesDirectory(), fileName);

        string text = File.ReadAllText(path);

        Assert.That(text, Is.EqualTo(SceneWriter.Write(build())), $"{fileName} drifted from SceneLibrary: run 'CartoonSim.Demo export --out samples/scenes'");
        Assert.That(SceneReader.Load(path), Is.EqualTo(build()));
    }

    [Test]
    public void ShippedScenes_CoverEveryJsonFile_WhenListingTheFolder()
    {
        var shipped = new List<string>();
        foreach (var (fileName, _) in ShippedScenes.All)
        {
            shipped.Add(fileName);
        }

        string[] files = Array.ConvertAll(Directory.GetFiles(ScenesDirectory(), "*.json"), f => Path.GetFileName(f)!);

        Assert.That(files, Is.EquivalentTo(shipped));
    }

    [Test]
    public void ShippedBreakoutField_HasHundredsOfBlocks_WhenLoaded()
    {
        SceneDef scene = SceneReader.Load(Path.Combine(ScenesDirectory(), "breakout-field.json"));

        Assert.That(scene.Colliders, Has.Count.GreaterThanOrEqualTo(200));
        Assert.That(scene.Deformation, Is.EqualTo(DeformationMode.Planar));
    }
}
