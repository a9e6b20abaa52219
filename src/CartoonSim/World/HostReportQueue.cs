using System;
using System.Collections.Generic;
using System.Threading;

namespace CartoonSim.World;

/// <summary>
/// The reports hosts send between steps, from any thread (a physics engine's contact callback may run on its workers and
/// during its own step). Adding takes a short lock; the step swaps the two buffers under the same lock and reads its half
/// alone, so nothing is copied and, once the buffers have grown to the largest burst, nothing is allocated.
/// </summary>
internal sealed class HostReportQueue
{
    private readonly object _lock = new();
    private HostReport[] _filling = new HostReport[16];
    private HostReport[] _draining = new HostReport[16];
    private int _count;

    /// <summary>Queues a report (thread-safe).</summary>
    public void Add(in HostReport report)
    {
        lock (_lock)
        {
            if (_count == _filling.Length)
            {
                Array.Resize(ref _filling, _filling.Length * 2);
            }

            _filling[_count++] = report;
        }
    }

    /// <summary>Takes every queued report, sorted into a deterministic order (body, kind, strongest first), whatever order the threads added them in.</summary>
    public Span<HostReport> Drain()
    {
        int count;
        lock (_lock)
        {
            (_filling, _draining) = (_draining, _filling);
            count = _count;
            _count = 0;
        }

        Span<HostReport> taken = _draining.AsSpan(0, count);
        if (count > 1)
        {
            taken.Sort(default(ReportOrder));
        }

        return taken;
    }

    /// <summary>Reports waiting for the next step (approximate while other threads add).</summary>
    public int Count => Volatile.Read(ref _count);

    private readonly struct ReportOrder : IComparer<HostReport>
    {
        public int Compare(HostReport a, HostReport b)
        {
            int c = a.Body.Index1.CompareTo(b.Body.Index1);
            if (c != 0)
            {
                return c;
            }

            c = a.Kind.CompareTo(b.Kind);
            if (c != 0)
            {
                return c;
            }

            c = b.ApproachSpeed.CompareTo(a.ApproachSpeed);
            if (c != 0)
            {
                return c;
            }

            c = a.Point.X.CompareTo(b.Point.X);
            if (c != 0)
            {
                return c;
            }

            c = a.Point.Y.CompareTo(b.Point.Y);
            if (c != 0)
            {
                return c;
            }

            c = a.Point.Z.CompareTo(b.Point.Z);
            if (c != 0)
            {
                return c;
            }

            c = a.Normal.X.CompareTo(b.Normal.X);
            return c != 0 ? c : a.Normal.Y.CompareTo(b.Normal.Y) != 0 ? a.Normal.Y.CompareTo(b.Normal.Y) : a.Normal.Z.CompareTo(b.Normal.Z);
        }
    }
}
