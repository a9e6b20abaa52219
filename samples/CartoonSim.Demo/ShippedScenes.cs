using System;
using System.Collections.Generic;
using CartoonSim.Scenes;

namespace CartoonSim.Demo;

/// <summary>The scene files in samples/scenes and the builders that generate them (SceneLibrary, or the demo's playground) (the export command and a test keep them in sync).</summary>
public static class ShippedScenes
{
    /// <summary>File name and builder of every shipped scene.</summary>
    public static IReadOnlyList<(string FileName, Func<SceneDef> Build)> All { get; } =
    [
        ("figure1.json", SceneLibrary.Figure1),
        ("figure2.json", SceneLibrary.Figure2),
        ("figure3.json", SceneLibrary.Figure3),
        ("figure5.json", SceneLibrary.Figure5),
        ("figure7.json", SceneLibrary.Figure7),
        ("ball-in-box.json", () => SceneLibrary.BallInBox(1, seed: 7, restitution: 0.8f)),
        ("breakout-field.json", () => SceneLibrary.BreakoutField(balls: 4, blocks: 300, seed: 1)),
        ("playground.json", PlaygroundScene.Build),
        ("sweeping-paddle.json", SceneLibrary.SweepingPaddle),
        ("windmill.json", SceneLibrary.Windmill),
        ("ball-pit.json", () => SceneLibrary.BallPit(SceneLibrary.BallPitCount, seed: 1)),
        ("billiards.json", SceneLibrary.Billiards),
    ];
}
