using CartoonSim.Scenes;
using System;
using System.Collections.Generic;
using BenchmarkDotNet.Attributes;
using CartoonSim.Benchmarks.Infrastructure;
using CartoonSim.Benchmarks.Scenes;

namespace CartoonSim.Benchmarks;

/// <summary>
/// N bodies dropped on a floor together, stepped until most are in a collision; then Step is timed. Restitution 1,
/// rest speed 0 and k_sq 0.05 make each collision last seconds and keep the share of colliding bodies steady.
/// <see cref="Resting"/> times the same drop settled instead: the library's floor drop with its own styles (rest
/// speeds above 0) after 30 s, when every body rests on the floor, to set against a free body (free flight).
/// </summary>
[BenchmarkCategory("CollisionHeavy")]
public class CollisionHeavyBenchmarks
{
    /// <summary>Share of bodies in <see cref="BodyMode.Collision"/> the pre-roll waits for.</summary>
    public const double TargetCollisionShare = 0.8;

    /// <summary>
    /// Steps run after the first wave of impacts (10 s), so timing starts from the steady mix of phases (about 3 in 4
    /// bodies colliding) rather than from the synchronised first landing.
    /// </summary>
    public const int SettleSteps = 600;

    /// <summary>Steps of the resting case's setup: 30 s, after which every body of the library's floor drop rests.</summary>
    public const int RestSettleSteps = 1800;

    private CartoonWorld _world = null!;
    private CartoonWorld _resting = null!;

    [ParamsSource(nameof(Sizes))]
    public int N { get; set; }

    public static IEnumerable<int> Sizes => BenchSizes.CollisionHeavy;

    [GlobalSetup(Target = nameof(Step))]
    public void Setup()
    {
        _world = BenchScenes.FloorDrop(N, seed: 4).CreateWorld().World;
        int steps = SteadyState.StepUntilColliding(_world, TargetCollisionShare, maxSteps: 600);
        for (int k = 0; k < SettleSteps; k++)
        {
            _world.Step(BenchSizes.Dt);
        }

        steps += SettleSteps;
        Console.WriteLine($"// FloorDrop N={N}: after {steps} pre-roll steps {SteadyState.Describe(_world, float.PositiveInfinity)}");
    }

    [GlobalCleanup(Target = nameof(Step))]
    public void Cleanup() => Console.WriteLine($"// FloorDrop N={N} at cleanup: {SteadyState.Describe(_world, float.PositiveInfinity)}");

    [GlobalSetup(Target = nameof(Resting))]
    public void SetupResting()
    {
        _resting = SceneLibrary.FloorDrop(N, seed: 4).CreateWorld().World;
        for (int k = 0; k < RestSettleSteps; k++)
        {
            _resting.Step(BenchSizes.Dt);
        }

        Console.WriteLine($"// Settled FloorDrop N={N}: after {RestSettleSteps} steps {SteadyState.Describe(_resting, float.PositiveInfinity)}");
    }

    [GlobalCleanup(Target = nameof(Resting))]
    public void CleanupResting() => Console.WriteLine($"// Settled FloorDrop N={N} at cleanup: {SteadyState.Describe(_resting, float.PositiveInfinity)}");

    [Benchmark]
    public void Step() => _world.Step(BenchSizes.Dt);

    [Benchmark(Description = "resting")]
    public void Resting() => _resting.Step(BenchSizes.Dt);
}
