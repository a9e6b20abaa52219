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
        BenchScene scene = BenchScenes.BallInBox(BenchSizes.Parallel, seed: 2, restitution: 1f);
        WorldDef def = scene.World;
        def.WorkerCount = Workers;
        _world = new BenchScene(scene.Name, def, [.. scene.Bodies], [.. scene.Colliders]).CreateWorld();
        for (int k = 0; k < 60; k++)
        {
            _world.Step(BenchSizes.Dt);
        }
    }

    [Benchmark]
    public void Step() => _world.Step(BenchSizes.Dt);
}
