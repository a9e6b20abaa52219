using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Numerics;

namespace CartoonSim.Scenes;

/// <summary>Reads trace CSV written by <see cref="TraceWriter"/> (for tests, tools and plotting).</summary>
public static class TraceReader
{
    private static readonly CsvTable Table = new(TraceWriter.Header, TraceWriter.HeaderWithoutOther, "a trace");

    /// <summary>Parses trace text.</summary>
    /// <exception cref="FormatException">The header or a row is malformed; the message names the line and column.</exception>
    public static IReadOnlyList<TraceRow> Parse(string csv) => Table.Parse<TraceRow>(csv, ParseRow);

    /// <summary>Reads the trace file at <paramref name="path"/>.</summary>
    /// <exception cref="IOException">The file cannot be read (missing, a directory, ...).</exception>
    /// <exception cref="FormatException">The header or a row is malformed.</exception>
    public static IReadOnlyList<TraceRow> Load(string path) => Table.Load<TraceRow>(path, ParseRow);

    /// <summary>Reads trace rows until the end of <paramref name="reader"/>.</summary>
    /// <exception cref="FormatException">The header or a row is malformed; the message names the line and column.</exception>
    public static IReadOnlyList<TraceRow> Read(TextReader reader) => Table.Read<TraceRow>(reader, ParseRow);

    private static TraceRow ParseRow(in CsvRow f)
    {
        BodyMode mode = f[2] switch
        {
            "free" => BodyMode.FreeSpace,
            "collision" => BodyMode.Collision,
            "rest" => BodyMode.Rest,
            "slide" => BodyMode.Slide,
            _ => throw f.Error(2, "free, collision, rest or slide"),
        };
        // Traces written before the other column was added still read (their rows have no other bodies).
        return new TraceRow(f.Double(0), f.Index(1), mode, new Vector3(f.Float(3), f.Float(4), f.Float(5)),
            new Quaternion(f.Float(6), f.Float(7), f.Float(8), f.Float(9)), f.Float(10),
            new Vector3(f.Float(11), f.Float(12), f.Float(13)), f[14])
        {
            OtherBodies = f.WithOther ? Others(f[15], f[14], f.Line) : "",
        };
    }

    /// <summary>Checks an <c>other</c> field: empty, or one entry (empty or a body index) per event of the row.</summary>
    private static string Others(string others, string events, int lineNumber)
    {
        if (others.Length == 0)
        {
            return others;
        }

        string[] entries = others.Split(';');
        int eventCount = events.Length == 0 ? 0 : events.Split(';').Length;
        if (entries.Length != eventCount)
        {
            throw new FormatException($"line {lineNumber}, column other: expected one entry per event ({eventCount}), got {entries.Length}.");
        }

        foreach (string entry in entries)
        {
            if (entry.Length > 0 && !int.TryParse(entry, NumberStyles.None, CultureInfo.InvariantCulture, out _))
            {
                throw new FormatException($"line {lineNumber}, column other: expected body indices joined with ';', got '{others}'.");
            }
        }

        return others;
    }
}
