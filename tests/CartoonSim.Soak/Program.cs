using System;
using System.Threading;
using System.Diagnostics;
using System.Globalization;
using CartoonSim.Tests.Properties;
using CsCheck;

// Soak: the random-world property checks of tests/CartoonSim.Tests/Properties, for as long as asked, on every core.
// Prints each failing seed (replay it with CsCheck_Seed=SEED or a [TestCase] in Properties/Regression) and a summary.
//   dotnet run -c Release --project tests/CartoonSim.Soak -- --seconds 600 [--steady] [--workers 2]
double seconds = 60;
bool steady = false;
int workers = 1;
for (int k = 0; k < args.Length; k++)
{
    switch (args[k])
    {
        case "--seconds" when k + 1 < args.Length:
            seconds = double.Parse(args[++k], CultureInfo.InvariantCulture);
            break;
        case "--steady":
            steady = true;
            break;
        case "--workers" when k + 1 < args.Length:
            workers = int.Parse(args[++k], CultureInfo.InvariantCulture);
            break;
        case "--help" or "-h":
            Console.WriteLine("usage: CartoonSim.Soak [--seconds N] [--steady] [--workers W]");
            Console.WriteLine("  --seconds N  run for N seconds (default 60)");
            Console.WriteLine("  --steady     step-length agreement (30/60/144/240 Hz) instead of the invariants");
            Console.WriteLine("  --workers W  WorldDef.WorkerCount for the invariant runs (default 1)");
            return 0;
        default:
            Console.Error.WriteLine($"unknown argument '{args[k]}' (try --help)");
            return 2;
    }
}

var total = new RunReport();
int worlds = 0, failures = 0;
var gate = new object();
var clock = Stopwatch.StartNew();
while (clock.Elapsed.TotalSeconds < seconds)
{
    try
    {
        if (steady)
        {
            WorldGen.Steady(120).Sample((Action<WorldSpec>)(spec =>
            {
                Interlocked.Increment(ref worlds);
                string? problem = StepLengthAgreement.Compare(spec);
                if (problem is not null)
                {
                    throw new InvalidOperationException(problem);
                }
            }), time: (int)Math.Max(1, seconds - clock.Elapsed.TotalSeconds), iter: long.MaxValue);
        }
        else
        {
            WorldGen.World().Sample((Action<WorldSpec>)(spec =>
            {
                RunReport report = WorldRun.Run(spec, workers);
                lock (gate)
                {
                    total.Add(report);
                    worlds++;
                }

                if (report.Violations.Count > 0)
                {
                    throw new InvalidOperationException(string.Join("\n", report.Violations));
                }
            }), time: (int)Math.Max(1, seconds - clock.Elapsed.TotalSeconds), iter: long.MaxValue);
        }
    }
    catch (CsCheckException e)
    {
        failures++;
        // The first line names the seed; the rest is the violation and the (shrunk) world.
        Console.WriteLine($"FAILED after {clock.Elapsed.TotalSeconds:F0} s: {e.Message}");
        if (e.InnerException is { } cause)
        {
            Console.WriteLine(cause.Message);
        }
    }
}

Console.WriteLine(steady ? $"{worlds} steady worlds compared at 30/60/144/240 Hz" : WorldRun.Summary(total, worlds));
Console.WriteLine($"{failures} failing seed(s) in {clock.Elapsed.TotalSeconds:F0} s");
return failures == 0 ? 0 : 1;
