using CartoonSim.Scenes;
using System;
using System.Collections.Generic;
using BenchmarkDotNet.Attributes;
using CartoonSim.Benchmarks.Floor;
using CartoonSim.Benchmarks.Infrastructure;
using CartoonSim.Benchmarks.Scenes;

namespace CartoonSim.Benchmarks;

/// <summary>
/// N bodies in ballistic flight with no collider: the cost of the free-space model alone (one Step at 60 Hz), set
/// against the floor, a hand-written SIMD kernel doing exactly the same per-body work (<see cref="FreeFlightSoA"/>,
/// the baseline, so the Ratio column is CartoonSim / floor at each N), and the same work as scalar code over an
/// array of structs (<see cref="FreeFlightAoS"/>). All three start from the same <see cref="SceneLibrary.FreeFlight"/> bodies.
/// </summary>
[BenchmarkCategory("FreeFlight")]
public class FreeFlightBenchmarks
{
    private CartoonWorld _world = null!;
    private FreeFlightSoA _floor = null!;
    private FreeFlightAoS _scalar = null!;

    [ParamsSource(nameof(Sizes))]
    public int N { get; set; }

    public static IEnumerable<int> Sizes => BenchSizes.FreeFlight;

    private SceneDef Scene => BenchScenes.FreeFlight(N, seed: 1);

    [GlobalSetup(Target = nameof(Floor))]
    public void SetupFloor()
    {
        _floor = new FreeFlightSoA(Scene);
        _floor.Step(BenchSizes.Dt);
        Console.WriteLine($"// Free-flight floor N={N}: {_floor.Width} (Vector512 accelerated: {System.Runtime.Intrinsics.Vector512.IsHardwareAccelerated})");
    }

    [GlobalSetup(Target = nameof(Scalar))]
    public void SetupScalar()
    {
        _scalar = new FreeFlightAoS(Scene);
        _scalar.Step(BenchSizes.Dt);
    }

    [GlobalSetup(Target = nameof(Step))]
    public void Setup()
    {
        _world = Scene.CreateWorld().World;
        _world.Step(BenchSizes.Dt);
    }

    [Benchmark(Baseline = true, Description = "floor SoA SIMD")]
    public void Floor() => _floor.Step(BenchSizes.Dt);

    [Benchmark(Description = "floor AoS scalar")]
    public void Scalar() => _scalar.Step(BenchSizes.Dt);

    [Benchmark(Description = "CartoonSim")]
    public void Step() => _world.Step(BenchSizes.Dt);
}
