using System.Globalization;
using BenchmarkDotNet.Columns;
using BenchmarkDotNet.Reports;
using BenchmarkDotNet.Running;

namespace CartoonSim.Benchmarks.Infrastructure;

/// <summary>Median time of one Step divided by the number of bodies (parameter <c>N</c>, or an <see cref="IBodyCount"/> parameter).</summary>
public sealed class PerBodyColumn : IColumn
{
    public string Id => "NsPerBody";

    public string ColumnName => "ns/body";

    public bool AlwaysShow => true;

    public ColumnCategory Category => ColumnCategory.Custom;

    public int PriorityInCategory => 0;

    public bool IsNumeric => true;

    public UnitType UnitType => UnitType.Dimensionless;

    public string Legend => "Median time of one Step (ns) divided by the number of moving bodies";

    public static int? BodyCount(BenchmarkCase benchmarkCase)
    {
        foreach (var parameter in benchmarkCase.Parameters.Items)
        {
            if (parameter.Name == "N" && parameter.Value is int n)
            {
                return n;
            }

            if (parameter.Value is IBodyCount count)
            {
                return count.Bodies;
            }
        }

        return null;
    }

    public string GetValue(Summary summary, BenchmarkCase benchmarkCase) => GetValue(summary, benchmarkCase, summary.Style);

    public string GetValue(Summary summary, BenchmarkCase benchmarkCase, SummaryStyle style)
    {
        var report = summary[benchmarkCase];
        int? bodies = BodyCount(benchmarkCase);
        if (report?.ResultStatistics is null || bodies is not > 0)
        {
            return "NA";
        }

        double perBody = report.ResultStatistics.Median / bodies.Value;
        return perBody.ToString(perBody < 10 ? "0.00" : "0.0", CultureInfo.InvariantCulture);
    }

    public bool IsAvailable(Summary summary) => true;

    public bool IsDefault(Summary summary, BenchmarkCase benchmarkCase) => false;

    public override string ToString() => ColumnName;
}
