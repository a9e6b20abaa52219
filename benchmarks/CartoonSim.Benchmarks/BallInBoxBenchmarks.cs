using CartoonSim.Scenes;
using System;
using System.Collections.Generic;
using BenchmarkDotNet.Attributes;
using CartoonSim.Benchmarks.Baselines;
using CartoonSim.Benchmarks.Infrastructure;
using CartoonSim.Benchmarks.Scenes;

namespace CartoonSim.Benchmarks;

/// <summary>
/// N spheres bouncing inside a closed box of six static walls, no body-body contact, restitution 1: CartoonSim
/// against the same scene in Jitter2 2.13.0 (the baseline, single-threaded), so the ratio comes from one run.
/// </summary>
[BenchmarkCategory("BallInBox")]
public class BallInBoxBenchmarks
{
    private CartoonWorld _cartoon = null!;
    private Jitter2.World _jitter = null!;

    [ParamsSource(nameof(Sizes))]
    public int N { get; set; }

    public static IEnumerable<int> Sizes => BenchSizes.BallInBox;

    private SceneDef Scene => BenchScenes.BallInBox(N, seed: 2, restitution: 1f);

    [GlobalSetup(Target = nameof(Jitter))]
    public void SetupJitter()
    {
        _jitter = JitterBoxScene.Create(Scene);
        _jitter.Step(BenchSizes.Dt, multiThread: false);
    }

    [GlobalCleanup(Target = nameof(Jitter))]
    public void CleanupJitter()
    {
        Console.WriteLine($"// Jitter2 box N={N}: {SteadyState.Describe(_jitter, BenchScenes.BoxHalfSize)}");
        _jitter.Dispose();
    }

    [GlobalSetup(Target = nameof(Cartoon))]
    public void SetupCartoon()
    {
        _cartoon = Scene.CreateWorld().World;
        _cartoon.Step(BenchSizes.Dt);
    }

    [GlobalCleanup(Target = nameof(Cartoon))]
    public void CleanupCartoon() =>
        Console.WriteLine($"// CartoonSim box N={N}: {SteadyState.Describe(_cartoon, BenchScenes.BoxHalfSize)}");

    [Benchmark(Baseline = true, Description = "Jitter2")]
    public void Jitter() => _jitter.Step(BenchSizes.Dt, multiThread: false);

    [Benchmark(Description = "CartoonSim")]
    public void Cartoon() => _cartoon.Step(BenchSizes.Dt);
}
