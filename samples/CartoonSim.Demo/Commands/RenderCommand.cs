using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using CartoonSim.Demo.Headless;
using CartoonSim.Rendering;
using CartoonSim.Scenes;

namespace CartoonSim.Demo.Commands;

/// <summary>
/// <c>render</c>: headless pictures of scene files. Without <c>--strobe</c> it writes one PNG per frame; with it, one
/// time-lapse PNG compositing sampled poses (every k frames and/or at impact, maximum squash and take-off).
/// Several comma-separated scenes are drawn side by side.
/// </summary>
public sealed class RenderCommand : ICommand
{
    /// <summary>Most frames one run writes.</summary>
    public const int MaxFrames = 100_000;

    private static readonly string[] s_flags = ["--strobe", "--events", "--no-floor"];

    /// <inheritdoc />
    public string Name => "render";

    /// <inheritdoc />
    public string Usage =>
        "render --scene FILE[,FILE2] --out DIR|FILE.png [--frames N (120)] [--fps F (60)] [--size WxH (800x500)] [--camera auto|side|perspective|top] [--msaa N (4)]\n" +
        "             [--strobe [--every K (8)] [--collision-every K] [--events] [--from S] [--to S] [--spread M] [--fade A (0.45)]] [--no-floor]";

    /// <inheritdoc />
    public string Summary => "Renders scene files headlessly: PNG frames into DIR, or with --strobe one time-lapse PNG (like the paper's figures).";

    /// <summary>Parses a WxH size.</summary>
    public static (int Width, int Height) ParseSize(string? text, (int, int) fallback)
    {
        if (text is null)
        {
            return fallback;
        }

        string[] parts = text.Split('x', 'X');
        if (parts.Length == 2
            && int.TryParse(parts[0], NumberStyles.Integer, CultureInfo.InvariantCulture, out int w)
            && int.TryParse(parts[1], NumberStyles.Integer, CultureInfo.InvariantCulture, out int h)
            && w is >= 16 and <= 8192 && h is >= 16 and <= 8192)
        {
            return (w, h);
        }

        throw new UsageException($"option '--size' must be WxH with each in [16, 8192]; got '{text}'.");
    }

    /// <summary>Parses a camera mode.</summary>
    public static CameraMode ParseCamera(string? text) => text switch
    {
        null or "auto" => CameraMode.Auto,
        "side" => CameraMode.Side,
        "perspective" => CameraMode.Perspective,
        "top" => CameraMode.Top,
        _ => throw new UsageException($"option '--camera' must be auto, side, perspective or top; got '{text}'."),
    };

    /// <summary>Creates the headless GL host, or writes why it cannot and returns null.</summary>
    public static GlHost? StartHeadless(int width, int height, int msaa, TextWriter stderr)
    {
        ArgumentNullException.ThrowIfNull(stderr);
        try
        {
            return GlHost.Create(new GlHostOptions { Headless = true, Width = width, Height = height, Samples = msaa, Title = "CartoonSim render" });
        }
        catch (Exception ex) when (ex is InvalidOperationException or DllNotFoundException or TypeInitializationException)
        {
            stderr.WriteLine($"error: cannot start headless OpenGL ({ex.Message}); see samples/CartoonSim.Rendering/SYSTEM-PACKAGES.txt for the Mesa packages.");
            return null;
        }
    }

    /// <inheritdoc />
    public int Run(string[] args, TextWriter stdout, TextWriter stderr)
    {
        string sceneList, outPath;
        int frames, fps, msaa;
        (int Width, int Height) size;
        CameraMode camera;
        bool strobe;
        StrobeOptions strobeOptions;
        bool noFloor;
        try
        {
            var o = new OptionSet(args, s_flags, "--scene", "--out", "--frames", "--fps", "--size", "--camera", "--msaa", "--every", "--collision-every", "--from", "--to", "--spread", "--fade");
            sceneList = o.Required("--scene");
            outPath = o.Required("--out");
            frames = o.Integer("--frames", 120, 1, MaxFrames);
            fps = o.Integer("--fps", 60, 1, 10_000);
            size = ParseSize(o.Optional("--size"), (800, 500));
            camera = ParseCamera(o.Optional("--camera"));
            msaa = o.Integer("--msaa", 4, 0, 16);
            strobe = o.Flag("--strobe");
            noFloor = o.Flag("--no-floor");
            strobeOptions = new StrobeOptions
            {
                Fps = fps,
                EveryFrames = o.Integer("--every", 8, 0, MaxFrames),
                CollisionEveryFrames = o.Integer("--collision-every", 0, 0, MaxFrames),
                AtEvents = o.Flag("--events"),
                From = o.Number("--from", 0, 0, 3600),
                To = o.Number("--to", frames / (double)fps, 0, 3600),
                Spread = (float)o.Number("--spread", 0, 0, 1000),
                OldestOpacity = (float)o.Number("--fade", 0.45, 0, 1),
            };
            if (!strobe && (o.Optional("--every") ?? o.Optional("--collision-every") ?? o.Optional("--from") ?? o.Optional("--to") ?? o.Optional("--spread") ?? o.Optional("--fade")) is not null)
            {
                throw new UsageException("--every, --collision-every, --from, --to, --spread and --fade need --strobe.");
            }

            if (strobe)
            {
                try
                {
                    strobeOptions.Validate();
                }
                catch (ArgumentException ex)
                {
                    throw new UsageException(ex.Message);
                }
            }
        }
        catch (UsageException ex)
        {
            stderr.WriteLine($"error: {ex.Message}");
            stderr.WriteLine($"usage: {Usage}");
            return ExitCodes.Usage;
        }

        int code = SceneFiles.TryLoad(sceneList, stderr, out List<(string Path, SceneDef Scene)> loaded);
        if (code != ExitCodes.Ok)
        {
            return code;
        }

        var scenes = loaded.ConvertAll(l => l.Scene);
        using GlHost? host = StartHeadless(size.Width, size.Height, msaa, stderr);
        if (host is null)
        {
            return ExitCodes.Failure;
        }

        try
        {
            using var pictures = new PictureRenderer(host) { DrawHalfSpaces = !noFloor };
            if (strobe)
            {
                string file = outPath.EndsWith(".png", StringComparison.OrdinalIgnoreCase)
                    ? outPath
                    : Path.Combine(outPath, string.Join('+', loaded.ConvertAll(l => Path.GetFileNameWithoutExtension(l.Path))) + "-strobe.png");
                StrobeResult result = pictures.RenderStrobe(scenes, strobeOptions, size.Width, size.Height, camera);
                PngWriter.Write(file, result.Image);
                stdout.WriteLine($"wrote {Path.GetFullPath(file)} ({result.Ghosts} ghosts, {size.Width}x{size.Height})");
            }
            else
            {
                Directory.CreateDirectory(outPath);
                pictures.RenderFrames(scenes, frames, fps, size.Width, size.Height, camera, (f, image) =>
                    PngWriter.Write(Path.Combine(outPath, $"frame_{f:D5}.png"), image));
                stdout.WriteLine($"wrote {frames} frames ({size.Width}x{size.Height}) to {Path.GetFullPath(outPath)}{Path.DirectorySeparatorChar}frame_NNNNN.png");
            }
        }
        catch (Exception ex) when (ex is IOException or UnauthorizedAccessException)
        {
            stderr.WriteLine($"error: render to '{outPath}' failed: {ex.Message}");
            return ExitCodes.Failure;
        }

        return ExitCodes.Ok;
    }
}
