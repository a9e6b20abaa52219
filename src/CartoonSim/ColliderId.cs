using System;

namespace CartoonSim;

/// <summary>
/// A small generation-checked handle to a collider in a <see cref="CartoonWorld"/>. The default value is invalid;
/// a handle whose collider was removed is rejected by the world, even after its slot is reused, and so is a handle of
/// another world.
/// </summary>
public readonly struct ColliderId : IEquatable<ColliderId>
{
    internal ColliderId(int index, int generation, int world)
    {
        Index1 = index + 1;
        Generation = generation;
        World = world;
    }

    /// <summary>Slot index plus one, so that the default handle (0) is never valid.</summary>
    internal readonly int Index1;

    /// <summary>Generation of the slot when the handle was issued.</summary>
    internal readonly int Generation;

    /// <summary>The issuing world's identity (a restored world takes the identity of the world it was saved from).</summary>
    internal readonly int World;

    /// <summary>Slot index (only meaningful when <see cref="IsNull"/> is false).</summary>
    internal int Index => Index1 - 1;

    /// <summary>True for the default (never issued) handle.</summary>
    public bool IsNull => Index1 == 0;

    /// <inheritdoc />
    public bool Equals(ColliderId other) => Index1 == other.Index1 && Generation == other.Generation && World == other.World;

    /// <inheritdoc />
    public override bool Equals(object? obj) => obj is ColliderId other && Equals(other);

    /// <inheritdoc />
    public override int GetHashCode() => HashCode.Combine(Index1, Generation, World);

    /// <summary>Handle equality.</summary>
    public static bool operator ==(ColliderId left, ColliderId right) => left.Equals(right);

    /// <summary>Handle inequality.</summary>
    public static bool operator !=(ColliderId left, ColliderId right) => !left.Equals(right);

    /// <inheritdoc />
    public override string ToString() => IsNull ? "Collider(null)" : $"Collider({Index}:{Generation})";
}
