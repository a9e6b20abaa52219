using System.Numerics;
using System.Runtime.CompilerServices;

namespace CartoonSim.World;

/// <summary>
/// A second surface touched during a collision (paper §3.6), treated as the plane it presented when it was queued; the
/// plane moves with its surface (<see cref="Surface"/>, anchored at the touching point).
/// </summary>
internal struct PendingContact
{
    public Surface Surface;

    /// <summary>Unit normal of the plane when queued, away from the surface.</summary>
    public Vector3 Normal;

    /// <summary>The collider handle (for events and removal), or the null handle for a body contact.</summary>
    public ColliderId Collider;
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
    /// <summary>
    /// Eight: while the queue is full the search for the next surface does not run, and a cylinder squashed to a plank
    /// across a room of wedges and diamonds touched five, the fifth unseen (docs/model.md, "Decision (eight pending contacts)").
    /// </summary>
    public const int Capacity = 8;

    private PendingContactBuffer _items;
    private byte _count;

    public readonly int Count => _count;

    public readonly PendingContact this[int index] => _items[index];

    public readonly bool ContainsCollider(int collider)
    {
        for (int i = 0; i < _count; i++)
        {
            if (_items[i].Surface.Kind == SurfaceKind.Collider && !_items[i].Surface.IsBody && _items[i].Surface.Index == collider)
            {
                return true;
            }
        }

        return false;
    }

    public readonly bool ContainsBody(int body)
    {
        for (int i = 0; i < _count; i++)
        {
            if (_items[i].Surface.IsBody && _items[i].Surface.Index == body)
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

        // The vacated entry is cleared: past Count every byte is zero, so two worlds in the same state (one restored from
        // a snapshot, which stores the component only while contacts are queued) hold the same bytes and hash alike.
        _items[--_count] = default;
        return first;
    }

    /// <summary>Replaces entry <paramref name="index"/> (a removed collider's contact becomes a fixed frame).</summary>
    public void Set(int index, in PendingContact contact) => _items[index] = contact;

    /// <summary>Empties the queue, entries too (see <see cref="RemoveFirst"/>: past Count every byte is zero).</summary>
    public void Clear() => this = default;
}
