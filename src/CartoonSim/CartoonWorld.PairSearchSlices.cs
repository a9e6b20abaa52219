using System;
using CartoonSim.Collision;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// An island pair's time-of-impact search in slices: a search runs only until it has proved the pair apart past the
/// earliest entry of the island queue (the next thing that may change either body), and pauses there with its state kept
/// and an entry in the queue at the instant it reached; it goes on only when that entry comes up, again up to the next
/// entry. A search whose pair changes first (either body's motion changed: its stamp moved on) is dropped without
/// spending the rest. Paused or not, a search takes the same steps and gives the same result, and its entry never comes
/// up later than the result's would (the pair is proved apart up to the pause, so the result lies at or after it): the
/// loop applies the same events in the same order.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>A paused pair search: the pair's paths as they were drawn, where the search stands, its start and horizon.</summary>
    private struct PausedSearch
    {
        public BodyPair Pair;
        public ToiProgress Progress;
        public double Start;
        public double Horizon;
    }

    private PausedSearch[] _paused = new PausedSearch[8];
    private int[] _pairPaused = new int[16];
    private int[] _pausedFree = new int[8];
    private int _pausedFreeCount;
    private int _pausedHigh;

    /// <summary>Whether island pair searches run in slices (tests switch it off: every search then runs to its end at once).</summary>
    internal bool SlicedPairSearches { get; set; } = true;

    /// <summary>Iterations the island loops' pair searches spent so far (diagnostics; not state).</summary>
    internal long IslandSearchIterations;

    /// <summary>No pair of island pairs [<paramref name="first"/>, <paramref name="last"/>) has a paused search.</summary>
    private void ResetPausedSearches(int first, int last)
    {
        if (_pairPaused.Length < _islandPairs.Length)
        {
            Array.Resize(ref _pairPaused, _islandPairs.Length);
        }

        for (int q = first; q < last; q++)
        {
            _pairPaused[q] = -1;
        }

        _pausedFreeCount = 0;
        _pausedHigh = 0;
    }

    /// <summary>Drops pair <paramref name="q"/>'s paused search, if it has one (the pair is searched again, or needs no search).</summary>
    private void DropPausedSearch(int q)
    {
        int slot = _pairPaused[q];
        if (slot < 0)
        {
            return;
        }

        _pairPaused[q] = -1;
        _pausedFree[_pausedFreeCount++] = slot;
    }

    /// <summary>
    /// True when pair <paramref name="pair"/>'s search may pause: each body's path reads nothing but its own state, which
    /// only its own changes touch (held still, free, or squashing against a collider or a contact frame). A path on a body
    /// support (resting, sliding, or squashing on another body) reads that body's state as it is when evaluated: its
    /// search runs to its end at once, as it always did.
    /// </summary>
    private bool MayPause(in BodyPair pair) =>
        SlicedPairSearches && PathKeepsToItself(pair.A, pair.BodyA) && PathKeepsToItself(pair.B, pair.BodyB);

    private bool PathKeepsToItself(in BodyPath path, int i) =>
        path.Still || path.Mode == BodyMode.FreeSpace || (path.Mode == BodyMode.Collision && _collision[i].Surface.Kind != SurfaceKind.Body);

    /// <summary>
    /// Runs pair <paramref name="q"/>'s search (<paramref name="pair"/> from world time <paramref name="t"/> over
    /// <paramref name="horizon"/>, its progress at local time 0 given) to past the queue's earliest entry; paused, it is
    /// kept and queued at the instant it reached. True with <paramref name="r"/> when it ended.
    /// </summary>
    private bool StartPairSearch(int q, ref BodyPair pair, double t, double horizon, ref ToiProgress progress, int stamp, out ToiResult r)
    {
        // A pair overlapping where the search starts is a contact at t whatever the search finds: not paused.
        double pauseAfter = MayPause(pair) && !(progress.StartSeparation < -TimeOfImpact.Slack) ? NextQueuedTime() - t : double.PositiveInfinity;
        bool done = TimeOfImpact.Run(ref pair, horizon, ref progress, out r, PendingTouchSteps, 0f, pauseAfter);
        if (done)
        {
            IslandSearchIterations += r.Iterations;
            return true;
        }

        int slot;
        if (_pausedFreeCount > 0)
        {
            slot = _pausedFree[--_pausedFreeCount];
        }
        else
        {
            if (_pausedHigh == _paused.Length)
            {
                Array.Resize(ref _paused, 2 * _paused.Length);
                Array.Resize(ref _pausedFree, _paused.Length);
            }

            slot = _pausedHigh++;
        }

        ref PausedSearch p = ref _paused[slot];
        p.Pair = pair;
        p.Progress = progress;
        p.Start = t;
        p.Horizon = horizon;
        _pairPaused[q] = slot;
        PushEntry(t + progress.Tau, PairEntry + q, stamp);
        return false;
    }

    /// <summary>The time of the island queue's earliest entry (current or not: an earlier pause only costs a heap operation), +inf when it is empty.</summary>
    private double NextQueuedTime() => _heapCount > 0 ? _heap[0].Time : double.PositiveInfinity;

    /// <summary>
    /// Takes the earliest current entry that is an event: a paused search that comes up first runs on to past the next
    /// entry (and queues its result, or its next pause) until an event is first. A paused search at or past the step's end is
    /// handed over as it is: its pair's contact could not come before the end either.
    /// </summary>
    private bool PopEvent(out IslandEntry entry, double end)
    {
        while (PopCurrent(out entry))
        {
            if (entry.Key < PairEntry)
            {
                return true;
            }

            int q = (int)(entry.Key - PairEntry);
            int slot = _pairPaused[q];
            if (slot < 0 || !(entry.Time < end))
            {
                return true;
            }

            ref PausedSearch p = ref _paused[slot];
            if (!TimeOfImpact.Run(ref p.Pair, p.Horizon, ref p.Progress, out ToiResult r, PendingTouchSteps, 0f, NextQueuedTime() - p.Start))
            {
                PushEntry(p.Start + p.Progress.Tau, entry.Key, entry.Stamp);
                continue;
            }

            double start = p.Start;
            DropPausedSearch(q);
            IslandSearchIterations += r.Iterations;
            QueuePairResult(q, start, r, entry.Stamp);
        }

        return false;
    }
}
