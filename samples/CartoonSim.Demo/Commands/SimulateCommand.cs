using System;
using System.Globalization;
using System.IO;
using System.Text;
using CartoonSim.Scenes;

namespace CartoonSim.Demo.Commands;

/// <summary>
/// <c>simulate</c>: steps a scene headlessly at a fixed frame rate and optionally writes a CSV trace. All arguments
/// and the scene are validated and the world is built before the first step; the trace is written to a temporary
/// file next to the target and moved into place only when the run succeeds.
/// </summary>
public sealed class SimulateCommand : ICommand
{
    /// <summary>Longest simulation accepted (s).</summary>
    public const double MaxSeconds = 86_400;

    /// <summary>Highest frame rate accepted (frames per second).</summary>
    public const int MaxFps = 10_000;

    /// <summary>Largest trace accepted (rows = frames x bodies).</summary>
    public const long MaxTraceRows = 50_000_000;

    /// <inheritdoc />
    public string Name => "simulate";

    /// <inheritdoc />
    public string Usage => "simulate --scene FILE [--seconds S (10)] [--fps F (60)] [--trace OUT.csv]";

    /// <inheritdoc />
    public string Summary => "Steps a scene file headlessly and writes one CSV row per body per frame (docs/scene-format.md).";

    /// <inheritdoc />
    public int Run(string[] args, TextWriter stdout, TextWriter stderr)
    {
        string scenePath;
        double seconds;
        int fps;
        string? tracePath;
        long frames;
        try
        {
            var options = new OptionSet(args, "--scene", "--seconds", "--fps", "--trace");
            scenePath = options.Required("--scene");
            seconds = options.Number("--seconds", 10, 0, MaxSeconds);
            if (!(seconds > 0))
            {
                throw new UsageException("option '--seconds' must be > 0.");
            }

            fps = options.Integer("--fps", 60, 1, MaxFps);
            tracePath = options.Optional("--trace");
            frames = (long)Math.Round(seconds * fps);
            if (frames < 1)
            {
                throw new UsageException($"--seconds {seconds.ToString(CultureInfo.InvariantCulture)} at --fps {fps} is less than one frame.");
            }
        }
        catch (UsageException ex)
        {
            stderr.WriteLine($"error: {ex.Message}");
            stderr.WriteLine($"usage: {Usage}");
            return ExitCodes.Usage;
        }

        int loaded = SceneFiles.TryBuild(scenePath, stderr, out _, out SceneInstance? built);
        if (loaded != ExitCodes.Ok)
        {
            return loaded;
        }

        SceneInstance instance = built!;
        int bodies = instance.Bodies.Count;
        if (tracePath is not null && frames * bodies > MaxTraceRows)
        {
            stderr.WriteLine($"error: the trace would have {frames * bodies} rows (limit {MaxTraceRows}); shorten --seconds, lower --fps or drop --trace.");
            return ExitCodes.Usage;
        }

        string? fullTrace = null;
        string? tempTrace = null;
        TraceWriter? trace = null;
        var counts = new long[Enum.GetValues<CartoonEventKind>().Length];
        try
        {
            if (tracePath is not null)
            {
                fullTrace = Path.GetFullPath(tracePath);
                Directory.CreateDirectory(Path.GetDirectoryName(fullTrace)!);
                tempTrace = fullTrace + ".tmp-" + Guid.NewGuid().ToString("N");
                trace = new TraceWriter(new StreamWriter(tempTrace, false, new UTF8Encoding(false), 1 << 16), instance.Bodies);
            }

            CartoonWorld world = instance.World;
            float dt = 1f / fps;
            for (long frame = 0; frame < frames; frame++)
            {
                world.Step(dt);
                foreach (ref readonly CartoonEvent e in world.Events)
                {
                    counts[(int)e.Kind]++;
                }

                trace?.WriteFrame(world);
            }

            trace?.Dispose();
            trace = null;
            if (tempTrace is not null)
            {
                File.Move(tempTrace, fullTrace!, overwrite: true);
                tempTrace = null;
            }
        }
        catch (Exception ex) when (ex is IOException or UnauthorizedAccessException or NotSupportedException or ArgumentException)
        {
            stderr.WriteLine($"error: simulation of {scenePath} failed: {ex.Message}");
            return ExitCodes.Failure;
        }
        finally
        {
            trace?.Dispose();
            if (tempTrace is not null && File.Exists(tempTrace))
            {
                File.Delete(tempTrace);
            }
        }

        SceneDef scene = instance.Scene;
        stdout.WriteLine($"scene '{scene.Name}' ({Path.GetFileName(scenePath)}): {bodies} bodies, {scene.Colliders.Count} colliders");
        stdout.WriteLine($"simulated {frames} frames at {fps} fps ({(frames / (double)fps).ToString("0.###", CultureInfo.InvariantCulture)} s)");
        var line = new StringBuilder("events:");
        foreach (CartoonEventKind kind in Enum.GetValues<CartoonEventKind>())
        {
            line.Append(' ').Append(CartoonEvent.TraceName(kind)).Append(' ').Append(counts[(int)kind].ToString(CultureInfo.InvariantCulture));
        }

        stdout.WriteLine(line.ToString());
        if (fullTrace is not null)
        {
            stdout.WriteLine($"trace: {fullTrace} ({frames * bodies} rows)");
        }

        return ExitCodes.Ok;
    }
}
