using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;

namespace CartoonSim.Benchmarks.Scenes;

/// <summary>
/// A benchmark scene as plain defs: world settings, bodies and colliders. Shaped like the shared
/// <c>CartoonSim.Scenes.SceneDef</c> (build once, <see cref="CreateWorld"/> as often as needed) so the builders below
/// can be swapped for <c>SceneLibrary</c> calls once it lands.
/// </summary>
public sealed class BenchScene
{
    public BenchScene(string name, WorldDef world, BodyDef[] bodies, ColliderDef[] colliders)
    {
        Name = name;
        World = world;
        Bodies = bodies;
        Colliders = colliders;
    }

    public string Name { get; }

    public WorldDef World { get; }

    public IReadOnlyList<BodyDef> Bodies { get; }

    public IReadOnlyList<ColliderDef> Colliders { get; }

    /// <summary>A new world holding every body and collider, with capacities sized so stepping never grows an array.</summary>
    public CartoonWorld CreateWorld()
    {
        WorldDef def = World;
        def.BodyCapacity = Math.Max(1, Bodies.Count);
        def.ColliderCapacity = Math.Max(1, Colliders.Count);
        def.EventCapacity = Math.Max(256, 4 * Bodies.Count);
        var world = new CartoonWorld(def);
        for (int i = 0; i < Colliders.Count; i++)
        {
            ColliderDef c = Colliders[i];
            world.AddCollider(c);
        }

        for (int i = 0; i < Bodies.Count; i++)
        {
            BodyDef b = Bodies[i];
            world.CreateBody(b);
        }

        return world;
    }
}

/// <summary>
/// The benchmark scenes, deterministic for a seed. Signatures follow the planned <c>SceneLibrary</c>
/// (<c>FreeFlight(count, seed)</c>, <c>BallInBox(count, seed, restitution)</c>, <c>FloorDrop(count, seed)</c>,
/// <c>BreakoutField(balls, blocks, seed)</c>); the constants are public so the Jitter2 mirror builds the same scene.
/// </summary>
public static class BenchScenes
{
    /// <summary>Half the inner side of the closed box (m): the walls are the planes x, y, z = +-10.</summary>
    public const float BoxHalfSize = 10f;

    /// <summary>Sphere radius in the box scene (m).</summary>
    public const float BoxBallRadius = 0.2f;

    /// <summary>Throw speeds in the box scene (m/s), uniform in [min, max].</summary>
    public const float BoxMinSpeed = 3f;

    /// <inheritdoc cref="BoxMinSpeed"/>
    public const float BoxMaxSpeed = 8f;

    /// <summary>Breakout block size (m), laid out on a grid with <see cref="BlockGap"/> between blocks.</summary>
    public static readonly Vector3 BlockHalfExtents = new(0.5f, 0.25f, 0.5f);

    /// <summary>Gap between breakout blocks (m).</summary>
    public const float BlockGap = 0.1f;

    /// <summary>Breakout ball radius (m) and speed (m/s).</summary>
    public const float BreakoutBallRadius = 0.15f;

    /// <inheritdoc cref="BreakoutBallRadius"/>
    public const float BreakoutBallSpeed = 8f;

    /// <summary>The style every bouncing scene uses: Figure 1 with restitution 1 and rest speed 0, so nothing ever settles.</summary>
    public static CartoonStyle Elastic => CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f);

    /// <summary><paramref name="count"/> spheres in free flight under gravity with no collider at all.</summary>
    public static BenchScene FreeFlight(int count, int seed)
    {
        var rng = new Random(seed);
        var bodies = new BodyDef[count];
        for (int i = 0; i < count; i++)
        {
            bodies[i] = new BodyDef
            {
                Shape = ShapeDef.Sphere(0.25f),
                Position = RandomInCube(rng, 50f),
                Velocity = RandomDirection(rng) * Uniform(rng, 1f, 10f),
                Style = CartoonStyle.Figure1,
            };
        }

        return new BenchScene($"FreeFlight({count})", new WorldDef(), bodies, Array.Empty<ColliderDef>());
    }

    /// <summary>
    /// <paramref name="count"/> spheres thrown in random directions inside a closed box of six half-spaces, under
    /// gravity. With restitution 1 and rest speed 0 the workload is steady: every body keeps bouncing forever.
    /// Bodies never touch each other (the world has no body-body contact).
    /// </summary>
    public static BenchScene BallInBox(int count, int seed, float restitution)
    {
        var rng = new Random(seed);
        CartoonStyle style = Elastic.WithRestitution(restitution);
        float inner = BoxHalfSize - 2.5f * BoxBallRadius;
        var bodies = new BodyDef[count];
        for (int i = 0; i < count; i++)
        {
            bodies[i] = new BodyDef
            {
                Shape = ShapeDef.Sphere(BoxBallRadius),
                Position = RandomInCube(rng, inner),
                Velocity = RandomDirection(rng) * Uniform(rng, BoxMinSpeed, BoxMaxSpeed),
                Style = style,
            };
        }

        var colliders = new ColliderDef[6];
        for (int axis = 0; axis < 3; axis++)
        {
            Vector3 n = Axis(axis);
            // Outward normals point into the box: each wall is the solid outside one face.
            colliders[2 * axis] = ColliderDef.HalfSpace(n, -BoxHalfSize * n);
            colliders[(2 * axis) + 1] = ColliderDef.HalfSpace(-n, BoxHalfSize * n);
        }

        return new BenchScene($"BallInBox({count})", new WorldDef(), bodies, colliders);
    }

    /// <summary>
    /// <paramref name="count"/> unit spheres dropped together onto a floor from random heights (0.2 .. 2.2 m of fall),
    /// with restitution 1, rest speed 0 and a slow squash rate (k_sq 0.05), so each collision lasts seconds and most
    /// bodies are in <see cref="BodyMode.Collision"/> at any time once the drop has happened.
    /// </summary>
    public static BenchScene FloorDrop(int count, int seed)
    {
        var rng = new Random(seed);
        CartoonStyle style = Elastic.WithRates(CartoonStyle.Figure1.StretchRate, 0.05f);
        float side = MathF.Max(4f, MathF.Sqrt(count) * 1.5f);
        var bodies = new BodyDef[count];
        for (int i = 0; i < count; i++)
        {
            bodies[i] = new BodyDef
            {
                Shape = ShapeDef.Sphere(0.5f),
                Position = new Vector3(Uniform(rng, -side, side), 0.5f + Uniform(rng, 0.2f, 2.2f), Uniform(rng, -side, side)),
                Style = style,
            };
        }

        return new BenchScene($"FloorDrop({count})", new WorldDef(), bodies, new[] { ColliderDef.Floor() });
    }

    /// <summary>
    /// A 2D (planar) breakout field without gravity: <paramref name="blocks"/> static box blocks on a grid in the top
    /// half, four half-space walls around it, and <paramref name="balls"/> balls launched upward from the bottom half.
    /// Blocks are never removed (the benchmark keeps a steady workload).
    /// </summary>
    public static BenchScene BreakoutField(int balls, int blocks, int seed)
    {
        var rng = new Random(seed);
        int columns = Math.Max(1, (int)MathF.Ceiling(MathF.Sqrt(2f * blocks)));
        int rows = (blocks + columns - 1) / columns;
        float pitchX = (2f * BlockHalfExtents.X) + BlockGap;
        float pitchY = (2f * BlockHalfExtents.Y) + BlockGap;
        float halfWidth = 0.5f * columns * pitchX;
        float blockTop = rows * pitchY;
        float playHeight = MathF.Max(4f, blockTop);

        var colliders = new List<ColliderDef>(blocks + 4)
        {
            ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -playHeight, 0f)),
            ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, blockTop + 1f, 0f)),
            ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-halfWidth - 0.5f, 0f, 0f)),
            ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(halfWidth + 0.5f, 0f, 0f)),
        };
        for (int k = 0; k < blocks; k++)
        {
            int row = k / columns;
            int column = k % columns;
            var center = new Vector3(-halfWidth + ((column + 0.5f) * pitchX), (row + 0.5f) * pitchY, 0f);
            colliders.Add(ColliderDef.Box(center, BlockHalfExtents));
        }

        var bodies = new BodyDef[balls];
        for (int i = 0; i < balls; i++)
        {
            float angle = Uniform(rng, 0.25f * MathF.PI, 0.75f * MathF.PI);
            bodies[i] = new BodyDef
            {
                Shape = ShapeDef.Sphere(BreakoutBallRadius),
                Position = new Vector3(Uniform(rng, -0.8f * halfWidth, 0.8f * halfWidth), Uniform(rng, -0.9f * playHeight, -0.5f), 0f),
                Velocity = new Vector3(MathF.Cos(angle), MathF.Sin(angle), 0f) * BreakoutBallSpeed,
                Style = Elastic,
            };
        }

        var world = new WorldDef { Gravity = Vector3.Zero, Deformation = DeformationMode.Planar };
        return new BenchScene($"BreakoutField({balls}, {blocks})", world, bodies, colliders.ToArray());
    }

    private static Vector3 Axis(int axis) => axis switch
    {
        0 => Vector3.UnitX,
        1 => Vector3.UnitY,
        _ => Vector3.UnitZ,
    };

    private static float Uniform(Random rng, float min, float max) => min + ((max - min) * (float)rng.NextDouble());

    private static Vector3 RandomInCube(Random rng, float halfSize) =>
        new(Uniform(rng, -halfSize, halfSize), Uniform(rng, -halfSize, halfSize), Uniform(rng, -halfSize, halfSize));

    private static Vector3 RandomDirection(Random rng)
    {
        while (true)
        {
            var v = new Vector3(Uniform(rng, -1f, 1f), Uniform(rng, -1f, 1f), Uniform(rng, -1f, 1f));
            float len2 = v.LengthSquared();
            if (len2 > 1e-4f && len2 <= 1f)
            {
                return v / MathF.Sqrt(len2);
            }
        }
    }
}
