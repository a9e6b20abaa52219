using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Numerics;

namespace CartoonSim.Scenes;

/// <summary>Reads trace CSV written by <see cref="TraceWriter"/> (for tests, tools and plotting).</summary>
public static class TraceReader
{
    private static readonly string[] Columns = TraceWriter.Header.Split(',');
    private static readonly int OldColumnCount = TraceWriter.HeaderWithoutOther.Split(',').Length;

    /// <summary>Parses trace text.</summary>
    /// <exception cref="FormatException">The header or a row is malformed; the message names the line and column.</exception>
    public static IReadOnlyList<TraceRow> Parse(string csv)
    {
        ArgumentNullException.ThrowIfNull(csv);
        using var reader = new StringReader(csv);
        return Read(reader);
    }

    /// <summary>Reads the trace file at <paramref name="path"/>.</summary>
    /// <exception cref="IOException">The file cannot be read (missing, a directory, ...).</exception>
    /// <exception cref="FormatException">The header or a row is malformed.</exception>
    public static IReadOnlyList<TraceRow> Load(string path)
    {
        ArgumentNullException.ThrowIfNull(path);
        if (Directory.Exists(path))
        {
            throw new IOException($"'{path}' is a directory, not a trace file.");
        }

        using var reader = new StreamReader(path);
        return Read(reader);
    }

    /// <summary>Reads trace rows until the end of <paramref name="reader"/>.</summary>
    /// <exception cref="FormatException">The header or a row is malformed; the message names the line and column.</exception>
    public static IReadOnlyList<TraceRow> Read(TextReader reader)
    {
        ArgumentNullException.ThrowIfNull(reader);
        string? header = reader.ReadLine();
        // Traces written before the other column was added still read (their rows have no other bodies).
        bool withOther = header == TraceWriter.Header;
        if (!withOther && header != TraceWriter.HeaderWithoutOther)
        {
            throw new FormatException($"line 1: expected the header '{TraceWriter.Header}', got '{header}'.");
        }

        int columns = withOther ? Columns.Length : OldColumnCount;

        var rows = new List<TraceRow>();
        int lineNumber = 1;
        while (reader.ReadLine() is string line)
        {
            lineNumber++;
            if (line.Length == 0)
            {
                continue;
            }

            string[] f = line.Split(',');
            if (f.Length != columns)
            {
                throw new FormatException($"line {lineNumber}: expected {columns} columns, got {f.Length}.");
            }

            float F(int c) => float.TryParse(f[c], NumberStyles.Float, CultureInfo.InvariantCulture, out float v)
                ? v
                : throw new FormatException($"line {lineNumber}, column {Columns[c]}: expected a number, got '{f[c]}'.");
            double time = double.TryParse(f[0], NumberStyles.Float, CultureInfo.InvariantCulture, out double t)
                ? t
                : throw new FormatException($"line {lineNumber}, column time: expected a number, got '{f[0]}'.");
            int body = int.TryParse(f[1], NumberStyles.None, CultureInfo.InvariantCulture, out int b)
                ? b
                : throw new FormatException($"line {lineNumber}, column body: expected a non-negative integer, got '{f[1]}'.");
            BodyMode mode = f[2] switch
            {
                "free" => BodyMode.FreeSpace,
                "collision" => BodyMode.Collision,
                "rest" => BodyMode.Rest,
                "slide" => BodyMode.Slide,
                _ => throw new FormatException($"line {lineNumber}, column mode: expected free, collision, rest or slide, got '{f[2]}'."),
            };
            rows.Add(new TraceRow(time, body, mode, new Vector3(F(3), F(4), F(5)), new Quaternion(F(6), F(7), F(8), F(9)), F(10), new Vector3(F(11), F(12), F(13)), f[14]) { OtherBodies = withOther ? Others(f[15], f[14], lineNumber) : "" });
        }

        return rows;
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
