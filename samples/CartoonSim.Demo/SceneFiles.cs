using System;
using System.Collections.Generic;
using System.IO;
using CartoonSim.Scenes;

namespace CartoonSim.Demo;

/// <summary>Finds and loads scene files for the picture and interactive commands.</summary>
public static class SceneFiles
{
    /// <summary>
    /// A scene argument as a path: an existing file as given, else a shipped scene by name ("figure1" or
    /// "figure1.json" in samples/scenes), else the argument unchanged (loading then reports it missing).
    /// </summary>
    public static string Resolve(string arg)
    {
        ArgumentNullException.ThrowIfNull(arg);
        if (File.Exists(arg))
        {
            return arg;
        }

        string? dir = RepoPaths.FindScenesDirectory();
        if (dir is not null && arg.IndexOfAny(['/', '\\']) < 0)
        {
            foreach (string name in (ReadOnlySpan<string>)[arg, arg + ".json"])
            {
                string candidate = Path.Combine(dir, name);
                if (File.Exists(candidate))
                {
                    return candidate;
                }
            }
        }

        return arg;
    }

    /// <summary>The shipped scene file named <paramref name="fileName"/> (e.g. "figure1.json"), or null when no samples/scenes folder is found.</summary>
    public static string? Shipped(string fileName)
    {
        string? dir = RepoPaths.FindScenesDirectory();
        return dir is null ? null : Path.Combine(dir, fileName);
    }

    /// <summary>
    /// Loads one scene file and builds its world (hull and collider validation happens there); on failure writes the
    /// reason to <paramref name="stderr"/> and returns the exit code, else <see cref="ExitCodes.Ok"/>.
    /// </summary>
    public static int TryBuild(string path, TextWriter stderr, out SceneDef? scene, out SceneInstance? instance)
    {
        ArgumentNullException.ThrowIfNull(path);
        ArgumentNullException.ThrowIfNull(stderr);
        scene = null;
        instance = null;
        try
        {
            scene = SceneReader.Load(path);
            instance = scene.CreateWorld();
            return ExitCodes.Ok;
        }
        catch (SceneFormatException ex)
        {
            stderr.WriteLine($"error: invalid scene: {ex.Message}");
            return ExitCodes.BadScene;
        }
        catch (ArgumentException ex)
        {
            stderr.WriteLine($"error: invalid scene {path}: {ex.Message}");
            return ExitCodes.BadScene;
        }
        catch (Exception ex) when (ex is IOException or UnauthorizedAccessException)
        {
            stderr.WriteLine($"error: cannot read scene '{path}': {ex.Message}");
            return ExitCodes.Failure;
        }
    }

    /// <summary>
    /// Loads and validates one or more comma-separated scene files (each also resolved by <see cref="Resolve"/>);
    /// on failure writes the reason to <paramref name="stderr"/> and returns the exit code, else <see cref="ExitCodes.Ok"/>.
    /// </summary>
    public static int TryLoad(string list, TextWriter stderr, out List<(string Path, SceneDef Scene)> scenes)
    {
        ArgumentNullException.ThrowIfNull(list);
        ArgumentNullException.ThrowIfNull(stderr);
        scenes = new List<(string, SceneDef)>();
        foreach (string part in list.Split(',', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries))
        {
            string path = Resolve(part);
            int code = TryBuild(path, stderr, out SceneDef? scene, out _);
            if (code != ExitCodes.Ok)
            {
                return code;
            }

            scenes.Add((path, scene!));
        }

        if (scenes.Count == 0)
        {
            stderr.WriteLine("error: no scene file given.");
            return ExitCodes.Usage;
        }

        return ExitCodes.Ok;
    }
}
