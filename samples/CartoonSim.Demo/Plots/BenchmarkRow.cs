namespace CartoonSim.Demo.Plots;

/// <summary>One row of a BenchmarkDotNet CSV report (<c>*-report.csv</c>): one method at one parameter value.</summary>
/// <param name="Class">The benchmark class without namespace, e.g. <c>BallInBoxBenchmarks</c>.</param>
/// <param name="Method">The method's display name (<c>CartoonSim</c>, <c>Jitter2</c>, <c>floor SoA SIMD</c>, <c>Step</c>).</param>
/// <param name="ParameterName">The case's column: <c>N</c> (bodies), <c>Case</c> (Breakout's balls x blocks) or <c>Workers</c>.</param>
/// <param name="Parameter">The case: the value of that column, as written.</param>
/// <param name="MedianNanoseconds">Median time of one call, ns.</param>
/// <param name="Median">The median as BenchmarkDotNet wrote it, e.g. <c>229.7 μs</c>.</param>
/// <param name="NanosecondsPerBody">The suite's <c>ns/body</c> column, or null where it is NA.</param>
/// <param name="Ratio">BenchmarkDotNet's <c>Ratio</c> to the class's baseline method, or null where the class has none.</param>
/// <param name="Allocated">Bytes allocated per call, as written (<c>0 B</c>).</param>
public sealed record BenchmarkRow(string Class, string Method, string ParameterName, string Parameter, double MedianNanoseconds, string Median, double? NanosecondsPerBody, double? Ratio, string Allocated);
