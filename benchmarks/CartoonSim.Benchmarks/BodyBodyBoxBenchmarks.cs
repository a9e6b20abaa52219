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
/// N spheres in a closed box WITH body-body collisions: balls fill <see cref="BenchScenes.BodyBodyVolumeFraction"/>
/// of the box (its size follows from N and the ball volume), start without overlaps, restitution 1; Jitter2 (the
/// baseline) with its normal sphere-sphere contacts, no friction, no damping, sleeping off; both engines pre-rolled
/// to <see cref="SteadyState.PreRollSeconds"/> of simulated time before timing.
/// <para>
/// CartoonSim's world is built from the same <see cref="SceneDef"/> with <see cref="SceneDef.CreateWorld()"/>. The
/// core does not collide bodies with each other yet (body-body collisions are being added to it): until then its
/// balls pass through each other and only bounce off the walls, so its time here is that of the wall-only box at
/// this density, not a like-for-like comparison. When the core gains body-body collisions, this setup must switch
/// them on if they are opt-in.
/// </para>
/// </summary>
[BenchmarkCategory("BodyBodyBox")]
public class BodyBodyBoxBenchmarks
{
    private CartoonWorld _cartoon = null!;
    private Jitter2.World _jitter = null!;
    private long _jitterSteps;

    [ParamsSource(nameof(Sizes))]
    public int N { get; set; }

    public static IEnumerable<int> Sizes => BenchSizes.BodyBodyBox;

    private float HalfSize => BenchScenes.BodyBodyBoxHalfSize(N);

    private SceneDef Scene => BenchScenes.BodyBodyBox(N, seed: 5);

    [GlobalSetup(Target = nameof(Jitter))]
    public void SetupJitter()
    {
        _jitter = JitterBoxScene.Create(Scene, bodyBodyContacts: true);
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
        string.Create(CultureInfo.InvariantCulture, $"// {engine} body-body box N={N} (half size {HalfSize:0.00} m, {BenchScenes.BodyBodyVolumeFraction:P0} filled) {when}: {state}");
}
