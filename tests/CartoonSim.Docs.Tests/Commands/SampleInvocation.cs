using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;

namespace CartoonSim.Docs.Tests.Commands;

/// <summary>
/// A documented <c>[VAR=VALUE ...] dotnet run --project samples/NAME [-- ARGS]</c> of a sample program, run as the
/// program that this test project built beside itself (<c>dotnet NAME.dll ARGS</c>: the same code, without a second
/// build), with no display, in a working folder of the caller's choosing.
/// </summary>
/// <param name="Environment">The command's leading variable assignments.</param>
/// <param name="Program">The sample's folder, e.g. <c>samples/CartoonSim.Demo</c>.</param>
/// <param name="Arguments">The words after <c>--</c>.</param>
public sealed record SampleInvocation(IReadOnlyDictionary<string, string> Environment, string Program, IReadOnlyList<string> Arguments)
{
    /// <summary>The samples a documented command may run, by folder: their assemblies in this test's output.</summary>
    public static readonly IReadOnlyDictionary<string, string> Programs = new Dictionary<string, string>
    {
        ["samples/CartoonSim.Demo"] = "CartoonSim.Demo.dll",
        ["samples/CartoonSim.Breakout"] = "CartoonSim.Breakout.dll",
        ["samples/CartoonSim.MonoGameSample"] = "CartoonSim.MonoGameSample.dll",
        ["samples/CartoonSim.JitterDemo"] = "CartoonSim.JitterDemo.dll",
    };

    /// <summary>The options whose value is a file or folder the program writes.</summary>
    private static readonly string[] OutputOptions = ["--out", "--trace", "--events", "--screenshot"];

    /// <summary>Reads a documented command as a sample invocation; null when it is not one.</summary>
    public static SampleInvocation? Parse(DocCommand command)
    {
        ArgumentNullException.ThrowIfNull(command);
        IReadOnlyList<string> words = command.Words();
        var environment = new Dictionary<string, string>();
        int i = 0;
        for (; i < words.Count && words[i].Contains('=', StringComparison.Ordinal) && !words[i].StartsWith('-'); i++)
        {
            string[] kv = words[i].Split('=', 2);
            environment[kv[0]] = kv[1];
        }

        if (words.Count < i + 4 || words[i] != "dotnet" || words[i + 1] != "run" || words[i + 2] != "--project" || !Programs.ContainsKey(words[i + 3]))
        {
            return null;
        }

        string program = words[i + 3];
        i += 4;
        if (i < words.Count && words[i] != "--")
        {
            return null; // other dotnet run options (-c Release, ...) are not what this runner reproduces
        }

        return new SampleInvocation(environment, program, words.Skip(i + 1).ToArray());
    }

    /// <summary>The files and folders the command names as its outputs, relative to its working folder.</summary>
    public IEnumerable<string> Outputs =>
        Arguments.Select((a, k) => (a, k)).Where(p => OutputOptions.Contains(p.a) && p.k + 1 < Arguments.Count && !Arguments[p.k + 1].StartsWith("--", StringComparison.Ordinal)).Select(p => Arguments[p.k + 1]);

    /// <summary>Runs the program in <paramref name="workingDirectory"/>; fails the run past <paramref name="limit"/>.</summary>
    public (int Code, string Output, TimeSpan Took) Run(string workingDirectory, TimeSpan limit)
    {
        var start = new ProcessStartInfo("dotnet") { WorkingDirectory = workingDirectory, RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false };
        start.ArgumentList.Add(Path.Combine(AppContext.BaseDirectory, Programs[Program]));
        foreach (string a in Arguments)
        {
            start.ArgumentList.Add(a);
        }

        start.Environment.Remove("DISPLAY");
        start.Environment.Remove("WAYLAND_DISPLAY");
        start.Environment["DOTNET_NOLOGO"] = "1";
        foreach (var (key, value) in Environment)
        {
            start.Environment[key] = value;
        }

        var clock = Stopwatch.StartNew();
        using Process p = Process.Start(start)!;
        var stdout = p.StandardOutput.ReadToEndAsync();
        var stderr = p.StandardError.ReadToEndAsync();
        if (!p.WaitForExit(limit))
        {
            p.Kill(entireProcessTree: true);
            p.WaitForExit();
            return (-1, $"timed out after {limit.TotalSeconds} s\n" + stdout.Result + stderr.Result, clock.Elapsed);
        }

        return (p.ExitCode, stdout.Result + stderr.Result, clock.Elapsed);
    }
}
