using System;

namespace CartoonSim.Demo;

/// <summary>Entry point: dispatches to a command (see <see cref="CommandDispatcher"/>).</summary>
public static class Program
{
    /// <summary>Runs the command named by the first argument; returns the process exit code.</summary>
    public static int Main(string[] args) => CommandDispatcher.Run(args, Console.Out, Console.Error);
}
