using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Runtime.Loader;
using System.Threading;

namespace CartoonSim.Benchmarks.Diagnostics;

/// <summary>
/// Not a benchmark: two or more builds of this program side by side in one process, each loaded from its own output
/// folder into its own load context, each stepping its own world of one <see cref="StepBreakdown.Loop"/> scene, in turns
/// of 10 steps (the order rotated every turn), so every build's steps see the same machine load; prints each build's
/// thread CPU ns/body and, per turn, its ratio to the first build's (median and quartiles). On a shared machine whose
/// load moves a separate run's figure by 10-40 %, this resolves a few per cent. Folders named alike up to an <c>@</c>
/// (<c>base@1</c>, <c>base@2</c>: copies of one build) are one build, summed; loading order costs a few per cent, so
/// list them A B B A and then B A A B and take the geometric mean of the two ratios.
/// </summary>
public static class BuildComparison
{
    private const int Turn = 10;

    public static int Run(string scene, int n, int turns, ReadOnlySpan<string> folders)
    {
        var steppers = new List<Action>();
        foreach (string folder in folders)
        {
            string main = Path.GetFullPath(Path.Combine(folder, "CartoonSim.Benchmarks.dll"));
            Assembly assembly = new BuildContext(main).LoadFromAssemblyPath(main);
            MethodInfo stepper = assembly.GetType(typeof(StepBreakdown).FullName!)!.GetMethod(nameof(StepBreakdown.LoopStepper))!;
            steppers.Add((Action)stepper.Invoke(null, [scene, n])!);
        }

        string[] buildOf = folders.ToArray().Select(f => Path.GetFileName(f.TrimEnd('/')).Split('@')[0]).ToArray();
        string[] builds = buildOf.Distinct().ToArray();
        int[] build = buildOf.Select(b => Array.IndexOf(builds, b)).ToArray();
        int[] copies = builds.Select(b => buildOf.Count(x => x == b)).ToArray();

        // Past tiered compilation: the same count of steps for each, with pauses for the background compiler.
        for (int pass = 0; pass < 6; pass++)
        {
            foreach (Action step in steppers)
            {
                for (int k = 0; k < 200; k++)
                {
                    step();
                }
            }

            Thread.Sleep(200);
        }

        var total = new long[builds.Length];
        var turn = new long[builds.Length];
        List<double>[] ratios = builds.Select(_ => new List<double>()).ToArray();
        for (int t = 0; t < turns; t++)
        {
            Array.Clear(turn);
            for (int j = 0; j < steppers.Count; j++)
            {
                int s = (j + t) % steppers.Count;
                long cpu = StepBreakdown.ThreadCpuNanoseconds();
                for (int k = 0; k < Turn; k++)
                {
                    steppers[s]();
                }

                turn[build[s]] += StepBreakdown.ThreadCpuNanoseconds() - cpu;
            }

            for (int b = 0; b < builds.Length; b++)
            {
                total[b] += turn[b];
                ratios[b].Add(turn[b] / (double)copies[b] / (turn[0] / (double)copies[0]));
            }
        }

        for (int b = 0; b < builds.Length; b++)
        {
            string ratio = "";
            if (b > 0)
            {
                List<double> q = ratios[b];
                q.Sort();
                ratio = string.Create(CultureInfo.InvariantCulture, $", to {builds[0]}: turn ratio median {q[q.Count / 2]:0.000} (quartiles {q[q.Count / 4]:0.000}-{q[3 * q.Count / 4]:0.000}), totals {total[b] / (double)copies[b] / (total[0] / (double)copies[0]):0.000}");
            }

            Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{builds[b]} x{copies[b]} {scene} N={n}: {turns * Turn} steps each, thread CPU {total[b] / (double)copies[b] / (turns * Turn) / n:0.00} ns/body{ratio}"));
        }

        return 0;
    }

    /// <summary>One build's assemblies: resolved from its own folder (its deps file), the framework shared.</summary>
    private sealed class BuildContext(string main) : AssemblyLoadContext(isCollectible: false)
    {
        private readonly AssemblyDependencyResolver _resolver = new(main);

        protected override Assembly? Load(AssemblyName assemblyName)
        {
            string? path = _resolver.ResolveAssemblyToPath(assemblyName);
            return path is null ? null : LoadFromAssemblyPath(path);
        }
    }
}
