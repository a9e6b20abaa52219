using CartoonSim.Scenes;
using System;
using System.Collections.Generic;
using System.Numerics;

namespace CartoonSim.Benchmarks.Scenes;

/// <summary>
/// The benchmark scenes: the shared <see cref="SceneLibrary"/> builders (the ones the tests and samples use), with the
/// settings a steady benchmark needs: rest speed 0 so nothing ever settles, a closed Breakout field so no ball is lost,
/// slow squashes for the collision-heavy floor drop, and boxes that grow with the ball count so the density holds.
/// Every builder is deterministic from its seed. Only <see cref="BodyBodyBox"/> collides bodies with each other (its
/// scene switches <see cref="SceneDef.BodyContacts"/> on); the other scenes keep body contacts off and give every body
/// <see cref="WallsOnly"/> as well, so they time what they always timed (their baselines, Jitter2's
/// ball-in-box without ball-ball contacts and the free-flight floor kernels, have no body-body contacts either).
/// </summary>
public static class BenchScenes
{
    /// <summary>Half the inner side of the closed box at 1,000 balls (m): the walls are the planes x, y, z = +-10.</summary>
    public const float BoxHalfSize = SceneLibrary.BoxHalfSize;

    /// <summary>Radius (m) of every ball of the box scenes (the one <see cref="SceneLibrary.BallInBox"/> uses).</summary>
    public const float BallRadius = 0.5f;

    /// <summary>Share of the box volume the balls fill in the body-body box scene.</summary>
    public const double BodyBodyVolumeFraction = 0.06;

    /// <summary>
    /// The filter of the bodies of every scene but <see cref="BodyBodyBox"/>: a shared negative group, so no two of them
    /// ever collide, while they still collide with every collider (which keep the default filter).
    /// </summary>
    public static CollisionFilter WallsOnly => new(1u, uint.MaxValue, group: -1);

    /// <summary>The style every bouncing scene uses: Figure 1 with restitution 1 and rest speed 0.</summary>
    public static CartoonStyle Elastic => CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f);

    /// <summary><paramref name="count"/> balls in free flight with no collider at all.</summary>
    public static SceneDef FreeFlight(int count, int seed) => Apart(SceneLibrary.FreeFlight(count, seed));

    /// <summary>
    /// Half size (m) of the box that holds <paramref name="count"/> balls at the density of 1,000 balls in the
    /// 20 m box: <see cref="BoxHalfSize"/> * cbrt(count / 1000).
    /// </summary>
    public static float FairBoxHalfSize(int count) => (float)(BoxHalfSize * Math.Cbrt(count / 1000.0));

    /// <summary>
    /// <paramref name="count"/> balls thrown in the closed box of six half-spaces, bouncing forever; the box is the
    /// 20 m one unless <paramref name="halfSize"/> is given.
    /// </summary>
    public static SceneDef BallInBox(int count, int seed, float restitution, float halfSize = BoxHalfSize) =>
        Apart(SceneLibrary.BallInBox(count, seed, style: Elastic.WithRestitution(restitution), halfSize: halfSize));

    /// <summary>
    /// Half size (m) of the box in which <paramref name="count"/> balls of radius <see cref="BallRadius"/> fill
    /// <see cref="BodyBodyVolumeFraction"/> of the volume.
    /// </summary>
    public static float BodyBodyBoxHalfSize(int count)
    {
        double ballVolume = 4.0 / 3.0 * Math.PI * BallRadius * BallRadius * BallRadius;
        return (float)(0.5 * Math.Cbrt(count * ballVolume / BodyBodyVolumeFraction));
    }

    /// <summary>
    /// <paramref name="count"/> balls (radius <see cref="BallRadius"/>, <see cref="Elastic"/> style) in a closed box
    /// sized so they fill <see cref="BodyBodyVolumeFraction"/> of it, for scenes where balls collide with each other.
    /// Unlike <see cref="SceneLibrary.BallInBox"/> no two balls start overlapping: the box is cut into a lattice of
    /// cells (at least one per ball), each ball takes a distinct cell (a seeded shuffle) and sits at a random offset
    /// inside it that keeps it clear of its neighbours and the walls. Velocities are random, up to 5 m/s per axis. Body
    /// contacts are on (<see cref="SceneDef.BodyContacts"/>).
    /// </summary>
    public static SceneDef BodyBodyBox(int count, int seed)
    {
        ArgumentOutOfRangeException.ThrowIfNegative(count);
        float half = BodyBodyBoxHalfSize(Math.Max(count, 1));
        int perAxis = Math.Max(1, (int)Math.Ceiling(Math.Cbrt(count) - 1e-9));
        while ((long)perAxis * perAxis * perAxis < count)
        {
            perAxis++;
        }

        float pitch = 2f * half / perAxis;
        if (pitch <= 2f * BallRadius)
        {
            throw new ArgumentOutOfRangeException(nameof(count), count, "The lattice cells are too small for the balls.");
        }

        var random = new Random(seed);
        int cells = perAxis * perAxis * perAxis;
        var order = new int[cells];
        for (int c = 0; c < cells; c++)
        {
            order[c] = c;
        }

        random.Shuffle(order);
        // 1 cm of clearance from the cell faces: neighbours start at least 2 cm apart, and 1 cm from the walls.
        float jitter = 0.5f * pitch - BallRadius - 0.01f;
        var bodies = new SceneBody[count];
        for (int i = 0; i < count; i++)
        {
            int cell = order[i];
            var center = new Vector3(
                -half + pitch * (cell % perAxis + 0.5f),
                -half + pitch * (cell / perAxis % perAxis + 0.5f),
                -half + pitch * (cell / (perAxis * perAxis) + 0.5f));
            Vector3 offset = jitter * RandomUnitCube(random);
            Vector3 velocity = 5f * RandomUnitCube(random);
            bodies[i] = new SceneBody(SceneShape.Sphere(BallRadius), center + offset, velocity, Elastic, i);
        }

        return new SceneDef("body-body-box", SceneLibrary.EarthGravity, DeformationMode.Volume, bodies, BoxWalls(half), bodyContacts: true);
    }

    /// <summary>
    /// <paramref name="count"/> bodies dropped together on a floor with restitution 1, rest speed 0 and a slow squash
    /// (k_sq 0.05), so each collision lasts seconds and most bodies are colliding at any time.
    /// </summary>
    public static SceneDef FloorDrop(int count, int seed) =>
        Apart(SceneLibrary.FloorDrop(count, seed, Elastic.WithRates(CartoonStyle.Figure1.StretchRate, 0.05f)));

    /// <summary>
    /// <see cref="FloorDrop"/> in a pen: four walls 3 m outside the drop's grid, which no squash comes near, so each
    /// collision has other colliders to be proved out of its reach (the floor drop alone has none).
    /// </summary>
    public static SceneDef FloorPen(int count, int seed)
    {
        SceneDef drop = FloorDrop(count, seed);
        float half = (0.75f * ((int)Math.Ceiling(Math.Sqrt(count)) - 1)) + 3f;
        var colliders = new List<SceneCollider>(drop.Colliders);
        foreach (Vector3 axis in (ReadOnlySpan<Vector3>)[Vector3.UnitX, Vector3.UnitZ])
        {
            colliders.Add(SceneCollider.HalfSpace(axis, -half * axis, userTag: SceneLibrary.WallTag));
            colliders.Add(SceneCollider.HalfSpace(-axis, half * axis, userTag: SceneLibrary.WallTag));
        }

        return new SceneDef("floor-pen", drop.Gravity, drop.Deformation, drop.Bodies, colliders, drop.BodyContacts);
    }

    /// <summary>The Breakout field, closed at the bottom so the balls never leave (blocks are never removed).</summary>
    public static SceneDef BreakoutField(int balls, int blocks, int seed) =>
        Apart(SceneLibrary.BreakoutField(balls, blocks, seed, closed: true, style: Elastic));

    /// <summary>
    /// Half size of the axis-aligned cube a box scene's half-spaces enclose: the largest distance of a wall plane
    /// from the origin (every box scene is centred on it).
    /// </summary>
    /// <exception cref="ArgumentException">The scene has no half-space.</exception>
    public static float BoxHalfSizeOf(SceneDef scene)
    {
        ArgumentNullException.ThrowIfNull(scene);
        float half = 0f;
        foreach (SceneCollider collider in scene.Colliders)
        {
            if (collider.Kind == CartoonSim.Colliders.ColliderKind.HalfSpace)
            {
                half = MathF.Max(half, MathF.Abs(Vector3.Dot(Vector3.Normalize(collider.Normal), collider.Position)));
            }
        }

        return half > 0f ? half : throw new ArgumentException("The scene has no half-space wall.", nameof(scene));
    }

    /// <summary><paramref name="scene"/> with every body's filter set to <see cref="WallsOnly"/>.</summary>
    public static SceneDef Apart(SceneDef scene)
    {
        ArgumentNullException.ThrowIfNull(scene);
        var bodies = new SceneBody[scene.Bodies.Count];
        for (int i = 0; i < bodies.Length; i++)
        {
            SceneBody b = scene.Bodies[i];
            bodies[i] = new SceneBody(b.Shape, b.Position, b.Velocity, b.Orientation, b.Style, b.UserTag) { Filter = WallsOnly, Mass = b.Mass, Density = b.Density };
        }

        return new SceneDef(scene.Name, scene.Gravity, scene.Deformation, bodies, scene.Colliders, scene.BodyContacts);
    }

    private static List<SceneCollider> BoxWalls(float half)
    {
        var walls = new List<SceneCollider>(6);
        foreach (Vector3 axis in (ReadOnlySpan<Vector3>)[Vector3.UnitX, Vector3.UnitY, Vector3.UnitZ])
        {
            walls.Add(SceneCollider.HalfSpace(axis, -half * axis, userTag: SceneLibrary.WallTag));
            walls.Add(SceneCollider.HalfSpace(-axis, half * axis, userTag: SceneLibrary.WallTag));
        }

        return walls;
    }

    private static Vector3 RandomUnitCube(Random random) =>
        new(2f * random.NextSingle() - 1f, 2f * random.NextSingle() - 1f, 2f * random.NextSingle() - 1f);
}
