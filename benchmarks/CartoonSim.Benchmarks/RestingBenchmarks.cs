using CartoonSim.Scenes;
using System;
using System.Collections.Generic;
using BenchmarkDotNet.Attributes;
using CartoonSim.Benchmarks.Infrastructure;

namespace CartoonSim.Benchmarks;

/// <summary>
/// N bodies at rest on a static floor: the library's floor drop with its own styles (rest speeds above 0), stepped
/// 30 s in setup, by when every body has settled; then Step is timed. What a settled scene costs per body, to set
/// against a free one (free flight, same run).
/// </summary>
[BenchmarkCategory("Resting")]
public class RestingBenchmarks
{
    /// <summary>Steps of the setup: 30 s, after which every body of the floor drop rests.</summary>
    public const int SettleSteps = 1800;

    private CartoonWorld _world = null!;

    [ParamsSource(nameof(Sizes))]
    public int N { get; set; }

    public static IEnumerable<int> Sizes => BenchSizes.Resting;

    [GlobalSetup]
    public void Setup()
    {
        _world = SceneLibrary.FloorDrop(N, seed: 4).CreateWorld().World;
        for (int k = 0; k < SettleSteps; k++)
        {
            _world.Step(BenchSizes.Dt);
        }

        Console.WriteLine($"// Resting N={N}: after {SettleSteps} steps {SteadyState.Describe(_world, float.PositiveInfinity)}");
    }

    [GlobalCleanup]
    public void Cleanup() => Console.WriteLine($"// Resting N={N} at cleanup: {SteadyState.Describe(_world, float.PositiveInfinity)}");

    [Benchmark]
    public void Step() => _world.Step(BenchSizes.Dt);
}
