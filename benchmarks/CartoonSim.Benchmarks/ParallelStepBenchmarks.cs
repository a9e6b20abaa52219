using CartoonSim.Scenes;
using BenchmarkDotNet.Attributes;
using CartoonSim.Benchmarks.Infrastructure;
using CartoonSim.Benchmarks.Scenes;

namespace CartoonSim.Benchmarks;

/// <summary>
/// 100,000 bodies bouncing in the closed box, one Step on 1 vs 2 threads (<see cref="WorldDef.WorkerCount"/>); the
/// single-threaded run is the baseline. Results are bit-identical (tests/CartoonSim.Tests/World/ParallelStepTests).
/// </summary>
[BenchmarkCategory("Parallel")]
public class ParallelStepBenchmarks
{
    private CartoonWorld _world = null!;

    [Params(1, 2)]
    public int Workers { get; set; }

    [GlobalSetup]
    public void Setup()
    {
        _world = BenchScenes.BallInBox(BenchSizes.Parallel, seed: 2, restitution: 1f).CreateWorld(workerCount: Workers).World;
        for (int k = 0; k < 60; k++)
        {
            _world.Step(BenchSizes.Dt);
        }
    }

    [Benchmark]
    public void Step() => _world.Step(BenchSizes.Dt);
}
