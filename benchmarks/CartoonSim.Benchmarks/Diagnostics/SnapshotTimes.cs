using System;
using System.Diagnostics;
using System.Globalization;
using CartoonSim.Benchmarks.Infrastructure;
using CartoonSim.Benchmarks.Scenes;

namespace CartoonSim.Benchmarks.Diagnostics;

/// <summary>
/// Not a benchmark: the snapshot benchmark's scene and calls timed one by one with a Stopwatch, reporting the minimum
/// and the median of 400 calls (after 100 warm-up calls). On a shared machine the minimum is the call that no other
/// job interrupted, which BDN's mean cannot show. Run with <c>-- --snapshot-times [N ...]</c> (default 1000 10000).
/// </summary>
public static class SnapshotTimes
{
    private const int Warmup = 100;
    private const int Calls = 400;

    public static int Run(ReadOnlySpan<string> sizes)
    {
        Console.WriteLine($"# Snapshot calls, Stopwatch ({Environment.ProcessorCount} cores, {System.Runtime.InteropServices.RuntimeInformation.FrameworkDescription})");
        Console.WriteLine($"{"N",7} {"bytes/body",10} {"call",-20} {"min us",8} {"median us",10}");
        string[] defaults = ["1000", "10000"];
        foreach (string text in sizes.Length > 0 ? sizes : defaults)
        {
            int n = int.Parse(text, CultureInfo.InvariantCulture);
            CartoonWorld world = BenchScenes.BallInBox(n, seed: 1, restitution: 0.6f).CreateWorld().World;
            for (int k = 0; k < 120; k++)
            {
                world.Step(BenchSizes.Dt);
            }

            byte[] buffer = new byte[world.GetSnapshotSize()];
            int length = world.WriteSnapshot(buffer);
            string[] names = ["WriteSnapshot(span)", "Restore(span)", "ComputeStateHash"];
            for (int call = 0; call < names.Length; call++)
            {
                double[] times = new double[Calls];
                for (int r = -Warmup; r < Calls; r++)
                {
                    long start = Stopwatch.GetTimestamp();
                    switch (call)
                    {
                        case 0:
                            world.WriteSnapshot(buffer);
                            break;
                        case 1:
                            world.Restore(buffer.AsSpan(0, length));
                            break;
                        default:
                            world.ComputeStateHash();
                            break;
                    }

                    if (r >= 0)
                    {
                        times[r] = Stopwatch.GetElapsedTime(start).TotalMicroseconds;
                    }
                }

                Array.Sort(times);
                Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{n,7} {length / (double)n,10:F0} {names[call],-20} {times[0],8:F0} {times[Calls / 2],10:F0}"));
            }
        }

        return 0;
    }
}
