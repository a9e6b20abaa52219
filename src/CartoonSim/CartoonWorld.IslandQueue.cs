using System;

namespace CartoonSim;

/// <summary>
/// The island event loop's queue: a binary min-heap of candidate events (a body's own next event, the end of its wait or
/// the edge of its bounds; a pair's time of impact), ordered by time, then own events before pair events, then by body
/// slot or pair position, so the order never depends on when an entry was pushed. An entry is stamped with its body's
/// or pair's version when pushed; a change bumps the version, so stale entries are dropped when they come up (and
/// compacted away when they crowd the heap) instead of being searched for.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>A candidate event: its time, its key (a body slot, or <see cref="PairEntry"/> plus a pair position) and the version it was found for.</summary>
    private struct IslandEntry
    {
        public double Time;
        public long Key;
        public int Stamp;
    }

    /// <summary>Added to a pair's position in an entry's key: pair entries sort after own events at the same time.</summary>
    private const long PairEntry = 1L << 40;

    private IslandEntry[] _heap = new IslandEntry[64];
    private int _heapCount;
    private int[] _ownStamp = [];
    private int[] _pairStamp = new int[16];

    private static bool Earlier(in IslandEntry a, in IslandEntry b) => a.Time < b.Time || (a.Time == b.Time && a.Key < b.Key);

    /// <summary>Room for <paramref name="entries"/> entries: twice the island's bodies and pairs (compaction keeps it there).</summary>
    private void EnsureHeapCapacity(int entries)
    {
        if (_heap.Length < entries)
        {
            Array.Resize(ref _heap, Math.Max(entries, 2 * _heap.Length));
        }
    }

    private void PushEntry(double time, long key, int stamp)
    {
        if (_heapCount == _heap.Length)
        {
            CompactHeap();
            if (_heapCount * 2 > _heap.Length)
            {
                Array.Resize(ref _heap, 2 * _heap.Length);
            }
        }

        var entry = new IslandEntry { Time = time, Key = key, Stamp = stamp };
        int k = _heapCount++;
        while (k > 0)
        {
            int parent = (k - 1) >> 1;
            if (!Earlier(entry, _heap[parent]))
            {
                break;
            }

            _heap[k] = _heap[parent];
            k = parent;
        }

        _heap[k] = entry;
    }

    /// <summary>Takes the earliest entry that is still current; false when none is left.</summary>
    private bool PopCurrent(out IslandEntry entry)
    {
        while (_heapCount > 0)
        {
            entry = _heap[0];
            IslandEntry last = _heap[--_heapCount];
            if (_heapCount > 0)
            {
                SiftDown(0, last);
            }

            if (IsCurrent(entry))
            {
                return true;
            }
        }

        entry = default;
        return false;
    }

    private bool IsCurrent(in IslandEntry e) =>
        e.Key >= PairEntry ? _pairStamp[(int)(e.Key - PairEntry)] == e.Stamp : _ownStamp[(int)e.Key] == e.Stamp;

    private void SiftDown(int k, IslandEntry entry)
    {
        int count = _heapCount;
        while (true)
        {
            int child = 2 * k + 1;
            if (child >= count)
            {
                break;
            }

            if (child + 1 < count && Earlier(_heap[child + 1], _heap[child]))
            {
                child++;
            }

            if (!Earlier(_heap[child], entry))
            {
                break;
            }

            _heap[k] = _heap[child];
            k = child;
        }

        _heap[k] = entry;
    }

    /// <summary>Drops the stale entries and rebuilds the heap from those left (at most one per body and per pair).</summary>
    private void CompactHeap()
    {
        int kept = 0;
        for (int k = 0; k < _heapCount; k++)
        {
            if (IsCurrent(_heap[k]))
            {
                _heap[kept++] = _heap[k];
            }
        }

        _heapCount = kept;
        for (int k = kept / 2 - 1; k >= 0; k--)
        {
            SiftDown(k, _heap[k]);
        }
    }
}
