using System;
using System.Globalization;
using System.IO;
using Microsoft.Xna.Framework.Graphics;

namespace CartoonSim.MonoGameSample;

/// <summary>
/// Runs the sample in a window, or with <c>--seconds T --screenshot out.png</c> steps the world to T seconds (fixed
/// steps, independent of the frame rate) and saves one frame (headless: set <c>SDL_VIDEODRIVER=offscreen</c>).
/// </summary>
public static class Program
{
    public static int Main(string[] args)
    {
        double seconds = -1;
        string? screenshot = null;
        for (int i = 0; i < args.Length; i++)
        {
            switch (args[i])
            {
                case "--seconds" when i + 1 < args.Length && double.TryParse(args[i + 1], NumberStyles.Float, CultureInfo.InvariantCulture, out seconds) && seconds >= 0 && seconds <= 600:
                    i++;
                    break;
                case "--screenshot" when i + 1 < args.Length:
                    screenshot = args[++i];
                    break;
                default:
                    Console.Error.WriteLine("usage: CartoonSim.MonoGameSample [--seconds T --screenshot out.png]  (T in [0, 600])");
                    return 2;
            }
        }

        if ((seconds >= 0) != (screenshot is not null))
        {
            Console.Error.WriteLine("--seconds and --screenshot go together");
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
        game.RunOneFrame();               // initialise (the first update may step the world by one frame)
        game.Cartoon.Enabled = false;     // no more real-time updates: step the world to exactly T instead
        FixedStepper stepper = game.Cartoon.Stepper;
        while (stepper.World.Time + (stepper.StepSeconds / 2) < seconds)
        {
            stepper.Advance(stepper.StepSeconds);
        }

        grab.Armed = true;
        game.RunOneFrame();

        using var texture = new Texture2D(game.GraphicsDevice, grab.Width, grab.Height);
        texture.SetData(grab.Pixels);
        using (FileStream file = File.Create(screenshot))
        {
            texture.SaveAsPng(file, grab.Width, grab.Height);
        }

        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{screenshot}: {grab.Width}x{grab.Height}, world time {game.Cartoon.World.Time:0.000} s"));
        return 0;
    }
}
