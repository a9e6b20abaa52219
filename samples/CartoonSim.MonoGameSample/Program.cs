using System;
using System.Globalization;
using System.IO;
using Microsoft.Xna.Framework.Graphics;

namespace CartoonSim.MonoGameSample;

/// <summary>
/// Runs the sample in a window, or with <c>--frames N --screenshot out.png</c> renders N frames and saves the last one
/// (headless: set <c>SDL_VIDEODRIVER=offscreen</c>, as the tests do).
/// </summary>
public static class Program
{
    public static int Main(string[] args)
    {
        int frames = 0;
        string? screenshot = null;
        for (int i = 0; i < args.Length; i++)
        {
            switch (args[i])
            {
                case "--frames" when i + 1 < args.Length && int.TryParse(args[i + 1], NumberStyles.None, CultureInfo.InvariantCulture, out frames) && frames > 0:
                    i++;
                    break;
                case "--screenshot" when i + 1 < args.Length:
                    screenshot = args[++i];
                    break;
                default:
                    Console.Error.WriteLine("usage: CartoonSim.MonoGameSample [--frames N --screenshot out.png]");
                    return 2;
            }
        }

        if ((frames > 0) != (screenshot is not null))
        {
            Console.Error.WriteLine("--frames and --screenshot go together");
            return 2;
        }

        using var game = new BouncingBoxGame();
        if (screenshot is null)
        {
            game.Run();
            return 0;
        }

        var grab = new BackBufferGrab(game);
        game.Components.Add(grab);
        for (int f = 0; f < frames; f++)
        {
            grab.Armed = f == frames - 1;
            game.RunOneFrame();
        }

        using var texture = new Texture2D(game.GraphicsDevice, grab.Width, grab.Height);
        texture.SetData(grab.Pixels);
        using (FileStream file = File.Create(screenshot))
        {
            texture.SaveAsPng(file, grab.Width, grab.Height);
        }

        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{screenshot}: {grab.Width}x{grab.Height} after {frames} frames, world time {game.Cartoon.World.Time:0.000} s"));
        return 0;
    }
}
