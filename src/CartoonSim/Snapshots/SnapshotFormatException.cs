using System;

namespace CartoonSim.Snapshots;

/// <summary>A snapshot buffer cannot be restored; <see cref="Fault"/> says why. The target world is left untouched.</summary>
public sealed class SnapshotFormatException : FormatException
{
    /// <summary>Creates the exception for <paramref name="fault"/> with a message naming what is wrong.</summary>
    public SnapshotFormatException(SnapshotFault fault, string message)
        : base(message)
    {
        Fault = fault;
    }

    /// <summary>Creates the exception with a default fault (<see cref="SnapshotFault.Malformed"/>).</summary>
    public SnapshotFormatException()
        : this(SnapshotFault.Malformed, "The snapshot is malformed.")
    {
    }

    /// <summary>Creates the exception with <see cref="SnapshotFault.Malformed"/> and a message.</summary>
    public SnapshotFormatException(string message)
        : this(SnapshotFault.Malformed, message)
    {
    }

    /// <summary>Creates the exception with <see cref="SnapshotFault.Malformed"/>, a message and an inner exception.</summary>
    public SnapshotFormatException(string message, Exception innerException)
        : base(message, innerException)
    {
        Fault = SnapshotFault.Malformed;
    }

    /// <summary>What is wrong with the buffer.</summary>
    public SnapshotFault Fault { get; }
}
