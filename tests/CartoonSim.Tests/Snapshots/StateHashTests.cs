using NUnit.Framework;

namespace CartoonSim.Tests.Snapshots;

/// <summary>The pinned state hash of a fixed scene (the same check runs on net8.0 and net10.0 in tests/CartoonSim.HashPin).</summary>
public class StateHashTests
{
    [Test]
    public void StateHash_OfThePinnedScene_After1000Steps_IsThePinnedValue([Values(1, 2)] int workers)
    {
        CartoonWorld world = PinnedScene.Run(workers);
        Assert.That(world.ComputeStateHash().ToString("X16", System.Globalization.CultureInfo.InvariantCulture), Is.EqualTo(PinnedScene.Hash.ToString("X16", System.Globalization.CultureInfo.InvariantCulture)));
    }

    [Test]
    public void StateHash_IsTheSame_ForTwoRunsOfTheScene()
    {
        ulong first = PinnedScene.Run().ComputeStateHash();
        ulong second = PinnedScene.Run().ComputeStateHash();
        Assert.That(second, Is.EqualTo(first));
    }
}
