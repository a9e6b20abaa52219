using System;
using System.Collections.Generic;
using System.IO;
using CartoonSim.Demo.Commands;
using CartoonSim.Demo.Headless;
using CartoonSim.Rendering;
using CartoonSim.Scenes;

namespace CartoonSim.Demo;

/// <summary>The main command without a display: one strobe picture of the start scene, path printed.</summary>
public static class HeadlessDefault
{
    /// <summary>Renders and writes the picture; returns the exit code.</summary>
    public static int Run(DefaultOptions options, TextWriter stdout, TextWriter stderr)
    {
        ArgumentNullException.ThrowIfNull(options);
        ArgumentNullException.ThrowIfNull(stdout);
        ArgumentNullException.ThrowIfNull(stderr);
        string sceneArg = options.Scene ?? SceneFiles.Shipped("figure1.json") ?? "figure1.json";
        SceneDef scene;
        if (options.Scene is null && !File.Exists(sceneArg))
        {
            scene = SceneLibrary.Figure1(); // no samples/scenes folder near the program: the same scene from the library
        }
        else
        {
            int code = SceneFiles.TryLoad(sceneArg, stderr, out List<(string Path, SceneDef Scene)> loaded);
            if (code != ExitCodes.Ok)
            {
                return code;
            }

            scene = loaded[0].Scene;
        }

        (int width, int height) = options.Size ?? (800, 500);
        string path = Path.GetFullPath(options.Out ?? Path.Combine("out", scene.Name + "-strobe.png"));
        stdout.WriteLine($"no display{(GlHost.HasDisplay() ? " requested (--headless)" : " found")}: rendering '{scene.Name}' headless");
        using GlHost? host = RenderCommand.StartHeadless(width, height, 4, stderr);
        if (host is null)
        {
            return ExitCodes.Failure;
        }

        try
        {
            using var pictures = new PictureRenderer(host);
            StrobeOptions strobe = scene.Name == "figure1"
                ? FigureRecipes.Figure1Options
                : new StrobeOptions { EveryFrames = 10, AtEvents = true, To = 3 };
            StrobeResult result = pictures.RenderStrobe([scene], strobe, width, height);
            PngWriter.Write(path, result.Image);
            stdout.WriteLine($"wrote {path}");
            stdout.WriteLine($"({result.Ghosts} poses of {strobe.To:0.##} s composited; 'render --help' for frames, 'simulate' for a CSV trace)");
        }
        catch (Exception ex) when (ex is IOException or UnauthorizedAccessException)
        {
            stderr.WriteLine($"error: cannot write '{path}': {ex.Message}");
            return ExitCodes.Failure;
        }

        return ExitCodes.Ok;
    }
}
