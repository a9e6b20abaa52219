using System;

namespace CartoonSim;

/// <summary>
/// Which bodies and colliders touch (Box2D's rule). Two things with the same non-zero <see cref="Group"/> always
/// collide when it is positive and never when it is negative; otherwise they collide when each one's
/// <see cref="Category"/> is in the other's <see cref="Mask"/>. <see cref="Default"/> collides with everything.
/// </summary>
public readonly record struct CollisionFilter
{
    /// <summary>Creates a filter.</summary>
    /// <param name="category">The category bits this object belongs to (usually one bit).</param>
    /// <param name="mask">The categories this object collides with.</param>
    /// <param name="group">0 for none; objects sharing a positive group always collide, a negative group never.</param>
    public CollisionFilter(uint category, uint mask, int group = 0)
    {
        Category = category;
        Mask = mask;
        Group = group;
    }

    /// <summary>The category bits this object belongs to.</summary>
    public uint Category { get; init; }

    /// <summary>The categories this object collides with.</summary>
    public uint Mask { get; init; }

    /// <summary>Group index: shared positive groups always collide, shared negative groups never (overrides the bits).</summary>
    public int Group { get; init; }

    /// <summary>Category 1, every mask bit, no group: collides with everything.</summary>
    public static CollisionFilter Default => new(1u, uint.MaxValue, 0);

    /// <summary>True when objects with filters <paramref name="a"/> and <paramref name="b"/> collide.</summary>
    public static bool ShouldCollide(in CollisionFilter a, in CollisionFilter b)
    {
        if (a.Group == b.Group && a.Group != 0)
        {
            return a.Group > 0;
        }

        return (a.Category & b.Mask) != 0 && (b.Category & a.Mask) != 0;
    }

    /// <summary>True when this filter can collide with something of <paramref name="category"/> at all (ignoring groups).</summary>
    internal bool Accepts(uint category) => (Mask & category) != 0;
}
