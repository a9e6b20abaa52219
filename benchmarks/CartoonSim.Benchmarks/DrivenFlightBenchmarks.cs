using System;
using System.Collections.Generic;
using System.Numerics;
using BenchmarkDotNet.Attributes;
using CartoonSim.Benchmarks.Infrastructure;
using CartoonSim.Benchmarks.Scenes;
using CartoonSim.Scenes;

namespace CartoonSim.Benchmarks;

/// <summary>
/// N driven bodies in steady flight (no collider, no report): what the cartoon pose on top of a host engine costs per
/// body and step, beside the free-flight figure of the same N bodies moved by CartoonSim itself. The host's motion is
/// two precomputed frames of ballistic flight that the benchmark alternates between, so every step turns every axis and
/// changes every stretch. <c>Step</c> times the world's step alone (the driven bodies' share of a frame); <c>Drive +
/// Step</c> adds the N <see cref="CartoonWorld.Drive(BodyId, Vector3, Vector3, Quaternion)"/> calls a host binding makes.
/// </summary>
[BenchmarkCategory("DrivenFlight")]
public class DrivenFlightBenchmarks
{
    private CartoonWorld _driven = null!;
    private CartoonWorld _free = null!;
    private BodyId[] _ids = null!;
    private Vector3[][] _position = null!;
    private Vector3[][] _velocity = null!;
    private Quaternion[][] _orientation = null!;
    private int _frame;

    [ParamsSource(nameof(Sizes))]
    public int N { get; set; }

    public static IEnumerable<int> Sizes => BenchSizes.FreeFlight;

    [GlobalSetup(Target = nameof(FreeFlight))]
    public void SetupFree()
    {
        _free = BenchScenes.FreeFlight(N, seed: 1).CreateWorld().World;
        _free.Step(BenchSizes.Dt);
    }

    [GlobalSetup(Targets = new[] { nameof(Step), nameof(DriveAndStep) })]
    public void SetupDriven()
    {
        SceneDef scene = BenchScenes.FreeFlight(N, seed: 1);
        _driven = new CartoonWorld(new WorldDef { Gravity = scene.Gravity, BodyCapacity = N });
        _ids = new BodyId[N];
        _position = new[] { new Vector3[N], new Vector3[N] };
        _velocity = new[] { new Vector3[N], new Vector3[N] };
        _orientation = new[] { new Quaternion[N], new Quaternion[N] };
        for (int i = 0; i < N; i++)
        {
            SceneBody b = scene.Bodies[i];
            _ids[i] = _driven.CreateDrivenBody(new DrivenBodyDef { Shape = b.Shape.ToShapeDef(), Style = b.Style, Position = b.Position, Velocity = b.Velocity });
            for (int f = 0; f < 2; f++)
            {
                float t = (f + 1) * BenchSizes.Dt;
                _velocity[f][i] = b.Velocity + scene.Gravity * t;
                _position[f][i] = b.Position + (b.Velocity + 0.5f * t * scene.Gravity) * t;
                _orientation[f][i] = Quaternion.CreateFromAxisAngle(Vector3.UnitY, t * (i % 7));
            }
        }

        for (int k = 0; k < 4; k++)
        {
            DriveAndStep();
        }
    }

    [Benchmark(Baseline = true, Description = "free flight (CartoonSim moves)")]
    public void FreeFlight() => _free.Step(BenchSizes.Dt);

    [Benchmark(Description = "driven: Step")]
    public void Step() => _driven.Step(BenchSizes.Dt);

    [Benchmark(Description = "driven: Drive + Step")]
    public void DriveAndStep()
    {
        int f = _frame ^= 1;
        Vector3[] p = _position[f], v = _velocity[f];
        Quaternion[] q = _orientation[f];
        for (int i = 0; i < _ids.Length; i++)
        {
            _driven.Drive(_ids[i], p[i], v[i], q[i]);
        }

        _driven.Step(BenchSizes.Dt);
    }
}
