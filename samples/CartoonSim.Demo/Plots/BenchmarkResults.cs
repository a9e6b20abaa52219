using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;

namespace CartoonSim.Demo.Plots;

/// <summary>
/// The committed BenchmarkDotNet results (docs/data/benchmarks/*-report.csv, copied from
/// BenchmarkDotNet.Artifacts/results after a full run), which both the performance table and its charts read.
/// </summary>
public sealed class BenchmarkResults
{
    /// <summary>The folder, from the repository root.</summary>
    public const string Folder = "docs/data/benchmarks";

    private static readonly string[] ParameterColumns = ["N", "Case", "Workers"];

    private BenchmarkResults(IReadOnlyList<BenchmarkRow> rows) => Rows = rows;

    /// <summary>Every row of every report, by class and then in the report's order.</summary>
    public IReadOnlyList<BenchmarkRow> Rows { get; }

    /// <summary>The row of <paramref name="className"/>'s <paramref name="method"/> at <paramref name="parameter"/>, or null.</summary>
    public BenchmarkRow? Find(string className, string method, string parameter) =>
        Rows.FirstOrDefault(r => r.Class == className && r.Method == method && r.Parameter == parameter);

    /// <summary>Reads every <c>*-report.csv</c> in <paramref name="folder"/>.</summary>
    public static BenchmarkResults Load(string folder)
    {
        string[] files = Directory.GetFiles(folder, "*-report.csv").Order(StringComparer.Ordinal).ToArray();
        if (files.Length == 0)
        {
            throw new FileNotFoundException($"no BenchmarkDotNet CSV report (*-report.csv) in {folder}");
        }

        return new BenchmarkResults(files.SelectMany(ReadReport).ToArray());
    }

    /// <summary>The rows of one report.</summary>
    public static IEnumerable<BenchmarkRow> ReadReport(string path)
    {
        string className = Path.GetFileName(path).Replace("-report.csv", "", StringComparison.Ordinal).Split('.')[^1];
        string[] lines = File.ReadAllLines(path).Where(l => l.Length > 0).ToArray();
        string[] header = Split(lines[0]);
        int Column(string name) => Array.IndexOf(header, name) is var i and >= 0 ? i : throw new FormatException($"{path}: no column '{name}'");
        int method = Column("Method"), median = Column("Median"), perBody = Column("ns/body"), allocated = Column("Allocated");
        int ratio = Array.IndexOf(header, "Ratio");
        // A class timed over several scenes (the parallel step) names the scene beside the method, so its rows stay apart.
        int scene = Array.IndexOf(header, "Scene");
        int[] parameters = ParameterColumns.Select(c => Array.IndexOf(header, c)).Where(i => i >= 0).ToArray();
        if (parameters.Length != 1)
        {
            throw new FormatException($"{path}: expected one parameter column of {string.Join(", ", ParameterColumns)}");
        }

        foreach (string line in lines.Skip(1))
        {
            string[] f = Split(line);
            yield return new BenchmarkRow(
                className,
                scene < 0 ? f[method].Trim('\'') : $"{f[method].Trim('\'')}, {f[scene].Trim('\'', '"')}",
                header[parameters[0]],
                f[parameters[0]],
                Nanoseconds(f[median], path),
                f[median],
                f[perBody] == "NA" ? null : double.Parse(f[perBody], CultureInfo.InvariantCulture),
                ratio < 0 || f[ratio] == "NA" ? null : double.Parse(f[ratio], CultureInfo.InvariantCulture),
                f[allocated]);
        }
    }

    /// <summary>A BenchmarkDotNet time (<c>229.7 μs</c>, <c>1,633.2 μs</c>, <c>26.49 ms</c>) in nanoseconds.</summary>
    public static double Nanoseconds(string time, string where)
    {
        ArgumentNullException.ThrowIfNull(time);
        string[] parts = time.Split(' ');
        double scale = parts.Length == 2 ? parts[1] switch
        {
            "ns" => 1,
            "μs" or "us" => 1e3,
            "ms" => 1e6,
            "s" => 1e9,
            _ => double.NaN,
        } : double.NaN;
        if (double.IsNaN(scale) || !double.TryParse(parts[0], NumberStyles.Float | NumberStyles.AllowThousands, CultureInfo.InvariantCulture, out double value))
        {
            throw new FormatException($"{where}: '{time}' is not a BenchmarkDotNet time");
        }

        return value * scale;
    }

    /// <summary>Splits one CSV line (RFC 4180 quotes).</summary>
    private static string[] Split(string line)
    {
        var fields = new List<string>();
        var field = new StringBuilder();
        bool quoted = false;
        for (int i = 0; i < line.Length; i++)
        {
            char c = line[i];
            if (quoted)
            {
                if (c == '"' && i + 1 < line.Length && line[i + 1] == '"')
                {
                    field.Append('"');
                    i++;
                }
                else if (c == '"')
                {
                    quoted = false;
                }
                else
                {
                    field.Append(c);
                }
            }
            else if (c == '"')
            {
                quoted = true;
            }
            else if (c == ',')
            {
                fields.Add(field.ToString());
                field.Clear();
            }
            else
            {
                field.Append(c);
            }
        }

        fields.Add(field.ToString());
        return fields.ToArray();
    }
}
