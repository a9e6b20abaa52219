using System;
using System.Globalization;
using CartoonSim.Rendering;

namespace CartoonSim.Breakout;

/// <summary>Command line of the Breakout sample (see <see cref="Usage"/>).</summary>
public sealed record BreakoutOptions
{
    public const string Usage = """
        usage: breakout [play] [--autoplay] [--frames N] [--seed S] [--level L] [--windowed|--headless] [--size WxH] [--msaa N]
               breakout render [--frames N] [--out DIR] [--every K] [--autoplay] [--strobe] [--seed S] [--level L] [--size WxH]

          play      (default) play in a window: mouse or arrows/A,D move the paddle, space/click launches,
                    P or Esc pauses, R restarts, Backspace rewinds 3 s. Without a display this renders headless
                    like `render --autoplay`.
          render    headless: step N frames at 60 Hz and write every K-th frame as DIR/frame_NNNNN.png
          --autoplay  the computer plays (the paddle tracks the ball's predicted x)
          --strobe    write one time-lapse image DIR/strobe.png (ball ghosts over the field, paper Figure 8);
                      --out may name the .png file itself
          --frames N  frames to run (render default 600; play: 0 = until the window closes)
          --level L   start at level L (1..3)
        """;

    public bool Render { get; init; }

    public bool Autoplay { get; init; }

    public bool Strobe { get; init; }

    public int Frames { get; init; } = -1;

    public string Out { get; init; } = "breakout-frames";

    public int Every { get; init; } = 1;

    public int Seed { get; init; } = 1;

    /// <summary>Level to start at, 1-based.</summary>
    public int Level { get; init; } = 1;

    public bool Help { get; init; }

    public GlHostOptions Host { get; init; } = new();

    /// <summary>Frames to run, with the command's default applied.</summary>
    public int FrameCount => Frames >= 0 ? Frames : Render ? 600 : 0;

    public static BreakoutOptions Parse(string[] args)
    {
        ArgumentNullException.ThrowIfNull(args);
        var o = new BreakoutOptions();
        int start = 0;
        if (args.Length > 0 && !args[0].StartsWith('-'))
        {
            o = args[0] switch
            {
                "render" => o with { Render = true },
                "play" => o,
                _ => throw new FormatException($"unknown command '{args[0]}'"),
            };
            start = 1;
        }

        for (int i = start; i < args.Length; i++)
        {
            string a = args[i];
            switch (a)
            {
                case "--autoplay": o = o with { Autoplay = true }; break;
                case "--strobe": o = o with { Strobe = true }; break;
                case "--frames": o = o with { Frames = Int(args, ++i, a, 0) }; break;
                case "--every": o = o with { Every = Int(args, ++i, a, 1) }; break;
                case "--seed": o = o with { Seed = Int(args, ++i, a, int.MinValue) }; break;
                case "--level": o = o with { Level = Int(args, ++i, a, 1) }; break;
                case "--out": o = o with { Out = Value(args, ++i, a) }; break;
                case "--help" or "-h": o = o with { Help = true }; break;
                case "--headless" or "--windowed": break;
                case "--size" or "--msaa": Value(args, ++i, a); break;
                default: throw new FormatException($"unknown option '{a}'");
            }
        }

        GlHostOptions defaults = new() { Title = "CartoonSim Breakout", Width = 640, Height = 800, Headless = o.Render ? true : null };
        return o with { Host = GlHostOptions.FromArgs(args, defaults) };
    }

    private static string Value(string[] args, int i, string name) =>
        i < args.Length ? args[i] : throw new FormatException($"{name} needs a value");

    private static int Int(string[] args, int i, string name, int min)
    {
        string v = Value(args, i, name);
        if (!int.TryParse(v, NumberStyles.Integer, CultureInfo.InvariantCulture, out int n) || n < min)
        {
            throw new FormatException($"{name} must be an integer >= {min}, got '{v}'");
        }

        return n;
    }
}
