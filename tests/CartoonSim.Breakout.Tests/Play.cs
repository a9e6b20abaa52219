using System;
using CartoonSim.Breakout.Game;

namespace CartoonSim.Breakout.Tests;

/// <summary>Drives a game at 60 Hz without GL.</summary>
internal static class Play
{
    public const float Dt = 1f / 60f;

    /// <summary>Runs up to <paramref name="maxFrames"/> frames of <paramref name="input"/>, calling <paramref name="check"/> after each; stops early when <paramref name="until"/> holds. Returns the frames run.</summary>
    public static int Run(BreakoutGame game, Func<BreakoutGame, BreakoutInput> input, int maxFrames, Func<BreakoutGame, bool>? until = null, Action<BreakoutGame>? check = null)
    {
        for (int f = 1; f <= maxFrames; f++)
        {
            game.Update(Dt, input(game));
            check?.Invoke(game);
            if (until?.Invoke(game) == true)
            {
                return f;
            }
        }

        return maxFrames;
    }

    public static int Autoplay(BreakoutGame game, int maxFrames, Func<BreakoutGame, bool>? until = null, Action<BreakoutGame>? check = null)
    {
        var pilot = new Autopilot(game.Settings.Seed);
        return Run(game, pilot.Decide, maxFrames, until, check);
    }

    public static void Launch(BreakoutGame game)
    {
        game.Update(Dt, new BreakoutInput { LaunchPressed = true });
        if (game.State != GameState.Playing)
        {
            throw new InvalidOperationException($"launch failed: {game.State}");
        }
    }

    /// <summary>Where the lowest-arriving ball will reach paddle height (x), or the paddle's x when none.</summary>
    public static float PredictedX(BreakoutGame game)
    {
        float best = float.PositiveInfinity, x = game.PaddlePosition.X;
        foreach (BodyId ball in game.Balls)
        {
            BodyMotion m = game.World.GetMotion(ball);
            (float t, float px) = Autopilot.PredictArrival(m.Center, m.Velocity);
            if (t < best)
            {
                best = t;
                x = px;
            }
        }

        return x;
    }

    public static BreakoutGame SmallLevel(params string[] rows) =>
        new(new BreakoutSettings { Levels = [new Level("test", 10f, rows)] });
}
