namespace CartoonSim.Snapshots;

/// <summary>
/// Arrays of a snapshot that share one count (and, for slot storage, one capacity): the validating pass checks that
/// every array of a group has the group's count, and the reading pass sizes them alike.
/// </summary>
internal enum SnapshotGroup : byte
{
    /// <summary>An array on its own: restored at its written count into storage at least that long.</summary>
    None = 0,
    /// <summary>Per-body slot storage (count: the high-water mark; capacity: the slot arrays' length).</summary>
    Bodies,
    /// <summary>Per-collider slot storage.</summary>
    Colliders,
    /// <summary>The kinematic collider list.</summary>
    Kinematics,
    /// <summary>The half-space list.</summary>
    HalfSpaces,
    /// <summary>The broadphase tree's node array: restored at exactly its written length (node ids are proxies).</summary>
    TreeNodes,
    /// <summary>Host reports queued for the next step.</summary>
    HostReports,
    /// <summary>The last step's events.</summary>
    Events,
    /// <summary>Events raised between steps, held for the next.</summary>
    LateEvents,
    /// <summary>Body pairs switched off by the game.</summary>
    BodyPairs,
}
