using System;
using System.Numerics;
using CartoonSim.Breakout.Game;
using NUnit.Framework;

namespace CartoonSim.Breakout.Tests;

/// <summary>Game rules, without GL: blocks, score, lives, capsules, levels, walls, speed and steering.</summary>
public sealed class GameLogicTests
{
    [Test]
    public void AutoplayBreaksBlocksAndScores()
    {
        var game = new BreakoutGame();
        int before = game.Blocks.Count;
        Play.Autoplay(game, 1200);

        Assert.That(game.Stats.PaddleHits, Is.GreaterThan(3), "the autopilot returns the ball");
        Assert.That(game.Stats.BlocksBroken, Is.GreaterThanOrEqualTo(5));
        Assert.That(game.Blocks, Has.Count.EqualTo(before - game.Stats.BlocksBroken));
        Assert.That(game.Score, Is.GreaterThanOrEqualTo(10 * game.Stats.BlocksBroken));
        foreach (Block b in game.Blocks)
        {
            Assert.That(game.World.IsValid(b.Collider), Is.True, "standing blocks keep their collider");
        }
    }

    [Test]
    public void BrokenBlocksLoseTheirCollider()
    {
        var game = new BreakoutGame();
        ColliderId[] all = new ColliderId[game.Blocks.Count];
        for (int i = 0; i < all.Length; i++)
        {
            all[i] = game.Blocks[i].Collider;
        }

        Play.Autoplay(game, 600, g => g.Stats.BlocksBroken >= 2);
        int removed = 0;
        foreach (ColliderId c in all)
        {
            removed += game.World.IsValid(c) ? 0 : 1;
        }

        Assert.That(removed, Is.EqualTo(game.Stats.BlocksBroken).And.GreaterThanOrEqualTo(2));
    }

    [Test]
    public void MissedBallCostsALife()
    {
        var game = new BreakoutGame();
        Play.Launch(game);
        // The paddle always runs to the side away from where the ball will come down.
        int frames = Play.Run(game, g => BreakoutInput.TrackX(Play.PredictedX(g) > 0f ? -5f : 5f), 1800, g => g.Lives < 3);

        Assert.That(game.Lives, Is.EqualTo(2), $"after {frames} frames");
        Assert.That(game.State, Is.EqualTo(GameState.Serving));
        Assert.That(game.Balls, Is.Empty);
        Assert.That(game.Stats.BallsLost, Is.EqualTo(1));
        Assert.That(game.World.BodyCount, Is.Zero, "the lost ball's body is destroyed");
    }

    [Test]
    public void Message_SaysBallLostAndLivesLeft_WhenServingAfterALostBall()
    {
        var game = new BreakoutGame();
        string levelStart = game.Message!;
        Assert.That(levelStart, Does.StartWith(game.Level.Name).And.Contain("SPACE or click to launch"));
        Assert.That(game.ServingAfterLostBall, Is.False, "a level starts with a fresh serve");

        Func<BreakoutGame, BreakoutInput> miss = g => BreakoutInput.TrackX(Play.PredictedX(g) > 0f ? -5f : 5f);
        Play.Launch(game);
        Assert.That(game.Message, Is.Null, "no banner while the ball is in play");
        Play.Run(game, miss, 1800, g => g.Lives < 3);
        Assert.That(game.State, Is.EqualTo(GameState.Serving));
        Assert.That(game.ServingAfterLostBall, Is.True);
        Assert.That(game.Message, Is.EqualTo("BALL LOST - 2 lives left\nSPACE or click to launch"));

        Play.Launch(game);
        Play.Run(game, miss, 1800, g => g.Lives < 2);
        Assert.That(game.Message, Is.EqualTo("BALL LOST - 1 life left\nSPACE or click to launch"), "one life: singular");

        game.Update(Play.Dt, new BreakoutInput { RestartPressed = true });
        Assert.That(game.ServingAfterLostBall, Is.False);
        Assert.That(game.Message, Is.EqualTo(levelStart), "a new game shows the level's banner again");
    }

    [Test]
    public void LosingTheLastLifeEndsTheGameAndRestartResets()
    {
        var game = new BreakoutGame(new BreakoutSettings { Lives = 1 });
        int blocks = game.Blocks.Count;
        Play.Launch(game);
        Play.Run(game, g => BreakoutInput.TrackX(Play.PredictedX(g) > 0f ? -5f : 5f), 1800, g => g.State == GameState.Lost);
        Assert.That(game.State, Is.EqualTo(GameState.Lost));
        Assert.That(game.Lives, Is.Zero);

        game.Update(Play.Dt, BreakoutInput.None);
        Assert.That(game.State, Is.EqualTo(GameState.Lost), "stays lost without input");
        game.Update(Play.Dt, new BreakoutInput { RestartPressed = true });
        Assert.That(game.State, Is.EqualTo(GameState.Serving));
        Assert.That(game.Lives, Is.EqualTo(1));
        Assert.That(game.Score, Is.Zero);
        Assert.That(game.Blocks, Has.Count.EqualTo(blocks));
    }

    [Test]
    public void CaughtCapsuleAddsTwoBallsOnTheFly()
    {
        var game = new BreakoutGame();
        Play.Launch(game);
        Assert.That(game.Balls, Has.Count.EqualTo(1));
        game.DropCapsule(new Vector3(game.PaddlePosition.X, 5f, 0f));
        int frames = Play.Run(game, g => BreakoutInput.TrackX(0f), 120, g => g.Stats.CapsulesCaught > 0);

        Assert.That(game.Stats.CapsulesCaught, Is.EqualTo(1), $"after {frames} frames");
        Assert.That(game.Balls, Has.Count.EqualTo(3));
        Assert.That(game.World.BodyCount, Is.EqualTo(3));
        Assert.That(game.Capsules, Is.Empty);
        game.Update(Play.Dt, BreakoutInput.TrackX(0f));
        foreach (BodyId ball in game.Balls)
        {
            Assert.That(game.World.GetMotion(ball).Velocity.Y, Is.GreaterThan(0f), "new balls leave the paddle upwards");
        }
    }

    [Test]
    public void MissedCapsuleAddsNothing()
    {
        var game = new BreakoutGame();
        Play.Launch(game);
        game.DropCapsule(new Vector3(4.5f, 5f, 0f));
        Play.Run(game, g => BreakoutInput.TrackX(-4.5f), 200, g => g.Capsules.Count == 0);
        Assert.That(game.Capsules, Is.Empty);
        Assert.That(game.Stats.CapsulesCaught, Is.Zero);
        Assert.That(game.Stats.BallsAdded, Is.Zero);
    }

    [Test]
    public void PowerUpBlocksDropCapsulesThatAddBalls()
    {
        var game = Play.SmallLevel("**********", "##########");
        int frames = Play.Autoplay(game, 3600, g => g.Stats.CapsulesCaught > 0);

        Assert.That(game.Stats.CapsulesCaught, Is.GreaterThan(0), $"no capsule caught in {frames} frames");
        Assert.That(game.Stats.BallsAdded, Is.EqualTo(2));
        Assert.That(game.Balls.Count, Is.EqualTo(1 + game.Stats.BallsAdded - game.Stats.BallsLost).Or.EqualTo(0));
    }

    [Test]
    public void ClearingTheOnlyLevelWins()
    {
        var game = Play.SmallLevel("....#.....");
        int frames = Play.Autoplay(game, 7200, g => g.State == GameState.Won);

        Assert.That(game.State, Is.EqualTo(GameState.Won), $"after {frames} frames, {game.Blocks.Count} blocks left");
        Assert.That(game.Score, Is.EqualTo(10));
        Assert.That(game.Balls, Is.Empty);
        Assert.That(game.Message, Does.Contain("WIN"));
    }

    [Test]
    public void ClearingALevelServesTheNext()
    {
        var game = new BreakoutGame(new BreakoutSettings
        {
            Levels = [new Level("a", 10f, "....#....."), new Level("b", 12f, "#........#")],
        });
        Play.Autoplay(game, 7200, g => g.State == GameState.LevelCleared);
        Assert.That(game.State, Is.EqualTo(GameState.LevelCleared));
        Play.Run(game, _ => BreakoutInput.None, 200, g => g.State == GameState.Serving);

        Assert.That(game.State, Is.EqualTo(GameState.Serving));
        Assert.That(game.LevelIndex, Is.EqualTo(1));
        Assert.That(game.Blocks, Has.Count.EqualTo(2));
        Play.Launch(game);
        Assert.That(game.World.GetMotion(game.Balls[0]).Velocity.Length(), Is.EqualTo(12f).Within(1e-3f), "the second level's speed");
    }

    [Test]
    public void BallsNeverCrossAWallOrTheCeiling()
    {
        var game = new BreakoutGame();
        int maxBalls = 0;
        int checkedPoses = 0;
        Play.Autoplay(game, 3600, check: g =>
        {
            maxBalls = Math.Max(maxBalls, g.Balls.Count);
            foreach (BodyId ball in g.Balls)
            {
                // Furthest point of the deformed sphere along x and y: radius times the column norms of the linear part.
                Matrix4x4 m = g.World.GetPose(ball).Matrix;
                Vector3 c = m.Translation;
                float reachX = Field.BallRadius * new Vector3(m.M11, m.M21, m.M31).Length();
                float reachY = Field.BallRadius * new Vector3(m.M12, m.M22, m.M32).Length();
                Assert.That(MathF.Abs(c.X) + reachX, Is.LessThanOrEqualTo(Field.HalfWidth + 2e-3f), $"ball {ball} through a side wall at t = {g.Time:F3}");
                Assert.That(c.Y + reachY, Is.LessThanOrEqualTo(Field.Top + 2e-3f), $"ball {ball} through the top at t = {g.Time:F3}");
                Assert.That(c.Y, Is.GreaterThan(Field.LostY - 1f), "a ball below the lose line is removed");
                checkedPoses++;
            }
        });

        Assert.That(checkedPoses, Is.GreaterThan(3000));
        Assert.That(maxBalls, Is.GreaterThan(1), "the run includes multi-ball");
    }

    [Test]
    public void BallsKeepTheLevelSpeedAndAMinimumVerticalComponent()
    {
        var game = new BreakoutGame();
        int samples = 0;
        Play.Autoplay(game, 1800, check: g =>
        {
            foreach (BodyId ball in g.Balls)
            {
                if (g.World.GetMode(ball) != BodyMode.FreeSpace)
                {
                    continue;
                }

                Vector3 v = g.World.GetMotion(ball).Velocity;
                Assert.That(v.Length(), Is.EqualTo(g.Level.BallSpeed).Within(1e-2f));
                Assert.That(MathF.Abs(v.Y), Is.GreaterThanOrEqualTo((Field.MinVerticalFraction * g.Level.BallSpeed) - 1e-2f));
                samples++;
            }
        });

        Assert.That(samples, Is.GreaterThan(1000));
    }

    [TestCase(0.8f, -1)]
    [TestCase(-0.8f, 1)]
    public void WhereTheBallMeetsThePaddleSteersIt(float paddleOffset, int expectedSide)
    {
        // Paddle right of the ball: the ball lands on its left part and leaves to the left, and vice versa.
        var game = Play.SmallLevel("#.........");
        Play.Launch(game);
        BodyId ball = game.Balls[0];
        game.World.SetPosition(ball, new Vector3(0f, 8f, 0f));
        game.World.SetVelocity(ball, new Vector3(0f, -game.Level.BallSpeed, 0f));
        float target = paddleOffset * Field.PaddleHalfExtents.X;
        Play.Run(game, _ => BreakoutInput.TrackX(target), 120, g => g.Stats.PaddleHits > 0);
        Assert.That(game.Stats.PaddleHits, Is.EqualTo(1));
        Play.Run(game, _ => BreakoutInput.TrackX(target), 60, g => g.World.GetMode(ball) == BodyMode.FreeSpace);

        // The ball meets the paddle 0.88 m off its centre: offset 0.88 / (1.1 + 0.3) of the edge, i.e. ~38 degrees.
        Vector3 v = game.World.GetMotion(ball).Velocity;
        Assert.That(v.Y, Is.GreaterThan(0f));
        Assert.That(MathF.Sign(v.X), Is.EqualTo(expectedSide), $"v = {v}");
        float angle = MathF.Atan2(MathF.Abs(v.X), v.Y) * 180f / MathF.PI;
        float expected = 0.88f / 1.4f * Field.MaxBounceAngleDegrees;
        Assert.That(angle, Is.EqualTo(expected).Within(3f), "an off-centre hit sends the ball sideways");
        Assert.That(v.Length(), Is.EqualTo(game.Level.BallSpeed).Within(1e-3f));
    }

    [Test]
    public void PauseFreezesEverythingUntilResumed()
    {
        var game = new BreakoutGame();
        Play.Launch(game);
        Play.Run(game, _ => BreakoutInput.None, 10);
        game.Update(Play.Dt, new BreakoutInput { PausePressed = true });
        Assert.That(game.Paused, Is.True);
        Vector3 p = game.World.GetPose(game.Balls[0]).Center;
        double t = game.Time;
        Play.Run(game, _ => new BreakoutInput { MoveAxis = 1f, LaunchPressed = true }, 60);

        Assert.That(game.World.GetPose(game.Balls[0]).Center, Is.EqualTo(p));
        Assert.That(game.Time, Is.EqualTo(t));
        Assert.That(game.PaddlePosition.X, Is.Zero);
        Assert.That(game.Message, Does.Contain("PAUSED"));

        game.Update(Play.Dt, new BreakoutInput { PausePressed = true });
        Play.Run(game, _ => BreakoutInput.None, 5);
        Assert.That(game.Paused, Is.False);
        Assert.That(game.World.GetPose(game.Balls[0]).Center, Is.Not.EqualTo(p));
    }

    [Test]
    public void KeyboardMovesThePaddleAtKeySpeedWithinTheWalls()
    {
        var game = new BreakoutGame();
        game.Update(0.1f, new BreakoutInput { MoveAxis = 1f });
        Assert.That(game.PaddlePosition.X, Is.EqualTo(Field.PaddleKeySpeed * 0.1f).Within(1e-4f));
        Play.Run(game, _ => new BreakoutInput { MoveAxis = 1f }, 120);
        Assert.That(game.PaddlePosition.X, Is.EqualTo(Field.PaddleMaxX).Within(1e-4f));
        Assert.That(game.World.GetColliderPosition(game.Paddle).X, Is.EqualTo(game.PaddlePosition.X).Within(1e-4f), "the kinematic collider follows");
    }

    [Test]
    public void ServingBallRidesThePaddleUntilLaunched()
    {
        var game = new BreakoutGame();
        Play.Run(game, _ => BreakoutInput.TrackX(-3f), 60);
        Assert.That(game.State, Is.EqualTo(GameState.Serving));
        Assert.That(game.Balls, Is.Empty);
        Assert.That(game.ServeBallPosition.X, Is.EqualTo(-3f).Within(1e-4f));
        Play.Launch(game);
        Assert.That(game.Balls, Has.Count.EqualTo(1));
        Assert.That(game.World.GetMotion(game.Balls[0]).Velocity.Y, Is.GreaterThan(0f));
    }

    [TestCase(10f, 0.1f)]
    [TestCase(-3f, 0f)]
    [TestCase(0f, 0f)]
    [TestCase(2f, -7f)]
    public void RegulateKeepsSpeedAndVerticalShare(float vx, float vy)
    {
        Vector3 v = BreakoutGame.Regulate(new Vector3(vx, vy, 0f), 11f);
        Assert.That(v.Length(), Is.EqualTo(11f).Within(1e-4f));
        Assert.That(MathF.Abs(v.Y), Is.GreaterThanOrEqualTo((Field.MinVerticalFraction * 11f) - 1e-4f));
        Assert.That(v.Z, Is.Zero);
        if (vx != 0f)
        {
            Assert.That(MathF.Sign(v.X), Is.EqualTo(MathF.Sign(vx)));
        }
    }

    [TestCase(0f, 0f)]
    [TestCase(6f, 5.4f)]
    [TestCase(7f, 4.4f)]
    [TestCase(-7f, -4.4f)]
    [TestCase(23.4f, 0.6f)]
    public void PredictionFoldsAtTheWalls(float x, float expected) =>
        Assert.That(Autopilot.Fold(x), Is.EqualTo(expected).Within(1e-4f));

    [Test]
    public void LevelRejectsBadRows()
    {
        Assert.Throws<ArgumentException>(() => _ = new Level("x", 10f, "#####x"));
        Assert.Throws<ArgumentException>(() => _ = new Level("x", 10f, "###########"));
        Assert.Throws<ArgumentException>(() => _ = new Level("x", 10f));
    }
}
