using System;
using CartoonSim.World;

namespace CartoonSim.Snapshots;

/// <summary>A collision record is state only while the body is in a collision (every entry writes the whole record).</summary>
internal struct InCollision : IComponentRule<CollisionState>
{
    public static bool Holds(in BodyState body, ReadOnlySpan<CollisionState> components, int index) => body.Mode == BodyMode.Collision;

    public static bool ReadsComponent => false;

    public static int Mode => (int)BodyMode.Collision;

    public static bool Releases => false;

    public static void Release(ref CollisionState component)
    {
    }
}

/// <summary>A rest record is state only while the body rests (entering rest writes the whole record).</summary>
internal struct AtRest : IComponentRule<RestState>
{
    public static bool Holds(in BodyState body, ReadOnlySpan<RestState> components, int index) => body.Mode == BodyMode.Rest;

    public static bool ReadsComponent => false;

    public static int Mode => (int)BodyMode.Rest;

    public static bool Releases => false;

    public static void Release(ref RestState component)
    {
    }
}

/// <summary>A slide record is state only while the body slides (entering a slide writes the whole record).</summary>
internal struct Sliding : IComponentRule<SlideState>
{
    public static bool Holds(in BodyState body, ReadOnlySpan<SlideState> components, int index) => body.Mode == BodyMode.Slide;

    public static bool ReadsComponent => false;

    public static int Mode => (int)BodyMode.Slide;

    public static bool Releases => false;

    public static void Release(ref SlideState component)
    {
    }
}

/// <summary>
/// A take-off lift is state only while it is active: every reader checks <see cref="LiftState.Active"/> first.
/// </summary>
internal struct Lifted : IComponentRule<LiftState>
{
    public static bool Holds(in BodyState body, ReadOnlySpan<LiftState> components, int index) => components[index].Active;

    public static int Mode => -1;

    public static bool ReadsComponent => true;

    public static bool Releases => true;

    public static void Release(ref LiftState component) => component.Active = false;
}

/// <summary>
/// A freed squash's relax is state only while it is active: every reader checks <see cref="RelaxState.Active"/> first,
/// and a relax is only ever active on a free body or one sliding on a collider (a relaxing body that slid on at once).
/// </summary>
internal struct Relaxing : IComponentRule<RelaxState>
{
    public static bool Holds(in BodyState body, ReadOnlySpan<RelaxState> components, int index) => components[index].Active;

    public static int Mode => -1;

    public static bool ReadsComponent => true;

    public static bool Releases => true;

    public static void Release(ref RelaxState component) => component.Active = false;
}

/// <summary>
/// Pending contacts are state only when some are queued (only the first <see cref="PendingContacts.Count"/> are read;
/// the entries past it are zero, so a queue stored and hashed carries no served contact a restored world would lack).
/// A count past the capacity holds nothing, so a restore rejects it.
/// </summary>
internal struct Queued : IComponentRule<PendingContacts>
{
    public static bool Holds(in BodyState body, ReadOnlySpan<PendingContacts> components, int index) => components[index].Count is > 0 and <= PendingContacts.Capacity;

    public static int Mode => -1;

    public static bool ReadsComponent => true;

    public static bool Releases => true;

    public static void Release(ref PendingContacts component) => component.Clear();
}

/// <summary>A driven component (or one of its arrays) is state only for a driven body (creating one writes the whole component).</summary>
internal struct Driven<T> : IComponentRule<T>
    where T : unmanaged
{
    public static bool Holds(in BodyState body, ReadOnlySpan<T> components, int index) => (body.Flags & BodyFlags.Driven) != 0;

    public static bool ReadsComponent => false;

    public static int Mode => -1;

    public static bool Releases => false;

    public static void Release(ref T component)
    {
    }
}
