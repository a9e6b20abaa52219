using System.Collections.Generic;
using CartoonSim.Breakout.Game;
using NUnit.Framework;

namespace CartoonSim.Breakout.Tests;

/// <summary>Rewind (Backspace), headless: it restores the game and its world exactly as they were 3 s earlier, and play goes on as it went.</summary>
public sealed class RewindTests
{
    private sealed record Frame(double Time, ulong Hash, int Score, int Blocks, int Balls, float PaddleX);

    private static Frame Record(BreakoutGame g) => new(g.Time, g.World.ComputeStateHash(), g.Score, g.Blocks.Count, g.Balls.Count, g.PaddlePosition.X);

    private static BreakoutInput Track(BreakoutGame g) => BreakoutInput.TrackX(Play.PredictedX(g));

    [Test]
    public void Rewind_RestoresTheStateOfThreeSecondsAgo_AndPlayGoesOnAsItWent()
    {
        var game = new BreakoutGame();
        Play.Launch(game);
        var frames = new List<Frame>();
        for (int f = 0; f < 480; f++)
        {
            game.Update(Play.Dt, Track(game));
            frames.Add(Record(game));
        }

        Assert.That(game.Stats.BlocksBroken, Is.GreaterThan(0), "blocks broke during the run, so rewinding has something to undo");
        double before = game.Time;
        game.Update(Play.Dt, new BreakoutInput { RewindPressed = true });
        Assert.That(game.Time, Is.InRange(before - BreakoutGame.RewindSeconds - BreakoutGame.MomentInterval - 1e-9, before - BreakoutGame.RewindSeconds + 1e-9));
        int at = frames.FindIndex(fr => fr.Time == game.Time);
        Assert.That(at, Is.GreaterThanOrEqualTo(0), "the game is back at the end of a recorded frame");
        Assert.That(Record(game), Is.EqualTo(frames[at]), "world hash, score, blocks, balls and paddle as they were");

        // The same input from there gives the same frames, bit for bit.
        for (int f = at + 1; f < frames.Count; f++)
        {
            game.Update(Play.Dt, Track(game));
            Assert.That(Record(game), Is.EqualTo(frames[f]), $"frame {f} after the rewind");
        }
    }

    [Test]
    public void Rewind_GoesToTheOldestMoment_WhenLessThanThreeSecondsWerePlayed()
    {
        var game = new BreakoutGame();
        Play.Launch(game);
        Frame start = Record(game);
        for (int f = 0; f < 60; f++)
        {
            game.Update(Play.Dt, Track(game));
        }

        double oldest = game.OldestMomentTime;
        game.Update(Play.Dt, new BreakoutInput { RewindPressed = true });
        Assert.That(game.Time, Is.EqualTo(oldest));
        Assert.That(game.Time, Is.LessThanOrEqualTo(start.Time));
    }

    [Test]
    public void Rewind_DoesNothing_WhenNoMomentIsKept()
    {
        var game = new BreakoutGame();
        ulong hash = game.World.ComputeStateHash();
        Assert.That(game.Rewind(3.0), Is.False);
        Assert.That(game.World.ComputeStateHash(), Is.EqualTo(hash));
    }
}
