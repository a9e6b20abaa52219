namespace CartoonSim.Snapshots;

/// <summary>What a <see cref="SnapshotCursor"/> pass over a world's state does.</summary>
internal enum SnapshotMode : byte
{
    /// <summary>Counts the bytes a snapshot takes.</summary>
    Measure = 0,
    /// <summary>Writes the snapshot body into a span (and hashes it for the checksum).</summary>
    Write,
    /// <summary>Hashes the body without capacities (the state hash).</summary>
    StateHash,
    /// <summary>Hashes the element sizes of every section (the layout fingerprint).</summary>
    Fingerprint,
    /// <summary>Reads a body and checks every section without touching the world.</summary>
    Validate,
    /// <summary>Reads a validated body into the world.</summary>
    Read,
}
