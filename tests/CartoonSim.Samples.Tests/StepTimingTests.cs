using System;
using CartoonSim.Demo.Interactive;
using NUnit.Framework;

namespace CartoonSim.Samples.Tests;

public sealed class StepTimingTests
{
    [Test]
    public void Describe_ShowsMicroseconds_WhenStepsTakeFractionsOfAMillisecond()
    {
        var timing = new StepTiming();
        timing.Add(TimeSpan.FromTicks(42)); // 4.2 µs
        timing.Add(TimeSpan.FromTicks(18)); // 1.8 µs

        Assert.That(timing.Describe(), Is.EqualTo("world.Step 1.8 \u00b5s (avg 3.0 \u00b5s over 2)"));
    }

    [Test]
    public void Average_CoversOnlyTheLastWindowOfSteps_WhenMoreWereRecorded()
    {
        var timing = new StepTiming(window: 3);
        foreach (int us in new[] { 100, 100, 100, 1, 2, 3 })
        {
            timing.Add(TimeSpan.FromMicroseconds(us));
        }

        Assert.That(timing.Samples, Is.EqualTo(3));
        Assert.That(timing.AverageMicroseconds, Is.EqualTo(2.0).Within(1e-9));
        Assert.That(timing.LastMicroseconds, Is.EqualTo(3.0).Within(1e-9));
    }

    [Test]
    public void Clear_ForgetsEverySample_WhenASceneIsReloaded()
    {
        var timing = new StepTiming();
        timing.Add(TimeSpan.FromMicroseconds(7));
        timing.Clear();

        Assert.That((timing.Samples, timing.AverageMicroseconds, timing.LastMicroseconds), Is.EqualTo((0, 0.0, 0.0)));
        Assert.That(timing.Describe(), Is.EqualTo("world.Step 0.0 \u00b5s (avg 0.0 \u00b5s over 0)"));
    }

    [Test]
    public void Constructor_RejectsAnEmptyWindow() =>
        Assert.That(() => new StepTiming(0), Throws.TypeOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("window"));
}
