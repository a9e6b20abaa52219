using System.Collections.Generic;
using BenchmarkDotNet.Attributes;
using CartoonSim.Benchmarks.Infrastructure;
using CartoonSim.Benchmarks.Scenes;
using CartoonSim.Scenes;

namespace CartoonSim.Benchmarks;

/// <summary>
/// 100,000 bodies, one Step on 1 thread (the baseline) and on 2 (<see cref="WorldDef.WorkerCount"/>), so the Ratio
/// column is the parallel speed-up inverted: bouncing in the closed box (many of them on the per-body path near the
/// walls) and in free flight (all on the SIMD free pass). Both worlds are built from the same scene and pre-rolled one
/// second; their results are bit-identical (tests/CartoonSim.Tests/World/ParallelStepTests, FreeFlight/FreePassTests).
/// </summary>
[BenchmarkCategory("Parallel")]
public class ParallelStepBenchmarks
{
    private CartoonWorld _one = null!;
    private CartoonWorld _two = null!;

    [Params("ball in box", "free flight")]
    public string Scene { get; set; } = "ball in box";

    [ParamsSource(nameof(Sizes))]
    public int N { get; set; }

    public static IEnumerable<int> Sizes => new[] { BenchSizes.Parallel };

    [GlobalSetup]
    public void Setup()
    {
        SceneDef scene = Scene == "free flight" ? BenchScenes.FreeFlight(N, seed: 2) : BenchScenes.BallInBox(N, seed: 2, restitution: 1f);
        _one = scene.CreateWorld(workerCount: 1).World;
        _two = scene.CreateWorld(workerCount: 2).World;
        for (int k = 0; k < 60; k++)
        {
            _one.Step(BenchSizes.Dt);
            _two.Step(BenchSizes.Dt);
        }
    }

    [Benchmark(Baseline = true, Description = "1 worker")]
    public void OneWorker() => _one.Step(BenchSizes.Dt);

    [Benchmark(Description = "2 workers")]
    public void TwoWorkers() => _two.Step(BenchSizes.Dt);
}
