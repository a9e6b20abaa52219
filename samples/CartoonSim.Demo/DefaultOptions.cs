using CartoonSim.Demo.Commands;
using CartoonSim.Rendering;

namespace CartoonSim.Demo;

/// <summary>Options of the main command (no command name).</summary>
public sealed record DefaultOptions
{
    /// <summary>The usage text.</summary>
    public const string Usage = "--headless | --windowed] [--scene FILE|NAME[,FILE2] (figure1)] [--out FILE.png (out/NAME-strobe.png)] [--size WxH] [--frames N --screenshot FILE.png";

    private static readonly string[] s_flags = ["--headless", "--windowed"];

    /// <summary>Run the interactive demo (a display was found, --windowed, or --screenshot), rather than render a strobe picture.</summary>
    public bool Interactive { get; init; }

    /// <summary>--windowed was given: a window or an error, never the headless fallback of auto-detection.</summary>
    public bool Windowed { get; init; }

    /// <summary>Interactive: close after this many frames (for scripted checks, e.g. under Xvfb).</summary>
    public int? QuitAfterFrames { get; init; }

    /// <summary>
    /// Interactive: save the last frame (scene and panel) here before closing (needs --frames). Without a display the
    /// interactive demo then runs offscreen, one 1/60 s step per frame.
    /// </summary>
    public string? Screenshot { get; init; }

    /// <summary>Scene to start with (a path or a shipped scene name); null = Figure 1.</summary>
    public string? Scene { get; init; }

    /// <summary>Where the headless picture goes; null = out/NAME-strobe.png.</summary>
    public string? Out { get; init; }

    /// <summary>Window or picture size; null = the default of the mode.</summary>
    public (int Width, int Height)? Size { get; init; }

    /// <summary>Parses the main command's arguments.</summary>
    /// <exception cref="UsageException">The command line is malformed.</exception>
    public static DefaultOptions Parse(string[] args)
    {
        var o = new OptionSet(args, s_flags, "--scene", "--out", "--size", "--frames", "--screenshot");
        bool headless = o.Flag("--headless"), windowed = o.Flag("--windowed");
        if (headless && windowed)
        {
            throw new UsageException("--headless and --windowed exclude each other.");
        }

        string? size = o.Optional("--size");
        string? screenshot = o.Optional("--screenshot");
        if (screenshot is not null && o.Optional("--frames") is null)
        {
            throw new UsageException("--screenshot needs --frames N (the frame to capture).");
        }

        if (screenshot is not null && headless)
        {
            throw new UsageException("--screenshot captures the interactive demo; --headless renders the strobe picture instead (use --out).");
        }

        return new DefaultOptions
        {
            Interactive = windowed || (!headless && (screenshot is not null || GlHost.HasDisplay())),
            Windowed = windowed,
            QuitAfterFrames = o.Optional("--frames") is null ? null : o.Integer("--frames", 1, 1, int.MaxValue),
            Screenshot = screenshot,
            Scene = o.Optional("--scene"),
            Out = o.Optional("--out"),
            Size = size is null ? null : RenderCommand.ParseSize(size, (0, 0)),
        };
    }
}
