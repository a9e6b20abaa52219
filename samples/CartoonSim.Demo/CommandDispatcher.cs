using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using CartoonSim.Demo.Commands;

namespace CartoonSim.Demo;

/// <summary>
/// Maps the first argument to a command (<see cref="Commands"/>). With no command name it runs the main demo:
/// interactive with a display, else a headless strobe picture of the default scene.
/// </summary>
public static class CommandDispatcher
{
    /// <summary>Every command, by name.</summary>
    public static IReadOnlyList<ICommand> Commands { get; } = [new SimulateCommand(), new ExportCommand(), new RenderCommand(), new FiguresCommand()];

    /// <summary>Runs a command line; returns the exit code (<see cref="ExitCodes"/>).</summary>
    public static int Run(string[] args, TextWriter stdout, TextWriter stderr)
    {
        if (args.Length == 0 || args[0].StartsWith("--", StringComparison.Ordinal) && args[0] is not "--help")
        {
            return RunDefault(args, stdout, stderr);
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

        if (args.Skip(1).Any(a => a is "--help" or "-h"))
        {
            PrintUsage(command, stdout);
            return ExitCodes.Ok;
        }

        return command.Run(args[1..], stdout, stderr);
    }

    /// <summary>One command's usage line and what it does (<c>COMMAND --help</c>).</summary>
    public static void PrintUsage(ICommand command, TextWriter w)
    {
        ArgumentNullException.ThrowIfNull(command);
        ArgumentNullException.ThrowIfNull(w);
        w.WriteLine($"usage: CartoonSim.Demo {command.Usage}");
        w.WriteLine($"  {command.Summary}");
    }

    /// <summary>
    /// The main command (no command name): with a display, the interactive window; with none, or with
    /// <c>--headless</c>, a strobe picture of the default scene (Figure 1) written to out/, whose path it prints.
    /// </summary>
    private static int RunDefault(string[] args, TextWriter stdout, TextWriter stderr)
    {
        DefaultOptions options;
        try
        {
            options = DefaultOptions.Parse(args);
        }
        catch (UsageException ex)
        {
            stderr.WriteLine($"error: {ex.Message}");
            PrintHelp(stderr);
            return ExitCodes.Usage;
        }

        if (options.Interactive)
        {
            return Interactive.DemoApp.Run(options, stdout, stderr);
        }

        return HeadlessDefault.Run(options, stdout, stderr);
    }

    private static void PrintHelp(TextWriter w)
    {
        w.WriteLine("usage: CartoonSim.Demo [" + DefaultOptions.Usage + "]");
        w.WriteLine("      with a display: the interactive demo; without one (or --headless): renders the default scene's strobe to out/ and prints the path;");
        w.WriteLine("      --frames N --screenshot FILE.png: runs the interactive demo N frames (offscreen without a display) and saves the last one");
        w.WriteLine("   or: CartoonSim.Demo <command> [options]   (<command> --help: its usage)");
        foreach (ICommand c in Commands)
        {
            w.WriteLine($"  {c.Usage}");
            w.WriteLine($"      {c.Summary}");
        }
    }
}
