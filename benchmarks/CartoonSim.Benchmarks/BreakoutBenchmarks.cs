using CartoonSim.Scenes;
using System;
using System.Collections.Generic;
using BenchmarkDotNet.Attributes;
using CartoonSim.Benchmarks.Infrastructure;
using CartoonSim.Benchmarks.Scenes;

namespace CartoonSim.Benchmarks;

/// <summary>
/// Balls bouncing in a 2D breakout field of static box blocks (never removed): how Step scales with the number of
/// static colliders (box colliders: GJK narrow phase in a dynamic AABB tree).
/// </summary>
[BenchmarkCategory("Breakout")]
public class BreakoutBenchmarks
{
    private CartoonWorld _world = null!;

    [ParamsSource(nameof(Cases))]
    public BreakoutCase Case { get; set; } = null!;

    public static IEnumerable<BreakoutCase> Cases => BenchSizes.Breakout;

    [GlobalSetup]
    public void Setup()
    {
        _world = BenchScenes.BreakoutField(Case.Balls, Case.Blocks, seed: 3).CreateWorld().World;
        _world.Step(BenchSizes.Dt);
    }

    [Benchmark]
    public void Step() => _world.Step(BenchSizes.Dt);
}
