using System.IO;

namespace CartoonSim.Demo.Interactive;

/// <summary>The interactive demo window.</summary>
public static class DemoApp
{
    /// <summary>Runs the window until it is closed; returns the exit code.</summary>
    public static int Run(DefaultOptions options, TextWriter stdout, TextWriter stderr) => HeadlessDefault.Run(options, stdout, stderr);
}
