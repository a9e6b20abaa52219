using System;
using System.Globalization;
using System.IO;
using System.Text;
using CartoonSim.Scenes;

namespace CartoonSim.Demo.Commands;

/// <summary>
/// <c>simulate</c>: steps a scene headlessly at a fixed step (<c>--fps</c> or <c>--dt</c>, with optional
/// <c>--hitch</c> steps) and optionally writes a CSV trace and a CSV of events. All arguments and the scene are
/// validated and the world is built before the first step; each output is written to a temporary file next to its
/// target and moved into place only when the run succeeds. Kinematic scripts in the scene play before every step.
/// Replay: <c>--save-at T --snapshot FILE</c> also writes the world's snapshot (docs/snapshot-format.md) as soon as the
/// run reaches T seconds; <c>--from FILE</c> restores such a snapshot into the scene's world and runs the rest of the same
/// plan from its frame, so the trace it writes is the tail of the uninterrupted run's, row for row.
/// </summary>
public sealed class SimulateCommand : ICommand
{
    /// <summary>Longest simulation accepted (s).</summary>
    public const double MaxSeconds = 86_400;

    /// <summary>Highest frame rate accepted (frames per second).</summary>
    public const int MaxFps = 10_000;

    /// <summary>Largest trace accepted (rows = frames x bodies); also the most rows an events file may reach.</summary>
    public const long MaxTraceRows = 50_000_000;

    /// <inheritdoc />
    public string Name => "simulate";

    /// <inheritdoc />
    public string Usage => "simulate --scene FILE [--seconds S (10)] [--fps F (60) | --dt SECONDS] [--hitch AT:DT[,AT:DT...]] [--trace OUT.csv] [--events EVENTS.csv] [--save-at T --snapshot FILE] [--from FILE]";

    /// <inheritdoc />
    public string Summary => "Steps a scene file headlessly and writes one CSV row per body per frame, and one per event (docs/scene-format.md).";

    /// <inheritdoc />
    public int Run(string[] args, TextWriter stdout, TextWriter stderr)
    {
        string scenePath;
        int fps;
        bool byDt;
        StepPlan plan;
        string? tracePath;
        string? eventsPath;
        double? saveAt;
        string? snapshotPath;
        string? fromPath;
        try
        {
            var options = new OptionSet(args, "--scene", "--seconds", "--fps", "--dt", "--hitch", "--trace", "--events", "--save-at", "--snapshot", "--from");
            scenePath = options.Required("--scene");
            double seconds = options.Number("--seconds", 10, 0, MaxSeconds);
            if (!(seconds > 0))
            {
                throw new UsageException("option '--seconds' must be > 0.");
            }

            byDt = options.Optional("--dt") is not null;
            if (byDt && options.Optional("--fps") is not null)
            {
                throw new UsageException("give --fps or --dt, not both (--dt SECONDS is the step; --fps F means --dt 1/F).");
            }

            fps = options.Integer("--fps", 60, 1, MaxFps);
            float dt = byDt ? StepSeconds(options.Optional("--dt")!, "--dt") : 1f / fps;
            Hitch[] hitches = options.Optional("--hitch") is string h ? ParseHitches(h) : [];
            tracePath = options.Optional("--trace");
            eventsPath = options.Optional("--events");
            if (tracePath is not null && eventsPath is not null && Path.GetFullPath(tracePath) == Path.GetFullPath(eventsPath))
            {
                throw new UsageException("--trace and --events must be different files.");
            }

            if (!byDt && hitches.Length == 0 && Math.Round(seconds * fps) < 1)
            {
                throw new UsageException($"--seconds {seconds.ToString(CultureInfo.InvariantCulture)} at --fps {fps} is less than one frame.");
            }

            plan = StepPlan.Create(seconds, dt, hitches, byDt ? 0 : fps);
            snapshotPath = options.Optional("--snapshot");
            fromPath = options.Optional("--from");
            saveAt = options.Optional("--save-at") is not null ? options.Number("--save-at", 0, 0, seconds) : null;
            if ((saveAt is null) != (snapshotPath is null))
            {
                throw new UsageException("--save-at T and --snapshot FILE go together (the snapshot is written when the run reaches T seconds).");
            }

            if (snapshotPath is not null && fromPath is not null && Path.GetFullPath(snapshotPath) == Path.GetFullPath(fromPath))
            {
                throw new UsageException("--snapshot and --from must be different files.");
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
        long firstFrame = 0;
        if (fromPath is not null)
        {
            try
            {
                instance.World.Restore(File.ReadAllBytes(fromPath));
            }
            catch (Exception ex) when (ex is IOException or UnauthorizedAccessException or FormatException)
            {
                stderr.WriteLine($"error: --from {fromPath}: {ex.Message}");
                return ExitCodes.Failure;
            }

            firstFrame = instance.World.StepCount;
            if (firstFrame > plan.StepCount)
            {
                stderr.WriteLine($"error: --from {fromPath} is at frame {firstFrame}, past the run's last ({plan.StepCount}); give the options of the run that saved it.");
                return ExitCodes.Usage;
            }
        }

        long frames = plan.StepCount;
        int bodies = instance.Bodies.Count;
        if (tracePath is not null && (frames - firstFrame) * bodies > MaxTraceRows)
        {
            stderr.WriteLine($"error: the trace would have {frames * bodies} rows (limit {MaxTraceRows}); shorten --seconds, lower --fps or drop --trace.");
            return ExitCodes.Usage;
        }

        var trace = new AtomicCsv(tracePath);
        var events = new AtomicCsv(eventsPath);
        var snapshot = new AtomicCsv(snapshotPath);
        TraceWriter? traceWriter = null;
        EventWriter? eventWriter = null;
        var counts = new long[Enum.GetValues<CartoonEventKind>().Length];
        try
        {
            if (trace.Temp is string traceTemp)
            {
                traceWriter = new TraceWriter(AtomicCsv.Open(traceTemp), instance.Bodies);
            }

            if (events.Temp is string eventsTemp)
            {
                eventWriter = new EventWriter(AtomicCsv.Open(eventsTemp), instance);
            }

            CartoonWorld world = instance.World;
            bool saved = saveAt is null;
            for (long frame = firstFrame; frame <= frames; frame++)
            {
                if (!saved && world.Time >= saveAt!.Value - 1e-9)
                {
                    Directory.CreateDirectory(Path.GetDirectoryName(snapshot.Temp!)!);
                    File.WriteAllBytes(snapshot.Temp!, Snapshot(world));
                    saved = true;
                    stdout.WriteLine($"snapshot: {snapshot.Target} (frame {world.StepCount}, {world.Time.ToString("0.######", CultureInfo.InvariantCulture)} s)");
                }

                if (frame == frames)
                {
                    break;
                }

                instance.Step(plan.StepLength(frame));
                foreach (ref readonly CartoonEvent e in world.Events)
                {
                    counts[(int)e.Kind]++;
                }

                traceWriter?.WriteFrame(world);
                eventWriter?.WriteEvents(world);
                if (eventWriter is not null && eventWriter.RowCount > MaxTraceRows)
                {
                    stderr.WriteLine($"error: the events file passed {MaxTraceRows} rows at {world.Time.ToString("0.###", CultureInfo.InvariantCulture)} s; shorten --seconds or drop --events.");
                    return ExitCodes.Failure;
                }
            }

            traceWriter?.Dispose();
            traceWriter = null;
            eventWriter?.Dispose();
            eventWriter = null;
            if (!saved)
            {
                stderr.WriteLine($"error: the run ended at {world.Time.ToString("0.###", CultureInfo.InvariantCulture)} s before --save-at {saveAt!.Value.ToString(CultureInfo.InvariantCulture)}.");
                return ExitCodes.Failure;
            }

            trace.Commit();
            events.Commit();
            snapshot.Commit();
        }
        catch (Exception ex) when (ex is IOException or UnauthorizedAccessException or NotSupportedException or ArgumentException)
        {
            stderr.WriteLine($"error: simulation of {scenePath} failed: {ex.Message}");
            return ExitCodes.Failure;
        }
        finally
        {
            traceWriter?.Dispose();
            eventWriter?.Dispose();
            trace.Discard();
            events.Discard();
            snapshot.Discard();
        }

        SceneDef scene = instance.Scene;
        stdout.WriteLine($"scene '{scene.Name}' ({Path.GetFileName(scenePath)}): {bodies} bodies, {scene.Colliders.Count} colliders");
        string simulated = instance.World.Time.ToString("0.###", CultureInfo.InvariantCulture);
        if (fromPath is not null)
        {
            stdout.WriteLine($"resumed from {fromPath} at frame {firstFrame}");
        }

        if (!byDt && plan.Hitches.Count == 0)
        {
            stdout.WriteLine($"simulated {frames} frames at {fps} fps ({(frames / (double)fps).ToString("0.###", CultureInfo.InvariantCulture)} s)");
        }
        else
        {
            string hitchText = plan.Hitches.Count == 0 ? "" : $", {plan.Hitches.Count} hitch step{(plan.Hitches.Count == 1 ? "" : "s")}";
            stdout.WriteLine($"simulated {frames} frames of {plan.Dt.ToString("R", CultureInfo.InvariantCulture)} s ({simulated} s{hitchText})");
        }

        var line = new StringBuilder("events:");
        foreach (CartoonEventKind kind in Enum.GetValues<CartoonEventKind>())
        {
            line.Append(' ').Append(TraceWriter.EventName(kind)).Append(' ').Append(counts[(int)kind].ToString(CultureInfo.InvariantCulture));
        }

        stdout.WriteLine(line.ToString());
        if (trace.Target is not null)
        {
            stdout.WriteLine($"trace: {trace.Target} ({(frames - firstFrame) * bodies} rows)");
        }

        if (events.Target is not null)
        {
            long rows = 0;
            foreach (long c in counts)
            {
                rows += c;
            }

            stdout.WriteLine($"events: {events.Target} ({rows} rows)");
        }

        return ExitCodes.Ok;
    }

    /// <summary>The world's snapshot as a new array (once per run: allocation does not matter here).</summary>
    private static byte[] Snapshot(CartoonWorld world)
    {
        byte[] bytes = new byte[world.GetSnapshotSize()];
        world.WriteSnapshot(bytes);
        return bytes;
    }

    /// <summary>A step length in (0, <see cref="CartoonWorld.MaxStepSeconds"/>] seconds, as the float the world steps by.</summary>
    private static float StepSeconds(string text, string option)
    {
        if (!double.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out double value) || !((float)value > 0f) || !(value <= CartoonWorld.MaxStepSeconds))
        {
            throw new UsageException($"option '{option}' must be a number of seconds in (0, {CartoonWorld.MaxStepSeconds.ToString(CultureInfo.InvariantCulture)}]; got '{text}'.");
        }

        return (float)value;
    }

    /// <summary>Parses <c>AT:DT[,AT:DT...]</c>: AT in [0, <see cref="MaxSeconds"/>] increasing, DT a step length.</summary>
    private static Hitch[] ParseHitches(string text)
    {
        string[] parts = text.Split(',');
        var hitches = new Hitch[parts.Length];
        for (int i = 0; i < parts.Length; i++)
        {
            string[] pair = parts[i].Split(':');
            if (pair.Length != 2 || !double.TryParse(pair[0], NumberStyles.Float, CultureInfo.InvariantCulture, out double at) || !(at >= 0) || !(at <= MaxSeconds))
            {
                throw new UsageException($"option '--hitch' must be AT:DT[,AT:DT...] with AT in [0, {MaxSeconds.ToString(CultureInfo.InvariantCulture)}] and DT in (0, {CartoonWorld.MaxStepSeconds.ToString(CultureInfo.InvariantCulture)}] seconds; got '{parts[i]}'.");
            }

            float dt = StepSeconds(pair[1], "--hitch");
            if (i > 0 && !(at > hitches[i - 1].At))
            {
                throw new UsageException($"option '--hitch' must list its hitches in increasing time order; {parts[i]} follows {parts[i - 1]}.");
            }

            hitches[i] = new Hitch(at, dt);
        }

        return hitches;
    }
}
