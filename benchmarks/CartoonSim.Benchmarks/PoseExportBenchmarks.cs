using System.Collections.Generic;
using System.Numerics;
using BenchmarkDotNet.Attributes;
using CartoonSim.Benchmarks.Infrastructure;
using CartoonSim.Benchmarks.Scenes;

namespace CartoonSim.Benchmarks;

/// <summary>
/// What a renderer pays to read N poses after a step: the per-body <see cref="CartoonWorld.GetPose(BodyId)"/> loop
/// (the baseline) against the bulk copies into a span (<see cref="CartoonWorld.CopyPoses(System.Span{BodyPose})"/>,
/// <see cref="CartoonWorld.CopyModelMatrices(System.Span{Matrix4x4})"/>, <see cref="CartoonWorld.CopyBodies"/>), now
/// and half-way through the last step (<see cref="CartoonWorld.TimeAt"/>(0.5), the interpolated variants). The bodies
/// fly freely (<see cref="BenchScenes.FreeFlight"/>), pre-rolled one second.
/// </summary>
[BenchmarkCategory("PoseExport")]
public class PoseExportBenchmarks
{
    private CartoonWorld _world = null!;
    private BodyId[] _bodies = null!;
    private BodyPose[] _poses = null!;
    private Matrix4x4[] _matrices = null!;
    private double _half;

    [ParamsSource(nameof(Sizes))]
    public int N { get; set; }

    public static IEnumerable<int> Sizes => BenchSizes.PoseExport;

    [GlobalSetup]
    public void Setup()
    {
        _world = BenchScenes.FreeFlight(N, seed: 1).CreateWorld().World;
        for (int k = 0; k < 60; k++)
        {
            _world.Step(BenchSizes.Dt);
        }

        _bodies = new BodyId[N];
        _poses = new BodyPose[N];
        _matrices = new Matrix4x4[N];
        _world.CopyBodies(_bodies);
        _half = _world.TimeAt(0.5f);
    }

    [Benchmark(Baseline = true, Description = "GetPose loop")]
    public void GetPoseLoop()
    {
        BodyId[] bodies = _bodies;
        BodyPose[] poses = _poses;
        for (int k = 0; k < bodies.Length; k++)
        {
            poses[k] = _world.GetPose(bodies[k]);
        }
    }

    [Benchmark(Description = "CopyPoses")]
    public int CopyPoses() => _world.CopyPoses(_poses);

    [Benchmark(Description = "CopyModelMatrices")]
    public int CopyModelMatrices() => _world.CopyModelMatrices(_matrices);

    [Benchmark(Description = "CopyBodies")]
    public int CopyBodies() => _world.CopyBodies(_bodies);

    [Benchmark(Description = "GetPose(t) loop")]
    public void GetPoseAtLoop()
    {
        BodyId[] bodies = _bodies;
        BodyPose[] poses = _poses;
        for (int k = 0; k < bodies.Length; k++)
        {
            poses[k] = _world.GetPose(bodies[k], _half);
        }
    }

    [Benchmark(Description = "CopyPoses(t)")]
    public int CopyPosesAt() => _world.CopyPoses(_poses, _half);

    [Benchmark(Description = "CopyModelMatrices(t)")]
    public int CopyModelMatricesAt() => _world.CopyModelMatrices(_matrices, _half);
}
