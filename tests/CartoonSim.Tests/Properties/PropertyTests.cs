using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Properties;

/// <summary>
/// The contact promise over random worlds (CsCheck): after every step, every invariant of <see cref="Invariant"/> holds.
/// CI runs a bounded count of fixed seeds (<see cref="PropertySeeds"/>); <c>dotnet run --project tests/CartoonSim.Soak -- --seconds N</c> runs for a given time and prints
/// any failing seed. Failing seeds shrink and are kept in <c>Regression/</c>.
/// </summary>
public class PropertyTests
{
    /// <summary>Worlds per CI run (each up to a few hundred steps).</summary>
    public const int Worlds = 150;

    [Test]
    [CancelAfter(240_000)]
    public void RandomWorlds_KeepEveryInvariant_AfterEveryStep()
    {
        var total = new RunReport();
        int worlds = 0;
        var gate = new object();
        PropertySeeds.Sample(WorldGen.World(), spec =>
        {
            RunReport report = WorldRun.Run(spec);
            lock (gate)
            {
                total.Add(report);
                worlds++;
            }

            if (report.Violations.Count > 0)
            {
                throw new InvalidOperationException(string.Join("\n", report.Violations) + "\n" + spec);
            }
        }, Worlds, spec => spec.ToString());
        TestContext.Out.WriteLine(WorldRun.Summary(total, worlds));
        Assert.That(total.Checks[(int)Invariant.NoPenetration], Is.GreaterThan(10_000), "the worlds exercise contact");
    }

    [Test]
    [CancelAfter(240_000)]
    public void StepLengths_GiveTheSameMotion_UntilTheFirstImpactThatDiffers()
    {
        PropertySeeds.Sample(WorldGen.Steady(120), spec =>
        {
            string? problem = StepLengthAgreement.Compare(spec);
            if (problem is not null)
            {
                throw new InvalidOperationException(problem + "\n" + spec);
            }
        }, 60, spec => spec.ToString());
    }
}
