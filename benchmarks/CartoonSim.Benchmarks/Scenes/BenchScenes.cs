using CartoonSim.Scenes;

namespace CartoonSim.Benchmarks.Scenes;

/// <summary>
/// The benchmark scenes: the shared <see cref="SceneLibrary"/> builders (the ones the tests and samples use), with the
/// settings a steady benchmark needs: rest speed 0 so nothing ever settles, a closed Breakout field so no ball is lost,
/// and slow squashes for the collision-heavy floor drop.
/// </summary>
public static class BenchScenes
{
    /// <summary>Half the inner side of the closed box (m): the walls are the planes x, y, z = +-10.</summary>
    public const float BoxHalfSize = SceneLibrary.BoxHalfSize;

    /// <summary>The style every bouncing scene uses: Figure 1 with restitution 1 and rest speed 0.</summary>
    public static CartoonStyle Elastic => CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f);

    /// <summary><paramref name="count"/> balls in free flight with no collider at all.</summary>
    public static SceneDef FreeFlight(int count, int seed) => SceneLibrary.FreeFlight(count, seed);

    /// <summary><paramref name="count"/> balls thrown in the closed box of six half-spaces, bouncing forever.</summary>
    public static SceneDef BallInBox(int count, int seed, float restitution) =>
        SceneLibrary.BallInBox(count, seed, style: Elastic.WithRestitution(restitution));

    /// <summary>
    /// <paramref name="count"/> bodies dropped together on a floor with restitution 1, rest speed 0 and a slow squash
    /// (k_sq 0.05), so each collision lasts seconds and most bodies are colliding at any time.
    /// </summary>
    public static SceneDef FloorDrop(int count, int seed) =>
        SceneLibrary.FloorDrop(count, seed, Elastic.WithRates(CartoonStyle.Figure1.StretchRate, 0.05f));

    /// <summary>The Breakout field, closed at the bottom so the balls never leave (blocks are never removed).</summary>
    public static SceneDef BreakoutField(int balls, int blocks, int seed) =>
        SceneLibrary.BreakoutField(balls, blocks, seed, closed: true, style: Elastic);
}
