using System;
using System.Globalization;

namespace CartoonSim.Demo.Interactive;

/// <summary>
/// How long <c>world.Step</c> took over the last steps (every view of one step together), for the panel's readout in
/// microseconds: a step of the paper's scenes costs a few µs, which milliseconds would show as 0.00x.
/// </summary>
public sealed class StepTiming
{
    private readonly double[] _microseconds;
    private int _count;

    /// <summary>Keeps the last <paramref name="window"/> steps (at least 1).</summary>
    public StepTiming(int window = 120)
    {
        ArgumentOutOfRangeException.ThrowIfLessThan(window, 1);
        _microseconds = new double[window];
    }

    /// <summary>Steps the average covers at most.</summary>
    public int Window => _microseconds.Length;

    /// <summary>Steps recorded since the last <see cref="Clear"/>, up to <see cref="Window"/>.</summary>
    public int Samples => Math.Min(_count, _microseconds.Length);

    /// <summary>The last step's duration (µs); 0 before the first.</summary>
    public double LastMicroseconds { get; private set; }

    /// <summary>The mean duration of the last <see cref="Samples"/> steps (µs); 0 before the first.</summary>
    public double AverageMicroseconds
    {
        get
        {
            int n = Samples;
            double sum = 0;
            for (int i = 0; i < n; i++)
            {
                sum += _microseconds[i];
            }

            return n == 0 ? 0 : sum / n;
        }
    }

    /// <summary>Records one step's duration.</summary>
    public void Add(TimeSpan elapsed)
    {
        double us = elapsed.Ticks / (double)TimeSpan.TicksPerMicrosecond;
        LastMicroseconds = us;
        _microseconds[_count % _microseconds.Length] = us;
        _count = _count == int.MaxValue ? _microseconds.Length : _count + 1;
    }

    /// <summary>Forgets every recorded step (a new scene).</summary>
    public void Clear()
    {
        _count = 0;
        LastMicroseconds = 0;
    }

    /// <summary>The panel line, e.g. <c>world.Step 4.2 µs (avg 3.9 µs over 120)</c>: the last step and the mean of the last <see cref="Samples"/>.</summary>
    public string Describe() => string.Create(
        CultureInfo.InvariantCulture,
        $"world.Step {LastMicroseconds:F1} \u00b5s (avg {AverageMicroseconds:F1} \u00b5s over {Samples})");
}
