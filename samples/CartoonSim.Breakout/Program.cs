using System;
using CartoonSim.Breakout.Game;

namespace CartoonSim.Breakout;

public static class Program
{
    public static int Main(string[] args)
    {
        var game = new BreakoutGame();
        var pilot = new Autopilot();
        for (int f = 0; f < 3600; f++)
        {
            game.Update(1f / 60f, pilot.Decide(game));
            if (f % 120 == 0)
            {
                Console.WriteLine($"{f} {game.State} L{game.LevelIndex} score {game.Score} lives {game.Lives} blocks {game.Blocks.Count} balls {game.Balls.Count} hits {game.Stats.PaddleHits} lost {game.Stats.BallsLost} caps {game.Stats.CapsulesCaught}");
            }
        }

        return args.Length;
    }
}
