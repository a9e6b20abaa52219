using System;
using System.Numerics;
using CartoonSim.Breakout.Game;
using NUnit.Framework;

namespace CartoonSim.Breakout.Tests;

/// <summary>Multiball: the balls are cartoon bodies that bounce off each other, squashing, and the game's rules keep up.</summary>
public sealed class MultiballTests
{
    /// <summary>A level whose single block sits in the top-right corner, out of the way.</summary>
    private static BreakoutGame ThreeBalls()
    {
        BreakoutGame game = Play.SmallLevel(".........#");
        Play.Launch(game);
        Play.Run(game, g => BreakoutInput.TrackX(0f), 30); // the served ball is 5 m up, clear of where new balls start
        game.DropCapsule(new Vector3(game.PaddlePosition.X, Field.PaddleTop + Field.CapsuleRadius + 0.01f, 0f));
        game.Update(Play.Dt, BreakoutInput.TrackX(0f));
        Assert.That(game.Balls, Has.Count.EqualTo(3), "the capsule was caught");
        return game;
    }

    [Test]
    public void TwoBalls_SwapVelocitiesAndBothSquash_WhenAimedAtEachOtherHeadOn()
    {
        BreakoutGame game = ThreeBalls();
        CartoonWorld world = game.World;
        BodyId low = game.Balls[0], high = game.Balls[1], away = game.Balls[2];
        float speed = game.Level.BallSpeed;
        world.SetPosition(low, new Vector3(0f, 6f, 0f));
        world.SetVelocity(low, new Vector3(0f, speed, 0f));
        world.SetPosition(high, new Vector3(0f, 9f, 0f));
        world.SetVelocity(high, new Vector3(0f, -speed, 0f));
        world.SetPosition(away, new Vector3(-4f, 5f, 0f));
        world.SetVelocity(away, BreakoutGame.Regulate(new Vector3(-0.3f, 1f, 0f), speed));
        float lowSquash = float.PositiveInfinity, highSquash = float.PositiveInfinity;
        int blocks = game.Blocks.Count;

        // They meet at y = 7.5 after (3 - 0.6) / 20 = 0.12 s; 0.4 s is enough to part again.
        Play.Run(game, g => BreakoutInput.TrackX(0f), 24, check: g =>
        {
            lowSquash = MathF.Min(lowSquash, g.World.GetPose(low).Stretch);
            highSquash = MathF.Min(highSquash, g.World.GetPose(high).Stretch);
        });

        Assert.That(world.GetMode(low), Is.EqualTo(BodyMode.FreeSpace));
        Assert.That(world.GetMode(high), Is.EqualTo(BodyMode.FreeSpace));
        Vector3 vLow = world.GetMotion(low).Velocity, vHigh = world.GetMotion(high).Velocity;
        Assert.That(vLow.X, Is.EqualTo(0f).Within(1e-3f));
        Assert.That(vLow.Y, Is.EqualTo(-speed).Within(1e-3f * speed), "the lower ball leaves with the upper one's velocity");
        Assert.That(vHigh.X, Is.EqualTo(0f).Within(1e-3f));
        Assert.That(vHigh.Y, Is.EqualTo(speed).Within(1e-3f * speed), "and the upper with the lower one's");
        Assert.That(world.GetPose(low).Center.Y, Is.LessThan(7.5f - Field.BallRadius));
        Assert.That(world.GetPose(high).Center.Y, Is.GreaterThan(7.5f + Field.BallRadius));
        Assert.That(lowSquash, Is.LessThan(0.8f), "the lower ball squashes against the upper");
        Assert.That(highSquash, Is.LessThan(0.8f), "and the upper against the lower");
        Assert.That(game.Stats.BallHits, Is.EqualTo(2), "one impact for each ball");
        Assert.That(game.Balls, Has.Count.EqualTo(3));
        Assert.That(game.Stats.BallsLost, Is.Zero);
        Assert.That(game.Lives, Is.EqualTo(game.Settings.Lives));
        Assert.That(game.Blocks, Has.Count.EqualTo(blocks), "a ball-ball impact breaks no block");
        Assert.That(game.State, Is.EqualTo(GameState.Playing));
    }

    [Test]
    public void CaughtCapsule_StartsNoBallInsideABallInPlay_WhenOneIsAtTheSpawnPoint()
    {
        BreakoutGame game = Play.SmallLevel(".........#");
        Play.Launch(game);
        BodyId ball = game.Balls[0];
        Vector3 rightSpawn = game.ServeBallPosition + new Vector3(0.45f, 0.05f, 0f);
        game.World.SetPosition(ball, rightSpawn + new Vector3(0.1f, 0.2f, 0f));
        game.DropCapsule(new Vector3(game.PaddlePosition.X, Field.PaddleTop + Field.CapsuleRadius + 0.01f, 0f));

        game.Update(Play.Dt, BreakoutInput.TrackX(0f));

        Assert.That(game.Stats.CapsulesCaught, Is.EqualTo(1));
        Assert.That(game.Stats.BallsAdded, Is.EqualTo(1), "only the left ball has room");
        Assert.That(game.Balls, Has.Count.EqualTo(2));
        float apart = Vector3.Distance(game.World.GetPose(game.Balls[0]).Center, game.World.GetPose(game.Balls[1]).Center);
        Assert.That(apart, Is.GreaterThan(2f * Field.BallRadius));
    }
}
