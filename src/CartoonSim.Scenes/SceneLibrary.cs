using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Shapes;

namespace CartoonSim.Scenes;

/// <summary>
/// Scene builders shared by tests, samples and benchmarks: the paper's figures and a few stress scenes. Every
/// builder is deterministic (random ones take a seed) and returns a validated <see cref="SceneDef"/>.
/// </summary>
public static class SceneLibrary
{
    /// <summary>Earth gravity along -Y (m/s^2), used by every builder except the zero-gravity Breakout field.</summary>
    public static readonly Vector3 EarthGravity = new(0f, -9.81f, 0f);

    /// <summary>Height (m) of the lowest point of the figure-drop bodies above the floor.</summary>
    public const float DropHeight = 10f;

    /// <summary>User tag of the Breakout field's walls.</summary>
    public const int WallTag = 1;

    /// <summary>User tag of the Breakout field's paddle.</summary>
    public const int PaddleTag = 2;

    /// <summary>User tag of the Breakout field's first block; block <c>i</c> has <c>BlockTagBase + i</c>.</summary>
    public const int BlockTagBase = 1000;

    /// <summary>Largest count a stress builder accepts.</summary>
    public const int MaxCount = 1_000_000;

    /// <summary>Radius (m) of the stiff and soft cylinders of Figures 2, 3 and 5.</summary>
    public const float CylinderRadius = 0.4f;

    /// <summary>Half length (m) of the cylinders of Figures 2, 3 and 5, along their principal axis.</summary>
    public const float CylinderHalfLength = 0.6f;

    /// <summary>Figure 1: a 0.5 m ball (Figure 1 style) dropped with its bottom 10 m above a floor at y = 0.</summary>
    public static SceneDef Figure1() =>
        Drop("figure1", SceneShape.Sphere(0.5f), 0.5f, Quaternion.Identity, CartoonStyle.Figure1);

    /// <summary>Figure 2: a stiff cylinder (r 0.4, half length 0.6, axis vertical) dropped from 10 m with <see cref="CartoonStyle.Stiff"/>.</summary>
    public static SceneDef Figure2() =>
        Drop("figure2", SceneShape.Cylinder(CylinderRadius, CylinderHalfLength), CylinderHalfLength, Vertical, CartoonStyle.Stiff);

    /// <summary>Figure 3: the Figure 2 drop with <see cref="CartoonStyle.Soft"/>.</summary>
    public static SceneDef Figure3() =>
        Drop("figure3", SceneShape.Cylinder(CylinderRadius, CylinderHalfLength), CylinderHalfLength, Vertical, CartoonStyle.Soft);

    /// <summary>Figure 5: the cylinder thrown from (-4, 4, 0) at (6, 0, 0) m/s, hitting the floor at an angle (Figure 1 style).</summary>
    public static SceneDef Figure5()
    {
        var body = new SceneBody(SceneShape.Cylinder(CylinderRadius, CylinderHalfLength), new Vector3(-4f, 4f, 0f), new Vector3(6f, 0f, 0f), CartoonStyle.Figure1);
        return new SceneDef("figure5", EarthGravity, DeformationMode.Volume, [body], [Floor()]);
    }

    /// <summary>
    /// Figure 7: a 0.5 m ball (Figure 1 style) into a 90-degree corner between the floor (y = 0) and a wall at x = 3.
    /// It hits the floor first and touches the wall while still squashing, so the wall becomes a pending contact.
    /// </summary>
    public static SceneDef Figure7()
    {
        var body = new SceneBody(SceneShape.Sphere(0.5f), Figure7Start, Figure7Velocity, CartoonStyle.Figure1);
        var wall = SceneCollider.HalfSpace(new Vector3(-1f, 0f, 0f), new Vector3(3f, 0f, 0f), userTag: WallTag);
        return new SceneDef("figure7", EarthGravity, DeformationMode.Volume, [body], [Floor(), wall]);
    }

    /// <summary>
    /// <paramref name="count"/> 0.5 m balls at random positions (up to 2 m inside the walls) with random velocities (up
    /// to 5 m/s per axis) inside a closed cube centred on the origin (six half-spaces, normals pointing inwards; 20 m
    /// unless <paramref name="halfSize"/> says otherwise), under earth gravity, with the Figure 1 style and the given
    /// restitution.
    /// </summary>
    /// <param name="count">Number of balls.</param>
    /// <param name="seed">Random seed for positions and velocities.</param>
    /// <param name="restitution">Restitution of the Figure 1 style the balls get when <paramref name="style"/> is null.</param>
    /// <param name="style">A style for every ball instead (benchmarks use rest speed 0 so the workload never settles).</param>
    /// <param name="halfSize">Half the inner side of the cube (m), in (2.5, 1e6]; benchmarks scale it with the count to keep the density.</param>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="count"/> or <paramref name="halfSize"/> is out of range.</exception>
    public static SceneDef BallInBox(int count, int seed, float restitution = 1f, CartoonStyle? style = null, float halfSize = BoxHalfSize)
    {
        CheckCount(count, nameof(count));
        if (!(halfSize > MinBoxHalfSize) || !(halfSize <= MaxBoxHalfSize))
        {
            throw new ArgumentOutOfRangeException(nameof(halfSize), halfSize, $"{nameof(halfSize)} must be in ({MinBoxHalfSize}, {MaxBoxHalfSize}] m.");
        }

        CartoonStyle ballStyle = style ?? CartoonStyle.Figure1.WithRestitution(restitution);
        float half = halfSize;
        var random = new Random(seed);
        var bodies = new SceneBody[count];
        for (int i = 0; i < count; i++)
        {
            bodies[i] = new SceneBody(SceneShape.Sphere(0.5f), RandomVector(random, half - 2f), RandomVector(random, 5f), ballStyle, i);
        }

        var walls = new List<SceneCollider>(6);
        foreach (Vector3 axis in (ReadOnlySpan<Vector3>)[Vector3.UnitX, Vector3.UnitY, Vector3.UnitZ])
        {
            walls.Add(SceneCollider.HalfSpace(axis, -half * axis, userTag: WallTag));
            walls.Add(SceneCollider.HalfSpace(-axis, half * axis, userTag: WallTag));
        }

        return new SceneDef("ball-in-box", EarthGravity, DeformationMode.Volume, bodies, walls);
    }

    /// <summary><paramref name="count"/> 0.5 m balls in open space (no colliders) at random positions within 50 m of the origin, with random velocities up to 10 m/s per axis.</summary>
    public static SceneDef FreeFlight(int count, int seed)
    {
        CheckCount(count, nameof(count));
        var random = new Random(seed);
        var bodies = new SceneBody[count];
        for (int i = 0; i < count; i++)
        {
            bodies[i] = new SceneBody(SceneShape.Sphere(0.5f), RandomVector(random, 50f), RandomVector(random, 10f), CartoonStyle.Figure1, i);
        }

        return new SceneDef("free-flight", EarthGravity, DeformationMode.Volume, bodies, []);
    }

    /// <summary>
    /// <paramref name="count"/> bodies in a square grid (1.5 m pitch) dropped from rest from random heights (2 to 10 m)
    /// onto a floor at y = 0; shapes cycle sphere, cylinder, box and styles cycle the presets.
    /// </summary>
    /// <param name="count">Number of bodies.</param>
    /// <param name="seed">Random seed for the drop heights.</param>
    /// <param name="style">One style for every body instead of cycling the presets (null: cycle).</param>
    public static SceneDef FloorDrop(int count, int seed, CartoonStyle? style = null)
    {
        CheckCount(count, nameof(count));
        var random = new Random(seed);
        CartoonStyle[] styles = [CartoonStyle.Figure1, CartoonStyle.Stiff, CartoonStyle.Soft, CartoonStyle.LightAndRigid, CartoonStyle.SoftAndHeavy, CartoonStyle.Rigid];
        SceneShape[] shapes = [SceneShape.Sphere(0.5f), SceneShape.Cylinder(0.4f, 0.5f), SceneShape.Box(new Vector3(0.5f, 0.4f, 0.4f))];
        int side = (int)Math.Ceiling(Math.Sqrt(count));
        const float pitch = 1.5f;
        float origin = -0.5f * pitch * (side - 1);
        var bodies = new SceneBody[count];
        for (int i = 0; i < count; i++)
        {
            var position = new Vector3(origin + pitch * (i % side), 2f + 8f * random.NextSingle(), origin + pitch * (i / side));
            bodies[i] = new SceneBody(shapes[i % shapes.Length], position, Vector3.Zero, Vertical, style ?? styles[i % styles.Length], i);
        }

        return new SceneDef("floor-drop", EarthGravity, DeformationMode.Volume, bodies, [Floor()]);
    }

    /// <summary>
    /// A Breakout playfield in the XY plane (planar deformation, zero gravity): left, right and top walls as
    /// half-spaces, a kinematic paddle box at y = 1, <paramref name="blocks"/> static box blocks (1 m x 0.4 m) in a
    /// grid near the top sized to fit the count, and <paramref name="balls"/> 0.25 m balls between paddle and blocks,
    /// moving at 10 m/s in random directions, with restitution 1. Open at the bottom. Collider tags:
    /// <see cref="WallTag"/>, <see cref="PaddleTag"/>, <see cref="BlockTagBase"/> + block index.
    /// </summary>
    /// <param name="balls">Number of balls.</param>
    /// <param name="blocks">Number of static blocks.</param>
    /// <param name="seed">Random seed for the balls.</param>
    /// <param name="closed">Close the bottom with a floor below the paddle, so balls are never lost (steady benchmarks).</param>
    /// <param name="style">A style for the balls instead of Figure 1 with restitution 1.</param>
    public static SceneDef BreakoutField(int balls, int blocks, int seed, bool closed = false, CartoonStyle? style = null)
    {
        CheckCount(balls, nameof(balls));
        CheckCount(blocks, nameof(blocks));
        const float pitchX = 1.1f;
        const float pitchY = 0.5f;
        int columns = Math.Max(8, (int)Math.Ceiling(Math.Sqrt(blocks * 3.0)));
        int rows = (blocks + columns - 1) / columns;
        float width = columns * pitchX + 4f;
        float blockTop = 14f + rows * pitchY;
        float top = blockTop + 2f;
        float halfWidth = 0.5f * width;

        var colliders = new List<SceneCollider>(blocks + 4)
        {
            SceneCollider.HalfSpace(Vector3.UnitX, new Vector3(-halfWidth, 0f, 0f), userTag: WallTag),
            SceneCollider.HalfSpace(-Vector3.UnitX, new Vector3(halfWidth, 0f, 0f), userTag: WallTag),
            SceneCollider.HalfSpace(-Vector3.UnitY, new Vector3(0f, top, 0f), userTag: WallTag),
            SceneCollider.Box(new Vector3(0f, 1f, 0f), new Vector3(2f, 0.25f, 0.5f), isKinematic: true, userTag: PaddleTag),
        };
        if (closed)
        {
            colliders.Add(SceneCollider.HalfSpace(Vector3.UnitY, new Vector3(0f, -1f, 0f), userTag: WallTag));
        }

        float left = -0.5f * (columns - 1) * pitchX;
        var blockHalf = new Vector3(0.5f, 0.2f, 0.5f);
        for (int i = 0; i < blocks; i++)
        {
            var center = new Vector3(left + pitchX * (i % columns), blockTop - pitchY * (i / columns), 0f);
            colliders.Add(SceneCollider.Box(center, blockHalf, userTag: BlockTagBase + i));
        }

        var random = new Random(seed);
        CartoonStyle ballStyle = style ?? CartoonStyle.Figure1.WithRestitution(1f);
        var bodies = new SceneBody[balls];
        for (int i = 0; i < balls; i++)
        {
            // Directions within 60 degrees of straight up or down, so no ball skims a wall forever.
            double angle = (random.NextDouble() * 2.0 - 1.0) * Math.PI / 3.0 + (random.Next(2) == 0 ? Math.PI / 2.0 : -Math.PI / 2.0);
            var velocity = 10f * new Vector3((float)Math.Cos(angle), (float)Math.Sin(angle), 0f);
            var position = new Vector3((halfWidth - 1f) * (2f * random.NextSingle() - 1f), 3f + (blockTop - rows * pitchY - 5f) * random.NextSingle(), 0f);
            bodies[i] = new SceneBody(SceneShape.Sphere(0.25f), position, velocity, ballStyle, i);
        }

        return new SceneDef("breakout-field", Vector3.Zero, DeformationMode.Planar, bodies, colliders);
    }

    /// <summary>User tag of the kinematic paddle of <see cref="SweepingPaddle"/> and the spinning bar of <see cref="Windmill"/>.</summary>
    public const int ScriptedTag = 3;

    /// <summary>Half extents (m) of the <see cref="SweepingPaddle"/> paddle box.</summary>
    public static readonly Vector3 PaddleHalfExtents = new(1.5f, 0.15f, 1f);

    /// <summary>
    /// A kinematic paddle following timed waypoints: it starts at (-6, 1, 0), sweeps in under a 0.5 m ball (Figure 1
    /// style) dropped from (0, 6, 0) by 0.8 s, holds while the ball lands on it, flips up 0.5 m and 20 degrees about z
    /// by 1.6 s, levels back by 2.4 s and sweeps out to (6, 1, 0) by 3.2 s, where it stays. Floor at y = 0.
    /// Collider 1 is the paddle (tag <see cref="ScriptedTag"/>).
    /// </summary>
    public static SceneDef SweepingPaddle()
    {
        var ball = new SceneBody(SceneShape.Sphere(0.5f), new Vector3(0f, 6f, 0f), Vector3.Zero, CartoonStyle.Figure1);
        Quaternion tilted = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 20f * MathF.PI / 180f);
        KinematicMotion path = KinematicMotion.Path(
        [
            new KinematicWaypoint(0.8, new Vector3(0f, 1f, 0f)),
            new KinematicWaypoint(1.2, new Vector3(0f, 1f, 0f)),
            new KinematicWaypoint(1.6, new Vector3(0f, 1.5f, 0f), tilted),
            new KinematicWaypoint(2.4, new Vector3(0f, 1f, 0f), Quaternion.Identity),
            new KinematicWaypoint(3.2, new Vector3(6f, 1f, 0f)),
        ]);
        SceneCollider paddle = SceneCollider.Box(new Vector3(-6f, 1f, 0f), PaddleHalfExtents, isKinematic: true, userTag: ScriptedTag).WithMotion(path);
        return new SceneDef("sweeping-paddle", EarthGravity, DeformationMode.Volume, [ball], [Floor(), paddle]);
    }

    /// <summary>Angular velocity (rad/s) of the <see cref="Windmill"/> bar: clockwise about z.</summary>
    public static readonly Vector3 WindmillSpin = new(0f, 0f, -2f);

    /// <summary>
    /// A planar scene driven by a velocity script: a kinematic 4 m bar centred at (0, 3, 0) spins clockwise at
    /// <see cref="WindmillSpin"/> for ever, batting two 0.3 m balls (light and rigid) dropped onto it; floor at y = 0,
    /// walls at x = +-8. Collider 1 is the bar (tag <see cref="ScriptedTag"/>).
    /// </summary>
    public static SceneDef Windmill()
    {
        SceneBody[] balls =
        [
            new(SceneShape.Sphere(0.3f), new Vector3(1.2f, 6f, 0f), Vector3.Zero, CartoonStyle.LightAndRigid, 0),
            new(SceneShape.Sphere(0.3f), new Vector3(-1.5f, 7.5f, 0f), Vector3.Zero, CartoonStyle.LightAndRigid, 1),
        ];
        SceneCollider bar = SceneCollider.Box(new Vector3(0f, 3f, 0f), new Vector3(2f, 0.15f, 0.5f), isKinematic: true, userTag: ScriptedTag)
            .WithMotion(KinematicMotion.Velocity(Vector3.Zero, WindmillSpin));
        SceneCollider[] colliders =
        [
            Floor(),
            bar,
            SceneCollider.HalfSpace(Vector3.UnitX, new Vector3(-8f, 0f, 0f), userTag: WallTag),
            SceneCollider.HalfSpace(-Vector3.UnitX, new Vector3(8f, 0f, 0f), userTag: WallTag),
        ];
        return new SceneDef("windmill", EarthGravity, DeformationMode.Planar, balls, colliders);
    }

    /// <summary>Bodies in the shipped ball pit (samples/scenes/ball-pit.json).</summary>
    public const int BallPitCount = 300;

    /// <summary>Half the inner side (m) of the <see cref="BallPit"/> box: its walls' inner faces are at x, z = +-2.5.</summary>
    public const float BallPitHalfWidth = 2.5f;

    /// <summary>Height (m) of the <see cref="BallPit"/> box's walls above its floor (y = 0).</summary>
    public const float BallPitWallHeight = 1f;

    /// <summary>
    /// A ball pit: <paramref name="count"/> bodies (spheres of radius 0.2 m, 0.4 x 0.3 x 0.3 m boxes and cylinders of
    /// radius 0.15 m and length 0.4 m, in turn, in random orientations) poured into an open box: they start at rest
    /// in a column of 6 x 6 layers (0.65 m apart, 1 m between layers, the lowest at y = 2) over an open box of five
    /// static boxes (tag <see cref="WallTag"/>): a bottom whose top is the floor at y = 0 and four walls (<see cref="BallPitHalfWidth"/>, <see cref="BallPitWallHeight"/>), and fall into it layer
    /// on layer, so the pile builds up from bodies landing on bodies. Styles cycle the presets (Rigid left out); masses
    /// from the default density. The gaps leave room for the free-fall stretch, so no two bodies touch in flight. Body
    /// contacts are on (<see cref="SceneDef.BodyContacts"/>).
    /// </summary>
    /// <param name="count">Number of bodies, in [0, 1000] (more do not fit the box).</param>
    /// <param name="seed">Random seed for the small jitter of start positions, velocities and orientations.</param>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="count"/> is out of range.</exception>
    public static SceneDef BallPit(int count, int seed)
    {
        if (count < 0 || count > MaxBallPitCount)
        {
            throw new ArgumentOutOfRangeException(nameof(count), count, $"{nameof(count)} must be in [0, {MaxBallPitCount}].");
        }

        CartoonStyle[] styles = [CartoonStyle.Figure1, CartoonStyle.Stiff, CartoonStyle.Soft, CartoonStyle.LightAndRigid, CartoonStyle.SoftAndHeavy];
        SceneShape[] shapes = [SceneShape.Sphere(0.2f), SceneShape.Box(new Vector3(0.2f, 0.15f, 0.15f)), SceneShape.Cylinder(0.15f, 0.2f)];
        const int side = 6;
        const float pitch = 0.65f, layerPitch = 1f, jitter = 0.03f;
        var random = new Random(seed);
        var bodies = new SceneBody[count];
        for (int i = 0; i < count; i++)
        {
            int layer = i / (side * side), cell = i % (side * side);
            var position = new Vector3(
                (((cell % side) - (0.5f * (side - 1))) * pitch) + (jitter * ((2f * random.NextSingle()) - 1f)),
                2f + (layer * layerPitch),
                (((cell / side) - (0.5f * (side - 1))) * pitch) + (jitter * ((2f * random.NextSingle()) - 1f)));
            var velocity = new Vector3((2f * random.NextSingle()) - 1f, 0f, (2f * random.NextSingle()) - 1f) * 0.3f;
            SceneShape shape = shapes[i % shapes.Length];
            Quaternion orientation = shape.Kind == ShapeKind.Sphere ? Quaternion.Identity : RandomOrientation(random);
            bodies[i] = new SceneBody(shape, position, velocity, orientation, styles[i % styles.Length], i);
        }

        const float thick = 0.2f, half = BallPitHalfWidth, h = 0.5f * BallPitWallHeight;
        SceneCollider[] colliders =
        [
            SceneCollider.Box(new Vector3(0f, -0.5f * thick, 0f), new Vector3(half + thick, 0.5f * thick, half + thick), userTag: WallTag),
            SceneCollider.Box(new Vector3(-half - (0.5f * thick), h, 0f), new Vector3(0.5f * thick, h, half + thick), userTag: WallTag),
            SceneCollider.Box(new Vector3(half + (0.5f * thick), h, 0f), new Vector3(0.5f * thick, h, half + thick), userTag: WallTag),
            SceneCollider.Box(new Vector3(0f, h, -half - (0.5f * thick)), new Vector3(half, h, 0.5f * thick), userTag: WallTag),
            SceneCollider.Box(new Vector3(0f, h, half + (0.5f * thick)), new Vector3(half, h, 0.5f * thick), userTag: WallTag),
        ];
        return new SceneDef("ball-pit", EarthGravity, DeformationMode.Volume, bodies, colliders, bodyContacts: true);
    }

    /// <summary>Largest <see cref="BallPit"/> count.</summary>
    public const int MaxBallPitCount = 1000;

    /// <summary>Radius (m) of the <see cref="Billiards"/> balls.</summary>
    public const float BilliardBallRadius = 0.06f;

    /// <summary>Speed (m/s) of the <see cref="Billiards"/> cue ball, along +x.</summary>
    public const float CueSpeed = 8f;

    /// <summary>Half the inner length (x) and width (z) of the <see cref="Billiards"/> table (m).</summary>
    public static readonly Vector2 TableHalfSize = new(1.2f, 0.6f);

    /// <summary>User tag of the <see cref="Billiards"/> cushions.</summary>
    public const int CushionTag = 4;

    /// <summary>User tag of the <see cref="Billiards"/> table bed.</summary>
    public const int TableTag = 5;

    /// <summary>
    /// Billiards: a break. Fifteen balls (radius <see cref="BilliardBallRadius"/>) in a triangle rack (rows of 1 to 5,
    /// 1 mm apart, apex at x = 0.6 m) rest on a table: a static box bed whose top is the floor at y = 0 (tag
    /// <see cref="TableTag"/>, collider 0) inside four cushions (static boxes 9 cm high, inner faces at x = +-1.2 and
    /// z = +-0.6, tag <see cref="CushionTag"/>); the cue ball starts at x = -0.6 m on the
    /// table's long axis at <see cref="CueSpeed"/> along +x and breaks the rack. Body 0 is the cue ball, bodies 1 to
    /// 15 the rack (row by row from the apex). The balls roll (a stiff, lively style with rolling on) and have equal
    /// masses. Body contacts are on (<see cref="SceneDef.BodyContacts"/>).
    /// </summary>
    public static SceneDef Billiards()
    {
        float r = BilliardBallRadius;
        CartoonStyle style = BilliardStyle;
        var bodies = new List<SceneBody>(16)
        {
            new(SceneShape.Sphere(r), new Vector3(-0.6f, r, 0f), new Vector3(CueSpeed, 0f, 0f), style, 0),
        };
        const float gap = 0.001f;
        float d = (2f * r) + gap;
        for (int row = 0; row < 5; row++)
        {
            for (int k = 0; k <= row; k++)
            {
                var position = new Vector3(0.6f + (row * d * MathF.Sqrt(3f) * 0.5f), r, (k - (0.5f * row)) * d);
                bodies.Add(new SceneBody(SceneShape.Sphere(r), position, Vector3.Zero, style, bodies.Count));
            }
        }

        const float thick = 0.1f, h = 0.045f;
        Vector2 t = TableHalfSize;
        SceneCollider[] colliders =
        [
            SceneCollider.Box(new Vector3(0f, -0.05f, 0f), new Vector3(t.X + thick, 0.05f, t.Y + thick), userTag: TableTag),
            SceneCollider.Box(new Vector3(0f, h, -t.Y - (0.5f * thick)), new Vector3(t.X + thick, h, 0.5f * thick), userTag: CushionTag),
            SceneCollider.Box(new Vector3(0f, h, t.Y + (0.5f * thick)), new Vector3(t.X + thick, h, 0.5f * thick), userTag: CushionTag),
            SceneCollider.Box(new Vector3(-t.X - (0.5f * thick), h, 0f), new Vector3(0.5f * thick, h, t.Y), userTag: CushionTag),
            SceneCollider.Box(new Vector3(t.X + (0.5f * thick), h, 0f), new Vector3(0.5f * thick, h, t.Y), userTag: CushionTag),
        ];
        return new SceneDef("billiards", EarthGravity, DeformationMode.Volume, bodies, colliders, bodyContacts: true);
    }

    /// <summary>The <see cref="Billiards"/> balls' style: lively (r = 0.95), a little stretch and squash, rolling.</summary>
    public static CartoonStyle BilliardStyle => new CartoonStyle(0.95f, 1.3f, 0.6f, 0.05f, 2f, 0.05f).WithRolling(true);

    /// <summary>Half the inner side of the <see cref="BallInBox"/> cube (m): its walls are the planes x, y, z = +-10.</summary>
    public const float BoxHalfSize = 10f;

    /// <summary>Exclusive lower bound of the <see cref="BallInBox"/> half size (m): the balls start up to 2 m inside the walls and have radius 0.5.</summary>
    public const float MinBoxHalfSize = 2.5f;

    /// <summary>Largest <see cref="BallInBox"/> half size (m).</summary>
    public const float MaxBoxHalfSize = 1e6f;

    /// <summary>Start of the Figure 7 ball (m).</summary>
    internal static readonly Vector3 Figure7Start = new(0.4f, 3f, 0f);

    /// <summary>Initial velocity of the Figure 7 ball (m/s).</summary>
    internal static readonly Vector3 Figure7Velocity = new(4f, -2f, 0f);

    /// <summary>Rotates local x (the principal axis) onto world +Y.</summary>
    private static readonly Quaternion Vertical = new(0f, 0f, MathF.Sqrt(0.5f), MathF.Sqrt(0.5f));

    private static SceneCollider Floor() => SceneCollider.HalfSpace(Vector3.UnitY, Vector3.Zero);

    private static SceneDef Drop(string name, SceneShape shape, float bottomExtent, Quaternion orientation, CartoonStyle style)
    {
        var body = new SceneBody(shape, new Vector3(0f, DropHeight + bottomExtent, 0f), Vector3.Zero, orientation, style);
        return new SceneDef(name, EarthGravity, DeformationMode.Volume, [body], [Floor()]);
    }

    private static Quaternion RandomOrientation(Random random)
    {
        var axis = Vector3.Normalize(new Vector3(random.NextSingle() - 0.5f, random.NextSingle() - 0.5f, random.NextSingle() - 0.5f) + new Vector3(0f, 1e-3f, 0f));
        return Quaternion.CreateFromAxisAngle(axis, 2f * MathF.PI * random.NextSingle());
    }

    private static Vector3 RandomVector(Random random, float extent) =>
        extent * new Vector3(2f * random.NextSingle() - 1f, 2f * random.NextSingle() - 1f, 2f * random.NextSingle() - 1f);

    private static void CheckCount(int count, string name)
    {
        if (count < 0 || count > MaxCount)
        {
            throw new ArgumentOutOfRangeException(name, count, $"{name} must be in [0, {MaxCount}].");
        }
    }
}
