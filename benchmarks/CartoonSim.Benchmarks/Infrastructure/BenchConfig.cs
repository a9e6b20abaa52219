using System;
using BenchmarkDotNet.Columns;
using BenchmarkDotNet.Configs;
using BenchmarkDotNet.Diagnosers;
using BenchmarkDotNet.Filters;
using BenchmarkDotNet.Jobs;
using BenchmarkDotNet.Reports;
using BenchmarkDotNet.Toolchains.InProcess.Emit;
using Perfolizer.Horology;

namespace CartoonSim.Benchmarks.Infrastructure;

/// <summary>The suite's configuration: a short job (the machine is small and shared), the memory diagnoser and the ns/body column.</summary>
public static class BenchConfig
{
    /// <summary>
    /// The timed job: one process, 3 warm-up and 12 measured iterations of about 250 ms each. Shorter than BDN's
    /// default job so the whole suite runs in a few minutes, long enough that the median is stable on a busy machine.
    /// </summary>
    public static Job Quick => Job.Default
        .WithId("Quick")
        .WithLaunchCount(1)
        .WithWarmupCount(3)
        .WithIterationCount(12)
        .WithIterationTime(TimeInterval.FromMilliseconds(250));

    /// <summary>BDN's Dry job (one invocation, no warm-up) run in process: checks every benchmark runs, times nothing.</summary>
    public static Job Smoke => Job.Dry.WithToolchain(InProcessEmitToolchain.Instance).WithId("Smoke");

    public static IConfig Create(bool smoke)
    {
        ManualConfig config = ManualConfig.CreateEmpty()
            .AddJob(smoke ? Smoke : Quick)
            .AddDiagnoser(MemoryDiagnoser.Default)
            .AddColumnProvider(DefaultColumnProviders.Instance)
            .AddColumn(StatisticColumn.Median, new PerBodyColumn())
            .AddLogger(BenchmarkDotNet.Loggers.ConsoleLogger.Default)
            .AddExporter(BenchmarkDotNet.Exporters.MarkdownExporter.GitHub)
            .AddExporter(BenchmarkDotNet.Exporters.Csv.CsvExporter.Default)
            .WithSummaryStyle(SummaryStyle.Default.WithRatioStyle(RatioStyle.Value))
            .WithOrderer(new BenchmarkDotNet.Order.DefaultOrderer(BenchmarkDotNet.Order.SummaryOrderPolicy.Declared))
            .WithOptions(ConfigOptions.DisableLogFile);
        return config;
    }
}
