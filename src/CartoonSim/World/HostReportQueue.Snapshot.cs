using CartoonSim.Snapshots;

namespace CartoonSim.World;

/// <summary>The queue's state in a snapshot: the reports waiting for the next step (the draining half is scratch).</summary>
internal sealed partial class HostReportQueue
{
    /// <summary>Lists the queued reports for <paramref name="s"/>, under the queue's lock.</summary>
    internal void VisitState(ref SnapshotCursor s)
    {
        lock (_lock)
        {
            s.Count(ref _count, SnapshotGroup.HostReports);
            s.Array(ref _filling, _count, SnapshotGroup.HostReports);
        }
    }
}
