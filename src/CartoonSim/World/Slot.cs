namespace CartoonSim.World;

/// <summary>Handle bookkeeping for one body or collider slot: the generation check and the free list.</summary>
internal struct Slot
{
    /// <summary>Incremented on every destroy, so stale handles never match a reused slot.</summary>
    public int Generation;

    /// <summary>Next free slot when this one is free; -1 ends the list.</summary>
    public int NextFree;

    /// <summary>True while the slot holds a live object.</summary>
    public bool Alive;

    /// <summary>Advances <paramref name="index"/> to the next live slot below <paramref name="highWater"/>; false past the end.</summary>
    public static bool MoveToNextLive(Slot[] slots, int highWater, ref int index)
    {
        while (++index < highWater)
        {
            if (slots[index].Alive)
            {
                return true;
            }
        }

        return false;
    }
}
