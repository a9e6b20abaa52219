using System;
using System.Collections.Generic;
using BenchmarkDotNet.Attributes;
using CartoonSim.Benchmarks.Infrastructure;
using CartoonSim.Benchmarks.Scenes;

namespace CartoonSim.Benchmarks;

/// <summary>
/// Snapshot cost (issue 13, goal ≤ 1 ms and 0 B at 10k bodies): writing the complete state of N balls in a box (two
/// seconds in, so bodies fly, collide, slide and rest) into a reused span, restoring it into the same world (what
/// rollback does), and hashing it. Restore here includes the full validation pass and the checksum.
/// </summary>
[BenchmarkCategory("Snapshot")]
public class SnapshotBenchmarks
{
    private CartoonWorld _world = null!;
    private byte[] _buffer = null!;
    private int _length;

    [ParamsSource(nameof(Sizes))]
    public int N { get; set; }

    public static IEnumerable<int> Sizes => BenchSizes.Smoke ? new[] { 100 } : new[] { 1_000, 10_000 };

    [GlobalSetup]
    public void Setup()
    {
        _world = BenchScenes.BallInBox(N, seed: 1, restitution: 0.6f).CreateWorld().World;
        for (int k = 0; k < 120; k++)
        {
            _world.Step(BenchSizes.Dt);
        }

        _buffer = new byte[_world.GetSnapshotSize()];
        _length = _world.WriteSnapshot(_buffer);
        Console.WriteLine($"// Snapshot N={N}: {_length} bytes ({_length / (double)N:F0} per body)");
    }

    [Benchmark(Description = "WriteSnapshot(span)")]
    public int Write() => _world.WriteSnapshot(_buffer);

    [Benchmark(Description = "Restore(span)")]
    public void Restore() => _world.Restore(_buffer.AsSpan(0, _length));

    [Benchmark(Description = "ComputeStateHash")]
    public ulong Hash() => _world.ComputeStateHash();
}
