using CartoonSim.World;

namespace CartoonSim.Snapshots;

/// <summary>
/// Which bodies hold a per-body component worth storing: a snapshot stores a component only for the bodies whose rule
/// <see cref="Holds"/> (a collision record only for a colliding body), because no code reads it for the others.
/// </summary>
internal interface IComponentRule<T>
    where T : unmanaged
{
    /// <summary>True when a body with cold state <paramref name="body"/> and this <paramref name="component"/> holds it (is stored).</summary>
    static abstract bool Holds(in BodyState body, in T component);

    /// <summary>True when <see cref="Release"/> changes anything (a rule that reads only the body's mode releases nothing).</summary>
    static abstract bool Releases { get; }

    /// <summary>Makes a component not held (restoring a body the snapshot stores none for): the rule must then be false.</summary>
    static abstract void Release(ref T component);
}
