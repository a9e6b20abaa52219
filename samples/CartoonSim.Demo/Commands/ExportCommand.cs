using System;
using System.IO;
using CartoonSim.Scenes;

namespace CartoonSim.Demo.Commands;

/// <summary><c>export</c>: writes every shipped scene file (<see cref="ShippedScenes"/>) from its <see cref="SceneLibrary"/> builder.</summary>
public sealed class ExportCommand : ICommand
{
    /// <inheritdoc />
    public string Name => "export";

    /// <inheritdoc />
    public string Usage => "export --out DIR";

    /// <inheritdoc />
    public string Summary => "Writes the shipped scene files (figure1.json, ...) from SceneLibrary into DIR (samples/scenes to refresh them).";

    /// <inheritdoc />
    public int Run(string[] args, TextWriter stdout, TextWriter stderr)
    {
        string outDir;
        try
        {
            outDir = new OptionSet(args, "--out").Required("--out");
        }
        catch (UsageException ex)
        {
            stderr.WriteLine($"error: {ex.Message}");
            stderr.WriteLine($"usage: {Usage}");
            return ExitCodes.Usage;
        }

        try
        {
            Directory.CreateDirectory(outDir);
            foreach (var (fileName, build) in ShippedScenes.All)
            {
                string path = Path.Combine(outDir, fileName);
                SceneWriter.Save(build(), path);
                stdout.WriteLine($"wrote {path}");
            }
        }
        catch (Exception ex) when (ex is IOException or UnauthorizedAccessException)
        {
            stderr.WriteLine($"error: export to '{outDir}' failed: {ex.Message}");
            return ExitCodes.Failure;
        }

        return ExitCodes.Ok;
    }
}
