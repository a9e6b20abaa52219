using System;
using System.Numerics;
using CartoonSim.Scenes;

namespace CartoonSim.Demo;

/// <summary>
/// The playground (samples/scenes/playground.json): an open-topped 12 m box (floor and four walls, half-spaces)
/// with a static block and a hull wedge inside, and one body of each shape: sphere, box, cylinder and hull.
/// The interactive demo throws more bodies in with the mouse.
/// </summary>
public static class PlaygroundScene
{
    /// <summary>Half the box's inner width (m).</summary>
    public const float HalfWidth = 6f;

    private static readonly Vector3[] s_gem =
    [
        new(0.5f, 0, 0), new(-0.5f, 0, 0), new(0, 0.35f, 0), new(0, -0.35f, 0), new(0, 0, 0.35f), new(0, 0, -0.35f),
        new(0.15f, 0.25f, 0.25f), new(-0.15f, -0.25f, -0.25f),
    ];

    /// <summary>Points of the gem-shaped hull body (a squashed octahedron, 0.5 m along local X).</summary>
    public static ReadOnlySpan<Vector3> GemPoints => s_gem;

    /// <summary>The shapes thrown in turn, as the scene file writes them.</summary>
    public static SceneShape ShapeForThrow(int i) => (i % 4) switch
    {
        0 => SceneShape.Sphere(0.45f),
        1 => SceneShape.Box(new Vector3(0.45f, 0.35f, 0.35f)),
        2 => SceneShape.Cylinder(0.3f, 0.45f),
        _ => SceneShape.Hull(GemPoints),
    };

    /// <summary>Builds the scene.</summary>
    public static SceneDef Build()
    {
        const float h = HalfWidth;
        var colliders = new[]
        {
            SceneCollider.HalfSpace(Vector3.UnitY, Vector3.Zero),
            SceneCollider.HalfSpace(Vector3.UnitX, new Vector3(-h, 0, 0), userTag: SceneLibrary.WallTag),
            SceneCollider.HalfSpace(-Vector3.UnitX, new Vector3(h, 0, 0), userTag: SceneLibrary.WallTag),
            SceneCollider.HalfSpace(Vector3.UnitZ, new Vector3(0, 0, -h), userTag: SceneLibrary.WallTag),
            SceneCollider.HalfSpace(-Vector3.UnitZ, new Vector3(0, 0, h), userTag: SceneLibrary.WallTag),
            SceneCollider.Box(new Vector3(2.5f, 0.75f, -2f), new Vector3(1.2f, 0.75f, 1.2f)),
            SceneCollider.Hull(
                [new(-1.5f, 0, -1.5f), new(1.5f, 0, -1.5f), new(-1.5f, 0, 1.5f), new(1.5f, 0, 1.5f), new(-1.5f, 1.2f, -1.5f), new(-1.5f, 1.2f, 1.5f)],
                new Vector3(-2.5f, 0, 2f),
                Quaternion.Identity),
        };
        var bodies = new[]
        {
            new SceneBody(ShapeForThrow(0), new Vector3(-2, 6, -2), new Vector3(3, 0, 1), CartoonStyle.Figure1),
            new SceneBody(ShapeForThrow(1), new Vector3(0, 8, 0), new Vector3(-2, 2, 2), CartoonStyle.Soft),
            new SceneBody(ShapeForThrow(2), new Vector3(2, 7, 2), new Vector3(-1, 0, -3), CartoonStyle.Stiff),
            new SceneBody(ShapeForThrow(3), new Vector3(-3, 9, 3), new Vector3(2, -1, -2), CartoonStyle.LightAndRigid),
        };
        return new SceneDef("playground", SceneLibrary.EarthGravity, DeformationMode.Volume, bodies, colliders);
    }
}
