using CartoonSim.Scenes;
using System;
using System.Collections.Generic;
using System.Diagnostics;
using BenchmarkDotNet.Attributes;
using CartoonSim.Benchmarks.Infrastructure;
using CartoonSim.Benchmarks.Scenes;

namespace CartoonSim.Benchmarks;

/// <summary>
/// Balls bouncing in a 2D breakout field of static box blocks (never removed): how Step scales with the number of
/// static colliders (box colliders: GJK narrow phase in a dynamic AABB tree). Every call replays the same stretch of
/// play, <see cref="StepsPerCall"/> steps (10 s) from the state after the first step (restored from a snapshot), and
/// BenchmarkDotNet reports the time per step: one ball's step costs under a microsecond in open space and up to a few
/// milliseconds when it meets a block, so timing whatever stretch the iterations happened to reach (the ball never
/// stops) measured where the ball was during the run rather than the field (29.1 us at 100 blocks in one run, 1.6 us
/// in the next, on the same motion).
/// </summary>
[BenchmarkCategory("Breakout")]
public class BreakoutBenchmarks
{
    /// <summary>Steps of one replayed stretch (10 s of play at 1/60 s).</summary>
    public const int StepsPerCall = 600;

    private CartoonWorld _world = null!;
    private byte[] _start = null!;
    private int _length;

    [ParamsSource(nameof(Cases))]
    public BreakoutCase Case { get; set; } = null!;

    public static IEnumerable<BreakoutCase> Cases => BenchSizes.Breakout;

    [GlobalSetup]
    public void Setup()
    {
        _world = BenchScenes.BreakoutField(Case.Balls, Case.Blocks, seed: 3).CreateWorld().World;
        _world.Step(BenchSizes.Dt);
        _start = new byte[_world.GetSnapshotSize()];
        _length = _world.WriteSnapshot(_start);
        // What the stretch holds, and what the restore at the start of each call costs beside it (both printed).
        int impacts = 0;
        var clock = Stopwatch.StartNew();
        for (int k = 0; k < StepsPerCall; k++)
        {
            _world.Step(BenchSizes.Dt);
            foreach (CartoonEvent e in _world.Events)
            {
                impacts += e.Kind == CartoonEventKind.Impact ? 1 : 0;
            }
        }

        double steps = clock.Elapsed.TotalMilliseconds;
        double restore = double.PositiveInfinity;
        for (int k = 0; k < 5; k++)
        {
            // (The fastest of a few: the first includes the restore's JIT.)
            clock.Restart();
            _world.Restore(_start.AsSpan(0, _length));
            restore = Math.Min(restore, clock.Elapsed.TotalMilliseconds);
        }

        Console.WriteLine(FormattableString.Invariant($"// Breakout {Case}: each call replays {StepsPerCall} steps ({impacts} impacts, {steps:0.0} ms untimed first pass) after a restore of {_length} bytes ({restore:0.000} ms)"));
    }

    [Benchmark(OperationsPerInvoke = StepsPerCall)]
    public void Step()
    {
        _world.Restore(_start.AsSpan(0, _length));
        for (int k = 0; k < StepsPerCall; k++)
        {
            _world.Step(BenchSizes.Dt);
        }
    }
}
