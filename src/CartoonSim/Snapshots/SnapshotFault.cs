namespace CartoonSim.Snapshots;

/// <summary>What is wrong with a buffer given to <see cref="CartoonWorld.Restore(System.ReadOnlySpan{byte})"/> or <see cref="CartoonWorld.FromSnapshot"/>.</summary>
public enum SnapshotFault
{
    /// <summary>The buffer is shorter than its header, or than the length its header gives.</summary>
    Truncated = 0,

    /// <summary>The buffer does not start with the snapshot magic: it is not a CartoonSim snapshot.</summary>
    NotASnapshot = 1,

    /// <summary>The snapshot was written in a format version this build does not read.</summary>
    UnsupportedVersion = 2,

    /// <summary>The snapshot was written by a build whose state layout differs from this one (another library version).</summary>
    LayoutMismatch = 3,

    /// <summary>The checksum over the body does not match: the bytes were changed after writing.</summary>
    ChecksumMismatch = 4,

    /// <summary>A section of the body is inconsistent (wrong tag, element size or count, or a value out of range).</summary>
    Malformed = 5,

    /// <summary>The snapshot is valid but cannot be restored into this world (its deformation mode or event budget differs).</summary>
    IncompatibleWorld = 6,
}
