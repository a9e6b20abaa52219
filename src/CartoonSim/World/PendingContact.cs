using System.Numerics;
using System.Runtime.CompilerServices;

namespace CartoonSim.World;

/// <summary>A second surface touched during a collision, treated as a plane until the primary collision completes.</summary>
internal struct PendingContact
{
    public ColliderId Collider;
    public Vector3 Point;
    public Vector3 Normal;
}

/// <summary>Inline storage for a body's pending contacts (no per-body heap object).</summary>
[InlineArray(PendingContacts.Capacity)]
internal struct PendingContactBuffer
{
    private PendingContact _element;
}

/// <summary>
/// The queue of pending contacts of one body (paper §3.6): surfaces touched while a primary collision runs,
/// served first in, first out when it completes. Holds at most <see cref="Capacity"/>; a body touching more
/// surfaces at once keeps the first ones (later ones are re-found by detection after take-off).
/// </summary>
internal struct PendingContacts
{
    public const int Capacity = 4;

    private PendingContactBuffer _items;
    private byte _count;

    public readonly int Count => _count;

    public readonly PendingContact this[int index] => _items[index];

    public readonly bool Contains(ColliderId collider)
    {
        for (int i = 0; i < _count; i++)
        {
            if (_items[i].Collider == collider)
            {
                return true;
            }
        }

        return false;
    }

    public bool TryAdd(in PendingContact contact)
    {
        if (_count >= Capacity)
        {
            return false;
        }

        _items[_count++] = contact;
        return true;
    }

    public PendingContact RemoveFirst()
    {
        PendingContact first = _items[0];
        for (int i = 1; i < _count; i++)
        {
            _items[i - 1] = _items[i];
        }

        _count--;
        return first;
    }

    public void RemoveCollider(ColliderId collider)
    {
        int w = 0;
        for (int i = 0; i < _count; i++)
        {
            if (_items[i].Collider != collider)
            {
                _items[w++] = _items[i];
            }
        }

        _count = (byte)w;
    }

    public void Clear() => _count = 0;
}
