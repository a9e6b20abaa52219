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
/// CartoonSim's world is built from the same <see cref="SceneDef"/> with <see cref="SceneDef.CreateWorld()"/>: the
/// scene switches body-body contacts on (<see cref="SceneDef.BodyContacts"/>, the core's opt-in
/// <see cref="WorldDef.BodyContacts"/>) and every ball has the default <see cref="CollisionFilter"/>, so any two balls
/// collide, squash and bounce off each other, like for like with Jitter2's contacts. The setup counts
/// the body-body impacts of the pre-roll and fails when there are none, so the benchmark cannot quietly time the
/// wall-only box again.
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

    /// <summary>
    /// Steps of the CartoonSim pre-roll: <see cref="SteadyState.PreRollSteps"/>, but half a second in a smoke run (not
    /// timed), where balls have met already: on the preview body-body core a step of this box grows from milliseconds
    /// to seconds over the first second (docs/performance.md, "Body-body box"), so the full pre-roll outlasts
    /// BenchmarkDotNet's in-process limit and the smoke run could not check that the benchmark runs at all.
    /// </summary>
    private static int CartoonPreRollSteps => BenchSizes.Smoke ? SmokePreRollSteps : SteadyState.PreRollSteps;

    /// <summary>Half a second of steps: enough for 100 balls at 6 % of the box to meet (BenchScenesTests).</summary>
    private const int SmokePreRollSteps = 30;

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
        long bodyBody = 0;
        int steps = CartoonPreRollSteps;
        for (int k = 0; k < steps; k++)
        {
            _cartoon.Step(BenchSizes.Dt);
            bodyBody += SteadyState.BodyBodyImpacts(_cartoon);
        }

        Console.WriteLine(Line("CartoonSim", "after pre-roll", string.Create(CultureInfo.InvariantCulture, $"{SteadyState.Describe(_cartoon, HalfSize)}, {bodyBody} body-body impacts in the pre-roll")));
        if (bodyBody == 0 && N > 1)
        {
            throw new InvalidOperationException(string.Create(CultureInfo.InvariantCulture, $"No two balls collided in {steps * (double)BenchSizes.Dt:0.00} s of pre-roll: the CartoonSim world does not collide bodies, so this would time the wall-only box."));
        }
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
