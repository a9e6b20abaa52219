using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Numerics;

namespace CartoonSim.Scenes;

/// <summary>Reads events CSV written by <see cref="EventWriter"/> (for tests, tools and plotting).</summary>
public static class EventReader
{
    private static readonly string[] Columns = EventWriter.Header.Split(',');
    private static readonly int OldColumnCount = EventWriter.HeaderWithoutOther.Split(',').Length;

    /// <summary>Parses events text.</summary>
    /// <exception cref="FormatException">The header or a row is malformed; the message names the line and column.</exception>
    public static IReadOnlyList<EventRow> Parse(string csv)
    {
        ArgumentNullException.ThrowIfNull(csv);
        using var reader = new StringReader(csv);
        return Read(reader);
    }

    /// <summary>Reads the events file at <paramref name="path"/>.</summary>
    /// <exception cref="IOException">The file cannot be read (missing, a directory, ...).</exception>
    /// <exception cref="FormatException">The header or a row is malformed.</exception>
    public static IReadOnlyList<EventRow> Load(string path)
    {
        ArgumentNullException.ThrowIfNull(path);
        if (Directory.Exists(path))
        {
            throw new IOException($"'{path}' is a directory, not an events file.");
        }

        using var reader = new StreamReader(path);
        return Read(reader);
    }

    /// <summary>Reads event rows until the end of <paramref name="reader"/>.</summary>
    /// <exception cref="FormatException">The header or a row is malformed; the message names the line and column.</exception>
    public static IReadOnlyList<EventRow> Read(TextReader reader)
    {
        ArgumentNullException.ThrowIfNull(reader);
        string? header = reader.ReadLine();
        // Files written before the other column was added still read (their events name no other body).
        bool withOther = header == EventWriter.Header;
        if (!withOther && header != EventWriter.HeaderWithoutOther)
        {
            throw new FormatException($"line 1: expected the header '{EventWriter.Header}', got '{header}'.");
        }

        int columns = withOther ? Columns.Length : OldColumnCount;

        var rows = new List<EventRow>();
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
            int Index(int c) => int.TryParse(f[c], NumberStyles.None, CultureInfo.InvariantCulture, out int v)
                ? v
                : throw new FormatException($"line {lineNumber}, column {Columns[c]}: expected a non-negative integer, got '{f[c]}'.");
            double time = double.TryParse(f[0], NumberStyles.Float, CultureInfo.InvariantCulture, out double t)
                ? t
                : throw new FormatException($"line {lineNumber}, column time: expected a number, got '{f[0]}'.");
            CartoonEventKind kind = KindOf(f[2]) ?? throw new FormatException(
                $"line {lineNumber}, column kind: expected an event trace name ({string.Join(", ", Array.ConvertAll(Enum.GetValues<CartoonEventKind>(), TraceWriter.EventName))}), got '{f[2]}'.");
            int? collider = f[3].Length == 0 ? null : Index(3);
            rows.Add(new EventRow(time, Index(1), kind, collider, new Vector3(F(4), F(5), F(6)), new Vector3(F(7), F(8), F(9)), F(10)) { OtherBody = withOther && f[11].Length > 0 ? Index(11) : null });
        }

        return rows;
    }

    private static CartoonEventKind? KindOf(string name)
    {
        foreach (CartoonEventKind kind in Enum.GetValues<CartoonEventKind>())
        {
            if (TraceWriter.EventName(kind) == name)
            {
                return kind;
            }
        }

        return null;
    }
}
