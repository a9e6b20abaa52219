using System;
using CartoonSim.Snapshots;

namespace CartoonSim.Collision;

/// <summary>The tree's state in a snapshot: its nodes as they are (shape, free list and proxy ids kept), never rebuilt.</summary>
internal sealed partial class DynamicTree
{
    /// <summary>Lists the tree's state for <paramref name="s"/> (see CartoonWorld.VisitState).</summary>
    internal void VisitState(ref SnapshotCursor s)
    {
        s.Fixed(BitConverter.SingleToInt32Bits(_margin), "broadphase margin bits");
        int length = _nodes.Length;
        s.Count(ref length, SnapshotGroup.TreeNodes);
        s.Array(ref _nodes, length, SnapshotGroup.TreeNodes);
        s.Value(ref _root);
        s.Value(ref _nodeCount);
        s.Value(ref _freeList);
        s.Value(ref _proxyCount);
    }
}
