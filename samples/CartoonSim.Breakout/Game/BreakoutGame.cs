using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;

namespace CartoonSim.Breakout.Game;

/// <summary>
/// The Breakout game (paper Figure 8) without any rendering: it owns a planar <see cref="CartoonWorld"/> with
/// three wall half-spaces, a kinematic paddle box and static block boxes; the balls are cartoon bodies that squash
/// on everything they hit. <see cref="Update"/> advances it by a frame of player input.
/// Rules: a ball that touches a block breaks it (the ball still bounces off it); every ball keeps the level's
/// speed and at least <see cref="Field.MinVerticalFraction"/> of it vertically; where a ball leaves the paddle
/// sets its direction (centre: straight up, edge: <see cref="Field.MaxBounceAngleDegrees"/>) plus a little of the
/// paddle's velocity; a ball below the paddle is lost, and losing the last one costs a life; a capsule dropped by a
/// '*' block and caught by the paddle adds two balls (not where a ball in play is); balls bounce off each other.
/// </summary>
public sealed partial class BreakoutGame
{
    /// <summary>Collider tags.</summary>
    public const int WallTag = 1, PaddleTag = 2, BlockTag = 1000;

    private const float PopSeconds = 0.35f;

    private static readonly CartoonStyle s_ballStyle = new(
        restitution: 1f, maxStretch: 1.8f, minSquash: 0.45f, stretchRate: 0.1f, squashRate: 1f, restSpeed: 0f);

    private readonly List<BodyId> _balls = new();
    private readonly List<Block> _blocks = new();
    private readonly List<Capsule> _capsules = new();
    private readonly List<BlockPop> _pops = new();
    private Random _random;
    private int _randomDraws;
    private ColliderId _paddle;
    private float _paddleX;

    public BreakoutGame(BreakoutSettings? settings = null)
    {
        Settings = settings ?? new BreakoutSettings();
        if (Settings.Levels.Count == 0)
        {
            throw new ArgumentException("at least one level is needed", nameof(settings));
        }

        if (Settings.StartLevel < 0 || Settings.StartLevel >= Settings.Levels.Count)
        {
            throw new ArgumentOutOfRangeException(nameof(settings), Settings.StartLevel, $"StartLevel must be in [0, {Settings.Levels.Count - 1}]");
        }

        _random = new Random(Settings.Seed);
        World = null!;
        Restart();
    }

    public BreakoutSettings Settings { get; }

    /// <summary>The simulation; recreated for every level.</summary>
    public CartoonWorld World { get; private set; }

    public GameState State { get; private set; }

    /// <summary>True while paused (the state underneath is kept).</summary>
    public bool Paused { get; private set; }

    public int Score { get; private set; }

    public int Lives { get; private set; }

    /// <summary>Index into <see cref="BreakoutSettings.Levels"/>.</summary>
    public int LevelIndex { get; private set; }

    public Level Level => Settings.Levels[LevelIndex];

    /// <summary>Game time (s), not counting pauses.</summary>
    public double Time { get; private set; }

    /// <summary>Seconds since <see cref="State"/> last changed (not counting pauses).</summary>
    public float StateTime { get; private set; }

    public GameStats Stats { get; private set; } = new();

    public IReadOnlyList<BodyId> Balls => _balls;

    public IReadOnlyList<Block> Blocks => _blocks;

    public IReadOnlyList<Capsule> Capsules => _capsules;

    public IReadOnlyList<BlockPop> Pops => _pops;

    public ColliderId Paddle => _paddle;

    /// <summary>Paddle centre.</summary>
    public Vector3 PaddlePosition => new(_paddleX, Field.PaddleY, 0f);

    /// <summary>Paddle velocity over the last step (m/s).</summary>
    public float PaddleVelocityX { get; private set; }

    /// <summary>Where the ball waits on the paddle while <see cref="State"/> is <see cref="GameState.Serving"/>.</summary>
    public Vector3 ServeBallPosition => new(_paddleX, Field.PaddleTop + Field.BallRadius + 0.02f, 0f);

    /// <summary>The ball's rest shape (a sphere of <see cref="Field.BallRadius"/>).</summary>
    public static ShapeDef BallShape => ShapeDef.Sphere(Field.BallRadius);

    /// <summary>True while the ball waits on the paddle because the last one was lost (not at the start of a level).</summary>
    public bool ServingAfterLostBall { get; private set; }

    /// <summary>The headline to show for the current state, or null while playing.</summary>
    public string? Message => Paused
        ? "PAUSED - P to resume"
        : State switch
        {
            GameState.Serving when ServingAfterLostBall =>
                $"BALL LOST - {Lives} {(Lives == 1 ? "life" : "lives")} left\nSPACE or click to launch",
            GameState.Serving => $"{Level.Name} - SPACE or click to launch",
            GameState.LevelCleared => $"{Level.Name} cleared!",
            GameState.Won => "YOU WIN!  R to play again",
            GameState.Lost => "GAME OVER  R to try again",
            _ => null,
        };

    /// <summary>Starts a new game at <see cref="BreakoutSettings.StartLevel"/>.</summary>
    public void Restart()
    {
        Score = 0;
        Lives = Settings.Lives;
        Stats = new GameStats();
        Paused = false;
        LoadLevel(Settings.StartLevel);
    }

    /// <summary>Advances the game by <paramref name="dt"/> seconds of play with this frame's input.</summary>
    public void Update(float dt, in BreakoutInput input)
    {
        if (input.RestartPressed)
        {
            Restart();
            return;
        }

        if (input.RewindPressed)
        {
            Rewind(RewindSeconds);
            return;
        }

        if (input.PausePressed && State is GameState.Serving or GameState.Playing)
        {
            Paused = !Paused;
        }

        if (Paused || !(dt > 0f))
        {
            return;
        }

        dt = Math.Min(dt, 0.1f);
        int steps = Math.Max(1, (int)MathF.Ceiling(dt / Settings.MaxStep - 1e-4f));
        float h = dt / steps;
        for (int s = 0; s < steps; s++)
        {
            Tick(h, input, launch: input.LaunchPressed && s == 0);
        }
    }

    /// <summary>Adds a capsule at <paramref name="position"/> (as if a '*' block broke there).</summary>
    internal void DropCapsule(Vector3 position) => _capsules.Add(new Capsule(position));

    private void Tick(float h, in BreakoutInput input, bool launch)
    {
        CaptureMoment();
        Time += h;
        StateTime += h;
        MovePaddle(h, input);
        AgePops(h);

        switch (State)
        {
            case GameState.Serving when launch:
                Launch();
                break;
            case GameState.LevelCleared when StateTime >= Settings.LevelClearedSeconds:
                LoadLevel(LevelIndex + 1);
                return;
        }

        World.MoveKinematic(_paddle, PaddlePosition);
        World.Step(h);
        ReadEvents();
        if (State != GameState.Playing)
        {
            return;
        }

        KeepSpeed();
        RemoveLostBalls();
        MoveCapsules(h);
        if (_blocks.Count == 0)
        {
            ClearLevel();
        }
    }

    private void MovePaddle(float h, in BreakoutInput input)
    {
        float limit = Field.PaddleMaxX;
        float target = input.PaddleTargetX ?? (_paddleX + (Math.Clamp(input.MoveAxis, -1f, 1f) * Field.PaddleKeySpeed * h));
        target = Math.Clamp(target, -limit, limit);
        float move = Math.Clamp(target - _paddleX, -Field.PaddleMaxSpeed * h, Field.PaddleMaxSpeed * h);
        _paddleX += move;
        PaddleVelocityX = move / h;
    }

    private void Launch()
    {
        // 10 to 25 degrees off vertical, towards where the paddle is heading (random side when still).
        float side = PaddleVelocityX > 0.5f ? 1f : PaddleVelocityX < -0.5f ? -1f : (NextRandom(2) == 0 ? -1f : 1f);
        float angle = side * (10f + (15f * NextRandomSingle())) * MathF.PI / 180f;
        AddBall(ServeBallPosition, angle);
        SetState(GameState.Playing);
    }

    private void AddBall(Vector3 position, float angleFromVertical)
    {
        float speed = Level.BallSpeed;
        var def = new BodyDef
        {
            Shape = BallShape,
            Position = position,
            Velocity = speed * new Vector3(MathF.Sin(angleFromVertical), MathF.Cos(angleFromVertical), 0f),
            Style = s_ballStyle,

            // The default filter: balls collide with each other (multiball balls bounce off one another, squashing)
            // as well as with the walls, the paddle and the blocks. Equal shapes, so equal masses.
            Filter = CollisionFilter.Default,
        };
        _balls.Add(World.CreateBody(def));
    }

    private void ReadEvents()
    {
        foreach (CartoonEvent e in World.Events)
        {
            if (e.Kind == CartoonEventKind.Impact)
            {
                if (!e.OtherBody.IsNull)
                {
                    Stats.BallHits++; // two balls met (both squash and bounce off): nothing to break or steer
                }
                else if (e.Collider == _paddle)
                {
                    Stats.PaddleHits++;
                }
                else
                {
                    BreakBlock(e.Collider);
                }
            }
        }
    }

    private void BreakBlock(ColliderId collider)
    {
        int index = _blocks.FindIndex(b => b.Collider == collider);
        if (index < 0)
        {
            return; // a wall, or a block another ball broke earlier in this step
        }

        Block block = _blocks[index];
        _blocks.RemoveAt(index);
        World.RemoveCollider(collider); // the ball finishes its squash and bounce against where the block was
        Stats.BlocksBroken++;
        Score += 10 * (Level.Rows.Count - block.Row);
        _pops.Add(new BlockPop(block.Center, block.Row, 0f));
        if (block.DropsCapsule)
        {
            _capsules.Add(new Capsule(block.Center));
        }
    }

    /// <summary>
    /// A ball leaving the paddle goes where it touched: straight up from the centre, steeply sideways from the edges.
    /// Runs inside the step at the moment of impact (the world's <see cref="IImpactResponse"/>), so the ball squashes,
    /// turns and takes off already on its steered course.
    /// </summary>
    private sealed class PaddleSteering : IImpactResponse
    {
        private readonly BreakoutGame _game;

        public PaddleSteering(BreakoutGame game) => _game = game;

        public void OnImpact(CartoonWorld world, in CartoonEvent impact, int worker, ref Vector3 velocityOut)
        {
            if (impact.Collider != _game._paddle || impact.Normal.Y < 0.5f)
            {
                return; // walls, blocks, or the paddle's side: the plain bounce
            }

            // The paddle moves during the step: where it was at the moment of impact.
            float paddleX = world.GetColliderPosition(_game._paddle).X + (world.GetColliderVelocity(_game._paddle).X * (float)(impact.Time - world.Time));
            float ballX = world.GetPose(impact.Body).Center.X;
            float offset = Math.Clamp((ballX - paddleX) / (Field.PaddleHalfExtents.X + Field.BallRadius), -1f, 1f);
            float angle = offset * Field.MaxBounceAngleDegrees * MathF.PI / 180f;
            float speed = _game.Level.BallSpeed;
            var v = new Vector3((speed * MathF.Sin(angle)) + (0.2f * _game.PaddleVelocityX), speed * MathF.Cos(angle), 0f);
            velocityOut = Regulate(v, speed);
        }
    }

    /// <summary>Constant speed, a minimum vertical component, and a push for any ball that came to rest.</summary>
    private void KeepSpeed()
    {
        float speed = Level.BallSpeed;
        foreach (BodyId ball in _balls)
        {
            BodyMode mode = World.GetMode(ball);
            if (mode == BodyMode.Collision)
            {
                continue;
            }

            Vector3 v = mode == BodyMode.Rest ? new Vector3(0.3f, -1f, 0f) : World.GetMotion(ball).Velocity;
            Vector3 fixedV = Regulate(v, speed);
            if (mode == BodyMode.Rest || Vector3.DistanceSquared(fixedV, v) > 1e-6f * speed * speed)
            {
                World.SetVelocity(ball, fixedV);
            }
        }
    }

    /// <summary><paramref name="v"/> scaled to <paramref name="speed"/>, with |vy| at least the minimum fraction of it, in the XY plane.</summary>
    internal static Vector3 Regulate(Vector3 v, float speed)
    {
        float len = MathF.Sqrt((v.X * v.X) + (v.Y * v.Y));
        if (len < 1e-4f)
        {
            v = new Vector3(0f, -1f, 0f);
            len = 1f;
        }

        float vx = v.X / len, vy = v.Y / len;
        float minY = Field.MinVerticalFraction;
        if (MathF.Abs(vy) < minY)
        {
            vy = vy < 0f ? -minY : minY;
            vx = (vx < 0f ? -1f : 1f) * MathF.Sqrt(1f - (minY * minY));
        }

        return speed * new Vector3(vx, vy, 0f);
    }

    private void RemoveLostBalls()
    {
        for (int i = _balls.Count - 1; i >= 0; i--)
        {
            if (World.GetPose(_balls[i]).Center.Y < Field.LostY)
            {
                World.DestroyBody(_balls[i]);
                _balls.RemoveAt(i);
                Stats.BallsLost++;
            }
        }

        if (_balls.Count == 0)
        {
            Lives--;
            _capsules.Clear();
            SetState(Lives > 0 ? GameState.Serving : GameState.Lost);
            ServingAfterLostBall = Lives > 0;
        }
    }

    private void MoveCapsules(float h)
    {
        Vector3 half = Field.PaddleHalfExtents;
        for (int i = _capsules.Count - 1; i >= 0; i--)
        {
            Vector3 p = _capsules[i].Position - new Vector3(0f, Field.CapsuleFallSpeed * h, 0f);
            bool overPaddle = MathF.Abs(p.X - _paddleX) <= half.X + Field.CapsuleHalfLength + Field.CapsuleRadius;
            bool atPaddle = p.Y - Field.CapsuleRadius <= Field.PaddleTop && p.Y + Field.CapsuleRadius >= Field.PaddleY - half.Y;
            if (overPaddle && atPaddle)
            {
                _capsules.RemoveAt(i);
                Stats.CapsulesCaught++;
                Score += 50;
                AddCapsuleBalls();
            }
            else if (p.Y < Field.LostY)
            {
                _capsules.RemoveAt(i);
            }
            else
            {
                _capsules[i] = new Capsule(p);
            }
        }
    }

    /// <summary>Two new balls leave the paddle at ±30 degrees (fewer if the ball limit is reached or a ball in play is where one would start).</summary>
    private void AddCapsuleBalls()
    {
        Vector3 start = ServeBallPosition + new Vector3(0f, 0.05f, 0f);
        foreach (float side in (ReadOnlySpan<float>)[-1f, 1f])
        {
            if (_balls.Count >= Field.MaxBalls)
            {
                return;
            }

            Vector3 at = start + new Vector3(side * 0.45f, 0f, 0f);
            if (BallNear(at))
            {
                continue; // balls collide: a new ball never starts inside one in play
            }

            AddBall(at, side * 30f * MathF.PI / 180f);
            Stats.BallsAdded++;
        }
    }

    /// <summary>True when a ball in play, stretched as far as its style allows, reaches a new ball at <paramref name="position"/>.</summary>
    private bool BallNear(Vector3 position)
    {
        float reach = Field.BallRadius * (1f + s_ballStyle.MaxStretch);
        foreach (BodyId ball in _balls)
        {
            if (Vector3.DistanceSquared(World.GetPose(ball).Center, position) < reach * reach)
            {
                return true;
            }
        }

        return false;
    }

        private void ClearLevel()
    {
        DestroyBalls();
        _capsules.Clear();
        SetState(LevelIndex + 1 < Settings.Levels.Count ? GameState.LevelCleared : GameState.Won);
    }

    private void DestroyBalls()
    {
        foreach (BodyId ball in _balls)
        {
            World.DestroyBody(ball);
        }

        _balls.Clear();
    }

    private void LoadLevel(int index)
    {
        LevelIndex = index;
        ClearMoments();
        _balls.Clear();
        _blocks.Clear();
        _capsules.Clear();
        _pops.Clear();
        _paddleX = 0f;
        PaddleVelocityX = 0f;
        World = new CartoonWorld(new WorldDef
        {
            Gravity = Vector3.Zero,
            Deformation = DeformationMode.Planar,
            BodyCapacity = Field.MaxBalls * 2,
            ColliderCapacity = 4 + (Field.Columns * Field.MaxRows),

            // Multiball: balls bounce off each other, squashing (the core's opt-in body-body contact).
            BodyContacts = true,
        });
        World.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-Field.HalfWidth, 0f, 0f)) with { UserTag = WallTag });
        World.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(Field.HalfWidth, 0f, 0f)) with { UserTag = WallTag });
        World.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, Field.Top, 0f)) with { UserTag = WallTag });
        _paddle = World.AddCollider(ColliderDef.Box(PaddlePosition, Field.PaddleHalfExtents) with { IsKinematic = true, UserTag = PaddleTag });
        World.ImpactResponse = new PaddleSteering(this);

        IReadOnlyList<string> rows = Level.Rows;
        for (int r = 0; r < rows.Count; r++)
        {
            for (int c = 0; c < rows[r].Length; c++)
            {
                if (rows[r][c] == '.')
                {
                    continue;
                }

                Vector3 center = Field.BlockCenter(r, c);
                ColliderId id = World.AddCollider(ColliderDef.Box(center, Field.BlockHalfExtents) with { UserTag = BlockTag + _blocks.Count });
                _blocks.Add(new Block(id, center, r, rows[r][c] == '*'));
            }
        }

        SetState(GameState.Serving);
    }

    private void SetState(GameState state)
    {
        State = state;
        ServingAfterLostBall = false;
        StateTime = 0f;
    }

    private void AgePops(float h)
    {
        for (int i = _pops.Count - 1; i >= 0; i--)
        {
            BlockPop p = _pops[i];
            if (p.Age + h >= PopSeconds)
            {
                _pops.RemoveAt(i);
            }
            else
            {
                _pops[i] = p with { Age = p.Age + h };
            }
        }
    }

    /// <summary>How long a broken block's pop effect lasts (s).</summary>
    public static float PopDuration => PopSeconds;
}
