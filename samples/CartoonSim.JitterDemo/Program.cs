using System;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using CartoonSim.Rendering;
using SDL;

namespace CartoonSim.JitterDemo;

/// <summary>
/// Jitter2 bodies tumbling down stairs into a box, drawn with the cartoon pose CartoonSim computes on top of Jitter2.
/// <c>CartoonSim.JitterDemo</c> opens a window (R: rigid/cartoon, Space: restart, Esc: quit); <c>render --out FILE.png
/// [--strobe] [--rigid] [--drop] [--frames N] [--every K] [--bodies N] [--size WxH]</c> draws headlessly: the last frame,
/// or with <c>--strobe</c> a time-lapse of every K-th frame; <c>--drop</c> draws the one-ball drop instead of the stairs.
/// </summary>
public static class Program
{
    private const float Dt = 1f / 60f;

    public static int Main(string[] args)
    {
        try
        {
            return args.Length > 0 && args[0] == "render" ? Render(args[1..]) : Interactive(args);
        }
        catch (ArgumentException e)
        {
            Console.Error.WriteLine($"error: {e.Message}");
            Console.Error.WriteLine("usage: CartoonSim.JitterDemo [--bodies N] | render --out FILE.png [--strobe] [--rigid] [--drop] [--frames N (150)] [--every K (6)] [--bodies N (3)] [--size WxH (1000x600)]");
            return 2;
        }
    }

    private static int Render(string[] args)
    {
        string? outPath = null;
        bool strobe = false, rigid = false, drop = false;
        int frames = 150, every = 6, bodies = 3, width = 1000, height = 600;
        for (int i = 0; i < args.Length; i++)
        {
            switch (args[i])
            {
                case "--out": outPath = Value(args, ref i); break;
                case "--strobe": strobe = true; break;
                case "--rigid": rigid = true; break;
                case "--drop": drop = true; break;
                case "--frames": frames = Integer(args, ref i, 1, 100_000); break;
                case "--every": every = Integer(args, ref i, 1, 10_000); break;
                case "--bodies": bodies = Integer(args, ref i, 1, 64); break;
                case "--size":
                    string[] wh = Value(args, ref i).Split('x');
                    width = wh.Length == 2 ? int.Parse(wh[0], CultureInfo.InvariantCulture) : throw new ArgumentException("--size must be WxH.");
                    height = int.Parse(wh[1], CultureInfo.InvariantCulture);
                    break;
                default: throw new ArgumentException($"unknown option '{args[i]}'.");
            }
        }

        if (outPath is null)
        {
            throw new ArgumentException("render needs --out FILE.png.");
        }

        using GlHost host = GlHost.Create(new GlHostOptions { Headless = true, Width = width, Height = height, Samples = 4, Title = "CartoonSim Jitter2 demo" });
        using var scene = new StairsScene(bodies, 1, null, drop);
        using var drawing = new SceneDrawing(host.GL);
        var trail = new Strobe(capacity: frames / every + 1) { OldestOpacity = 0.35f };
        for (int f = 1; f <= frames; f++)
        {
            scene.Step(Dt);
            if (strobe && f % every == 0 && f < frames)
            {
                drawing.Record(scene, trail, rigid);
            }
        }

        host.BeginFrame();
        drawing.DrawFrame(scene, scene.Cartoon.Time, rigid, drop ? SceneDrawing.SideCamera() : SceneDrawing.ViewCamera(), strobe ? trail : null);
        PngWriter.Write(outPath, host.Capture());
        Console.WriteLine($"wrote {Path.GetFullPath(outPath)} ({(rigid ? "rigid" : "cartoon")}, {frames} frames{(strobe ? $", {trail.Count} strobe snapshots" : string.Empty)}, {width}x{height})");
        return 0;
    }

    private static int Interactive(string[] args)
    {
        int bodies = 9;
        for (int i = 0; i < args.Length; i++)
        {
            if (args[i] == "--bodies")
            {
                bodies = Integer(args, ref i, 1, 64);
            }
        }

        using GlHost host = GlHost.Create(GlHostOptions.FromArgs(args, new GlHostOptions { Title = "CartoonSim on Jitter2: R rigid/cartoon, Space restart", Width = 1200, Height = 720 }));
        using var drawing = new SceneDrawing(host.GL);
        var scene = new StairsScene(bodies);
        bool rigid = false;
        var clock = Stopwatch.StartNew();
        double accumulator = 0, last = 0;
        while (!host.QuitRequested)
        {
            foreach (SDL_Event e in host.PollEvents())
            {
                if (e.Type == SDL_EventType.SDL_EVENT_KEY_DOWN && !e.key.repeat)
                {
                    switch (e.key.key)
                    {
                        case SDL_Keycode.SDLK_R: rigid = !rigid; break;
                        case SDL_Keycode.SDLK_SPACE: scene.Dispose(); scene = new StairsScene(bodies, seed: Environment.TickCount); break;
                        case SDL_Keycode.SDLK_ESCAPE: return 0;
                    }
                }
            }

            double now = clock.Elapsed.TotalSeconds;
            accumulator = Math.Min(accumulator + now - last, 0.25);
            last = now;
            while (accumulator >= Dt)
            {
                scene.Step(Dt);
                accumulator -= Dt;
            }

            host.BeginFrame();
            drawing.DrawFrame(scene, scene.Cartoon.TimeAt((float)(accumulator / Dt)), rigid, SceneDrawing.ViewCamera(), null);
            host.Present();
        }

        scene.Dispose();
        return 0;
    }

    private static string Value(string[] args, ref int i) =>
        i + 1 < args.Length ? args[++i] : throw new ArgumentException($"option '{args[i]}' needs a value.");

    private static int Integer(string[] args, ref int i, int min, int max)
    {
        string name = args[i];
        string text = Value(args, ref i);
        return int.TryParse(text, NumberStyles.Integer, CultureInfo.InvariantCulture, out int v) && v >= min && v <= max
            ? v
            : throw new ArgumentException($"option '{name}' must be an integer in [{min}, {max}]; got '{text}'.");
    }
}
