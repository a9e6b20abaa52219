using System;
using System.Threading;

namespace CartoonSim.World;

/// <summary>
/// The reports hosts send between steps, from any thread (a physics engine's contact callback may run on its workers and
/// during its own step). Adding takes a short lock; the step swaps the two buffers under the same lock and reads its half
/// alone, so nothing is copied and, once the buffers have grown to the largest burst, nothing is allocated.
/// </summary>
internal sealed partial class HostReportQueue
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
            HeapSort(taken);
        }

        return taken;
    }

    /// <summary>In-place heap sort by <see cref="ReportOrder"/> (the library sort boxes per comparison for this comparer).</summary>
    private static void HeapSort(Span<HostReport> items)
    {
        var order = default(ReportOrder);
        int n = items.Length;
        for (int root = n / 2 - 1; root >= 0; root--)
        {
            SiftDown(items, root, n, order);
        }

        for (int end = n - 1; end > 0; end--)
        {
            (items[0], items[end]) = (items[end], items[0]);
            SiftDown(items, 0, end, order);
        }
    }

    private static void SiftDown(Span<HostReport> items, int root, int count, ReportOrder order)
    {
        while (true)
        {
            int child = 2 * root + 1;
            if (child >= count)
            {
                return;
            }

            if (child + 1 < count && order.Compare(items[child + 1], items[child]) > 0)
            {
                child++;
            }

            if (order.Compare(items[root], items[child]) >= 0)
            {
                return;
            }

            (items[root], items[child]) = (items[child], items[root]);
            root = child;
        }
    }

    /// <summary>Reports waiting for the next step (approximate while other threads add).</summary>
    public int Count => Volatile.Read(ref _count);

    private readonly struct ReportOrder
    {
        public int Compare(in HostReport a, in HostReport b)
        {
            int c = a.Body.Index1.CompareTo(b.Body.Index1);
            if (c != 0)
            {
                return c;
            }

            c = ((byte)a.Kind).CompareTo((byte)b.Kind);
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
