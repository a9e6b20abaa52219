using System;
using System.Diagnostics;
using System.IO;
using CartoonSim.Breakout.Game;
using CartoonSim.Breakout.View;
using CartoonSim.Rendering;

namespace CartoonSim.Breakout;

public static class Program
{
    public static int Main(string[] args)
    {
        BreakoutOptions options;
        try
        {
            options = BreakoutOptions.Parse(args);
        }
        catch (FormatException e)
        {
            Console.Error.WriteLine("breakout: " + e.Message);
            Console.Error.WriteLine(BreakoutOptions.Usage);
            return 2;
        }

        if (options.Help)
        {
            Console.WriteLine(BreakoutOptions.Usage);
            return 0;
        }

        if (options.Level > Level.Campaign.Count)
        {
            Console.Error.WriteLine($"breakout: --level must be 1..{Level.Campaign.Count}");
            return 2;
        }

        using GlHost host = GlHost.Create(options.Host);
        var game = new BreakoutGame(new BreakoutSettings { Seed = options.Seed, StartLevel = options.Level - 1 });
        if (host.IsHeadless)
        {
            if (!options.Render)
            {
                Console.WriteLine("breakout: no display; rendering headless with the autopilot (see `render --help`)");
                options = options with { Render = true, Autoplay = true };
            }

            return RenderHeadless(host, game, options, Console.Out);
        }

        return WindowedPlay.Run(host, game, options);
    }

    /// <summary>The `render` command: frames or one strobe image as PNG files.</summary>
    public static int RenderHeadless(GlHost host, BreakoutGame game, BreakoutOptions options, TextWriter log)
    {
        ArgumentNullException.ThrowIfNull(host);
        ArgumentNullException.ThrowIfNull(options);
        ArgumentNullException.ThrowIfNull(log);
        int frames = options.FrameCount;
        var clock = Stopwatch.StartNew();
        if (options.Strobe)
        {
            string path = options.Out.EndsWith(".png", StringComparison.OrdinalIgnoreCase) ? options.Out : Path.Combine(options.Out, "strobe.png");
            (Image image, int ghosts) = BreakoutStrobe.Render(host, game, frames, options.Autoplay);
            PngWriter.Write(path, image);
            log.WriteLine($"wrote {path} ({frames} frames, {ghosts} ghosts, score {game.Score}, {game.Blocks.Count} blocks left)");
            return 0;
        }

        using var session = new RenderSession(host, game, options.Autoplay);
        Directory.CreateDirectory(options.Out);
        int written = 0;
        for (int f = 0; f < frames; f++)
        {
            session.Step();
            if (f % options.Every == 0 || f == frames - 1)
            {
                PngWriter.Write(Path.Combine(options.Out, $"frame_{f:D5}.png"), session.Render());
                written++;
            }
        }

        log.WriteLine($"wrote {written} frames to {options.Out} in {clock.Elapsed.TotalSeconds:F1} s ({host.VideoDriver}, {host.GlRenderer}); " +
            $"state {game.State}, level {game.LevelIndex + 1}, score {game.Score}, lives {game.Lives}, {game.Blocks.Count} blocks left");
        return 0;
    }
}
