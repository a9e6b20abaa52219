using CartoonSim.Scenes;
using System.Collections.Generic;
using BenchmarkDotNet.Attributes;
using CartoonSim.Benchmarks.Infrastructure;
using CartoonSim.Benchmarks.Scenes;

namespace CartoonSim.Benchmarks;

/// <summary>N bodies in ballistic flight with no collider: the cost of the free-space model alone (one Step at 60 Hz).</summary>
[BenchmarkCategory("FreeFlight")]
public class FreeFlightBenchmarks
{
    private CartoonWorld _world = null!;

    [ParamsSource(nameof(Sizes))]
    public int N { get; set; }

    public static IEnumerable<int> Sizes => BenchSizes.FreeFlight;

    [GlobalSetup]
    public void Setup()
    {
        _world = BenchScenes.FreeFlight(N, seed: 1).CreateWorld().World;
        _world.Step(BenchSizes.Dt);
    }

    [Benchmark]
    public void Step() => _world.Step(BenchSizes.Dt);
}
