using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;

namespace CartoonSim.Scenes;

/// <summary>
/// The CSV layout the trace and events writers share: one fixed header line (or the header written before the
/// <c>other</c> column was added), then rows of exactly that many comma-separated fields; blank lines are skipped.
/// Every error names the line and, for a field, its column.
/// </summary>
internal sealed class CsvTable
{
    private readonly string[] columns;
    private readonly string header;
    private readonly string headerWithoutOther;
    private readonly int oldColumnCount;
    private readonly string fileKind;

    /// <summary>Creates the layout of one file kind (<paramref name="fileKind"/> reads "a trace", "an events", ...).</summary>
    public CsvTable(string header, string headerWithoutOther, string fileKind)
    {
        this.header = header;
        this.headerWithoutOther = headerWithoutOther;
        this.fileKind = fileKind;
        columns = header.Split(',');
        oldColumnCount = headerWithoutOther.Split(',').Length;
    }

    /// <summary>Parses one row's fields into a record.</summary>
    public delegate T RowParser<T>(in CsvRow row);

    /// <summary>Parses CSV text.</summary>
    public IReadOnlyList<T> Parse<T>(string csv, RowParser<T> parse)
    {
        ArgumentNullException.ThrowIfNull(csv);
        using var reader = new StringReader(csv);
        return Read(reader, parse);
    }

    /// <summary>Reads the file at <paramref name="path"/>; a directory is an <see cref="IOException"/>, not a missing file.</summary>
    public IReadOnlyList<T> Load<T>(string path, RowParser<T> parse)
    {
        ArgumentNullException.ThrowIfNull(path);
        if (Directory.Exists(path))
        {
            throw new IOException($"'{path}' is a directory, not {fileKind} file.");
        }

        using var reader = new StreamReader(path);
        return Read(reader, parse);
    }

    /// <summary>Reads rows until the end of <paramref name="reader"/>.</summary>
    public IReadOnlyList<T> Read<T>(TextReader reader, RowParser<T> parse)
    {
        ArgumentNullException.ThrowIfNull(reader);
        string? first = reader.ReadLine();
        // Files written before the other column was added still read; their rows report WithOther = false.
        bool withOther = first == header;
        if (!withOther && first != headerWithoutOther)
        {
            throw new FormatException($"line 1: expected the header '{header}', got '{first}'.");
        }

        int count = withOther ? columns.Length : oldColumnCount;
        var rows = new List<T>();
        int lineNumber = 1;
        while (reader.ReadLine() is string line)
        {
            lineNumber++;
            if (line.Length == 0)
            {
                continue;
            }

            string[] fields = line.Split(',');
            if (fields.Length != count)
            {
                throw new FormatException($"line {lineNumber}: expected {count} columns, got {fields.Length}.");
            }

            rows.Add(parse(new CsvRow(fields, columns, lineNumber, withOther)));
        }

        return rows;
    }
}

/// <summary>One row's fields with parsers that name the line and column of a malformed field.</summary>
internal readonly struct CsvRow(string[] fields, string[] columns, int lineNumber, bool withOther)
{
    /// <summary>The 1-based line number in the file.</summary>
    public int Line => lineNumber;

    /// <summary>Whether the file has the <c>other</c> column.</summary>
    public bool WithOther => withOther;

    /// <summary>The raw text of column <paramref name="c"/>.</summary>
    public string this[int c] => fields[c];

    /// <summary>Column <paramref name="c"/> as a float.</summary>
    public float Float(int c) => float.TryParse(fields[c], NumberStyles.Float, CultureInfo.InvariantCulture, out float v)
        ? v
        : throw Error(c, "a number");

    /// <summary>Column <paramref name="c"/> as a double.</summary>
    public double Double(int c) => double.TryParse(fields[c], NumberStyles.Float, CultureInfo.InvariantCulture, out double v)
        ? v
        : throw Error(c, "a number");

    /// <summary>Column <paramref name="c"/> as a non-negative integer.</summary>
    public int Index(int c) => int.TryParse(fields[c], NumberStyles.None, CultureInfo.InvariantCulture, out int v)
        ? v
        : throw Error(c, "a non-negative integer");

    /// <summary>An error naming this row's line, column <paramref name="c"/>, what it expected and what it got.</summary>
    public FormatException Error(int c, string expected) =>
        new($"line {lineNumber}, column {columns[c]}: expected {expected}, got '{fields[c]}'.");
}
