using System;
using System.Globalization;
using CartoonSim.Tests.Snapshots;
using NUnit.Framework;

namespace CartoonSim.HashPin;

/// <summary>The pinned scene's state hash after 1,000 steps, checked on each target runtime (net8.0 and net10.0).</summary>
public class PinnedHashTests
{
    [Test]
    public void StateHash_OfThePinnedScene_IsThePinnedValue_OnThisRuntime()
    {
        ulong hash = PinnedScene.Run().ComputeStateHash();
        TestContext.Out.WriteLine($"{Environment.Version} {System.Runtime.InteropServices.RuntimeInformation.ProcessArchitecture}: 0x{hash:X16}");
        Assert.That(hash.ToString("X16", CultureInfo.InvariantCulture), Is.EqualTo(PinnedScene.HashForThisRuntime.ToString("X16", CultureInfo.InvariantCulture)));
    }
}
