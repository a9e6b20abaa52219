using CartoonSim.Scenes;
using System;
using System.Collections.Generic;
using System.Linq;
using BenchmarkDotNet.Running;
using CartoonSim.Benchmarks.Infrastructure;

namespace CartoonSim.Benchmarks;

/// <summary>
/// Runs the suite through BenchmarkSwitcher: <c>-- --filter '*'</c> runs everything with the Quick job;
/// <c>-- --smoke</c> runs every benchmark once (BDN Dry job, in process, small N) and exits non-zero if any failed.
/// </summary>
public static class Program
{
    public static int Main(string[] args)
    {
        if (args.Length > 0 && args[0] == "--diagnose")
        {
            return Diagnostics.StepBreakdown.Run();
        }

        if (args.Length > 0 && args[0] == "--snapshot-times")
        {
            return Diagnostics.SnapshotTimes.Run(args.AsSpan(1));
        }

        if (args.Length > 4 && args[0] == "--loop-ab")
        {
            return Diagnostics.BuildComparison.Run(
                args[1],
                int.Parse(args[2], System.Globalization.CultureInfo.InvariantCulture),
                int.Parse(args[3], System.Globalization.CultureInfo.InvariantCulture),
                args.AsSpan(4));
        }

        if (args.Length > 0 && args[0] == "--loop-steps")
        {
            return Diagnostics.StepBreakdown.StepsLoop(
                args.Length > 1 ? args[1] : "floor",
                args.Length > 2 ? int.Parse(args[2], System.Globalization.CultureInfo.InvariantCulture) : 3000,
                args.Length > 3 ? int.Parse(args[3], System.Globalization.CultureInfo.InvariantCulture) : 1_000);
        }

        if (args.Length > 0 && args[0] == "--loop")
        {
            return Diagnostics.StepBreakdown.Loop(
                args.Length > 1 ? args[1] : "box",
                args.Length > 2 ? double.Parse(args[2], System.Globalization.CultureInfo.InvariantCulture) : 20,
                args.Length > 3 ? int.Parse(args[3], System.Globalization.CultureInfo.InvariantCulture) : 10_000,
                args.Length > 4 ? int.Parse(args[4], System.Globalization.CultureInfo.InvariantCulture) : 0);
        }

        bool smoke = args.Contains("--smoke");
        var rest = new List<string>(args.Where(a => a != "--smoke"));
        if (smoke)
        {
            Environment.SetEnvironmentVariable(BenchSizes.SmokeVariable, "1");
        }

        if (!rest.Contains("--filter") && !rest.Contains("-f") && !rest.Contains("--list") && !rest.Contains("--help"))
        {
            // Never fall into BDN's interactive menu (CI has no standard input): no filter means everything.
            rest.Add("--filter");
            rest.Add("*");
        }

        var summaries = BenchmarkSwitcher.FromAssembly(typeof(Program).Assembly).Run(rest.ToArray(), BenchConfig.Create(smoke)).ToList();
        bool failed = summaries.Any(s => s.HasCriticalValidationErrors || s.Reports.Any(r => !r.Success));
        if (failed)
        {
            Console.Error.WriteLine("Some benchmarks failed; see the log above.");
            return 1;
        }

        return 0;
    }
}
