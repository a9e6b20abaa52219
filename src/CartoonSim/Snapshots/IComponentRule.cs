using System;
using CartoonSim.World;

namespace CartoonSim.Snapshots;

/// <summary>
/// Which bodies hold a per-body component worth storing: a snapshot stores a component only for the bodies whose rule
/// <see cref="Holds"/> (a collision record only for a colliding body), because no code reads it for the others.
/// </summary>
internal interface IComponentRule<T>
    where T : unmanaged
{
    /// <summary>
    /// True when the body with cold state <paramref name="body"/> holds its component, <paramref name="components"/>[<paramref name="index"/>]
    /// (which a rule that does not <see cref="ReadsComponent"/> never touches: its array may be shorter).
    /// </summary>
    static abstract bool Holds(in BodyState body, ReadOnlySpan<T> components, int index);

    /// <summary>True when <see cref="Holds"/> reads the component (else it reads only the body's mode or flags).</summary>
    static abstract bool ReadsComponent { get; }

    /// <summary>The <see cref="BodyMode"/> (as an int) the rule holds in exactly, or -1 when it reads the component itself.</summary>
    static abstract int Mode { get; }

    /// <summary>True when <see cref="Release"/> changes anything (a rule that reads only the body's mode releases nothing).</summary>
    static abstract bool Releases { get; }

    /// <summary>Makes a component not held (restoring a body the snapshot stores none for): the rule must then be false.</summary>
    static abstract void Release(ref T component);
}
