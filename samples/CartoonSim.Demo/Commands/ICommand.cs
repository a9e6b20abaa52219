using System.IO;

namespace CartoonSim.Demo.Commands;

/// <summary>One demo command. Commands parse and validate all their arguments before doing any work.</summary>
public interface ICommand
{
    /// <summary>The name typed on the command line.</summary>
    string Name { get; }

    /// <summary>The usage line.</summary>
    string Usage { get; }

    /// <summary>One line saying what it does.</summary>
    string Summary { get; }

    /// <summary>Runs with the arguments after the command name; returns an exit code (<see cref="ExitCodes"/>).</summary>
    int Run(string[] args, TextWriter stdout, TextWriter stderr);
}
