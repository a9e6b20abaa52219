using System;
using System.Collections.Generic;
using System.IO;
using System.Numerics;

namespace CartoonSim.Scenes;

/// <summary>Reads events CSV written by <see cref="EventWriter"/> (for tests, tools and plotting).</summary>
public static class EventReader
{
    private static readonly CsvTable Table = new(EventWriter.Header, EventWriter.HeaderWithoutOther, "an events");

    /// <summary>Parses events text.</summary>
    /// <exception cref="FormatException">The header or a row is malformed; the message names the line and column.</exception>
    public static IReadOnlyList<EventRow> Parse(string csv) => Table.Parse<EventRow>(csv, ParseRow);

    /// <summary>Reads the events file at <paramref name="path"/>.</summary>
    /// <exception cref="IOException">The file cannot be read (missing, a directory, ...).</exception>
    /// <exception cref="FormatException">The header or a row is malformed.</exception>
    public static IReadOnlyList<EventRow> Load(string path) => Table.Load<EventRow>(path, ParseRow);

    /// <summary>Reads event rows until the end of <paramref name="reader"/>.</summary>
    /// <exception cref="FormatException">The header or a row is malformed; the message names the line and column.</exception>
    public static IReadOnlyList<EventRow> Read(TextReader reader) => Table.Read<EventRow>(reader, ParseRow);

    private static EventRow ParseRow(in CsvRow f)
    {
        CartoonEventKind kind = KindOf(f[2]) ?? throw f.Error(2,
            $"an event trace name ({string.Join(", ", Array.ConvertAll(Enum.GetValues<CartoonEventKind>(), TraceWriter.EventName))})");
        int? collider = f[3].Length == 0 ? null : f.Index(3);
        // Files written before the other column was added still read (their events name no other body).
        return new EventRow(f.Double(0), f.Index(1), kind, collider, new Vector3(f.Float(4), f.Float(5), f.Float(6)),
            new Vector3(f.Float(7), f.Float(8), f.Float(9)), f.Float(10))
        {
            OtherBody = f.WithOther && f[11].Length > 0 ? f.Index(11) : null,
        };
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
