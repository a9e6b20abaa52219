using CartoonSim.Scenes;
using System;
using System.Collections.Generic;
using System.Globalization;
using BenchmarkDotNet.Attributes;
using CartoonSim.Benchmarks.Baselines;
using CartoonSim.Benchmarks.Infrastructure;
using CartoonSim.Benchmarks.Scenes;

namespace CartoonSim.Benchmarks;

/// <summary>
/// N spheres bouncing inside a closed box of six static walls, no body-body contact, restitution 1: CartoonSim
/// against the same scene in Jitter2 2.13.0 (the baseline, single-threaded), so the ratio comes from one run. Fair
/// by construction: the box grows with N (half size 10 m x cbrt(N / 1000)) so the density of balls is that of the
/// 1,000-ball box at every N; Jitter2 rejects sphere-sphere pairs inside its dynamic tree
/// (<see cref="JitterBoxScene.WallContactsOnly"/>), so it never collects them; both engines are pre-rolled to the
/// same simulated time (<see cref="SteadyState.PreRollSeconds"/>) before timing.
/// </summary>
[BenchmarkCategory("BallInBox")]
public class BallInBoxBenchmarks
{
    private CartoonWorld _cartoon = null!;
    private Jitter2.World _jitter = null!;
    private long _jitterSteps;

    [ParamsSource(nameof(Sizes))]
    public int N { get; set; }

    public static IEnumerable<int> Sizes => BenchSizes.BallInBox;

    private float HalfSize => BenchScenes.FairBoxHalfSize(N);

    private SceneDef Scene => BenchScenes.BallInBox(N, seed: 2, restitution: 1f, halfSize: HalfSize);

    [GlobalSetup(Target = nameof(Jitter))]
    public void SetupJitter()
    {
        _jitter = JitterBoxScene.Create(Scene);
        SteadyState.PreRoll(_jitter);
        _jitterSteps = SteadyState.PreRollSteps;
        Console.WriteLine(Line("Jitter2", "after pre-roll", SteadyState.Describe(_jitter, HalfSize)));
    }

    [GlobalCleanup(Target = nameof(Jitter))]
    public void CleanupJitter()
    {
        Console.WriteLine(Line("Jitter2", "at cleanup", string.Create(CultureInfo.InvariantCulture, $"t={_jitterSteps * (double)BenchSizes.Dt:0.00}s {SteadyState.Describe(_jitter, HalfSize)}")));
        _jitter.Dispose();
    }

    [GlobalSetup(Target = nameof(Cartoon))]
    public void SetupCartoon()
    {
        _cartoon = Scene.CreateWorld().World;
        SteadyState.PreRoll(_cartoon);
        Console.WriteLine(Line("CartoonSim", "after pre-roll", SteadyState.Describe(_cartoon, HalfSize)));
    }

    [GlobalCleanup(Target = nameof(Cartoon))]
    public void CleanupCartoon() =>
        Console.WriteLine(Line("CartoonSim", "at cleanup", SteadyState.Describe(_cartoon, HalfSize)));

    [Benchmark(Baseline = true, Description = "Jitter2")]
    public void Jitter()
    {
        _jitter.Step(BenchSizes.Dt, multiThread: false);
        _jitterSteps++;
    }

    [Benchmark(Description = "CartoonSim")]
    public void Cartoon() => _cartoon.Step(BenchSizes.Dt);

    private string Line(string engine, string when, string state) =>
        string.Create(CultureInfo.InvariantCulture, $"// {engine} box N={N} (half size {HalfSize:0.00} m) {when}: {state}");
}
