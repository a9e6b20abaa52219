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
/// <para>
/// Every iteration times <see cref="StepsPerIteration"/> steps (about 10 s of flight) after every body is thrown again
/// from its start (outside the timing): otherwise a run of a million steps leaves the bodies 10^9 m away at 10^5 m/s,
/// re-basing their segments every step, which no game does. CartoonSim's world is stepped once after the restart (the
/// restart drops its clearances; the first step finds them again).
/// </para>
/// <para>
/// The iterations are short at 1,000 bodies, so each setup first runs the work past tiered compilation
/// (<see cref="TieredWarmup"/>).
/// </para>
/// </summary>
[BenchmarkCategory("FreeFlight")]
[InvocationCount(StepsPerIteration)]
public class FreeFlightBenchmarks
{
    /// <summary>Steps timed per iteration: 640 steps of 1/60 s, 10.7 s of flight.</summary>
    public const int StepsPerIteration = 640;

    private CartoonWorld _world = null!;
    private BodyId[] _bodies = null!;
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
        TieredWarmup.Run(() =>
        {
            RestartFloor();
            for (int k = 0; k < StepsPerIteration; k++)
            {
                Floor();
            }
        });
        Console.WriteLine($"// Free-flight floor N={N}: {_floor.Width} (Vector512 accelerated: {System.Runtime.Intrinsics.Vector512.IsHardwareAccelerated})");
    }

    [IterationSetup(Target = nameof(Floor))]
    public void RestartFloor()
    {
        _floor.Restart();
        _floor.Step(BenchSizes.Dt);
    }

    [GlobalSetup(Target = nameof(Scalar))]
    public void SetupScalar()
    {
        _scalar = new FreeFlightAoS(Scene);
        TieredWarmup.Run(() =>
        {
            RestartScalar();
            for (int k = 0; k < StepsPerIteration; k++)
            {
                Scalar();
            }
        });
    }

    [IterationSetup(Target = nameof(Scalar))]
    public void RestartScalar()
    {
        _scalar.Restart();
        _scalar.Step(BenchSizes.Dt);
    }

    [GlobalSetup(Target = nameof(Step))]
    public void Setup()
    {
        _world = Scene.CreateWorld().World;
        _bodies = new BodyId[_world.BodyCount];
        _world.CopyBodies(_bodies);
        TieredWarmup.Run(() =>
        {
            RestartWorld();
            for (int k = 0; k < StepsPerIteration; k++)
            {
                Step();
            }
        });
    }

    [IterationSetup(Target = nameof(Step))]
    public void RestartWorld()
    {
        SceneDef scene = Scene;
        for (int k = 0; k < _bodies.Length; k++)
        {
            _world.SetPosition(_bodies[k], scene.Bodies[k].Position);
            _world.SetVelocity(_bodies[k], scene.Bodies[k].Velocity);
        }

        _world.Step(BenchSizes.Dt);
    }

    [Benchmark(Baseline = true, Description = "floor SoA SIMD")]
    public void Floor() => _floor.Step(BenchSizes.Dt);

    [Benchmark(Description = "floor AoS scalar")]
    public void Scalar() => _scalar.Step(BenchSizes.Dt);

    [Benchmark(Description = "CartoonSim")]
    public void Step() => _world.Step(BenchSizes.Dt);
}
