using System;

namespace CartoonSim.Scenes;

/// <summary>
/// A scene file is not valid JSON or does not follow the scene format. The message names the file, the JSON path
/// of the offending field (for example <c>bodies[2].style.restitution</c>) and what was expected.
/// </summary>
public sealed class SceneFormatException : FormatException
{
    /// <summary>Creates the exception; the message becomes <c>"{fileName}: {jsonPath}: {problem}"</c>.</summary>
    public SceneFormatException(string fileName, string jsonPath, string problem, Exception? innerException = null)
        : base($"{fileName}: {jsonPath}: {problem}", innerException)
    {
        FileName = fileName;
        JsonPath = jsonPath;
        Problem = problem;
    }

    /// <summary>The file (or label) given to the reader.</summary>
    public string FileName { get; }

    /// <summary>JSON path of the bad field, <c>$</c> for the document itself, or <c>line N</c> for a syntax error.</summary>
    public string JsonPath { get; }

    /// <summary>What was wrong and what was expected, without the file name and path.</summary>
    public string Problem { get; }
}
