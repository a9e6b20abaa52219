using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using CartoonSim.Demo.Commands;

namespace CartoonSim.Demo;

/// <summary>
/// Maps the first argument to a command. New commands (render, interactive, ...) register in <see cref="Commands"/>.
/// With no arguments it runs the default: simulate figure1.json for 10 s at 60 fps into out/figure1.csv.
/// </summary>
public static class CommandDispatcher
{
    /// <summary>Every command, by name.</summary>
    public static IReadOnlyList<ICommand> Commands { get; } = [new SimulateCommand(), new ExportCommand(), new RenderCommand(), new FiguresCommand()];

    /// <summary>Runs a command line; returns the exit code (<see cref="ExitCodes"/>).</summary>
    public static int Run(string[] args, TextWriter stdout, TextWriter stderr)
    {
        if (args.Length == 0)
        {
            return RunDefault(stdout, stderr);
        }

        string name = args[0];
        if (name is "help" or "--help" or "-h")
        {
            PrintHelp(stdout);
            return ExitCodes.Ok;
        }

        ICommand? command = Commands.FirstOrDefault(c => c.Name == name);
        if (command is null)
        {
            stderr.WriteLine($"error: unknown command '{name}'.");
            PrintHelp(stderr);
            return ExitCodes.Usage;
        }

        return command.Run(args[1..], stdout, stderr);
    }

    private static int RunDefault(TextWriter stdout, TextWriter stderr)
    {
        string? scenes = RepoPaths.FindScenesDirectory();
        if (scenes is null)
        {
            stderr.WriteLine($"error: no samples/scenes folder found above {AppContext.BaseDirectory}; run 'simulate --scene FILE' instead.");
            return ExitCodes.Failure;
        }

        string[] args = ["--scene", Path.Combine(scenes, "figure1.json"), "--seconds", "10", "--fps", "60", "--trace", Path.Combine("out", "figure1.csv")];
        stdout.WriteLine("simulate " + string.Join(' ', args));
        return new SimulateCommand().Run(args, stdout, stderr);
    }

    private static void PrintHelp(TextWriter w)
    {
        w.WriteLine("usage: CartoonSim.Demo <command> [options]   (no arguments: simulate figure1 for 10 s into out/figure1.csv)");
        foreach (ICommand c in Commands)
        {
            w.WriteLine($"  {c.Usage}");
            w.WriteLine($"      {c.Summary}");
        }
    }
}
