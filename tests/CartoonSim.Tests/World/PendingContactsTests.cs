using System;
using System.Numerics;
using System.Runtime.InteropServices;
using CartoonSim.Geometry;
using CartoonSim.World;
using NUnit.Framework;

namespace CartoonSim.Tests.World;

/// <summary>
/// A body's queue of pending contacts holds no bytes past its count: the snapshot stores the queue only while contacts are
/// queued and a restored world starts the rest of it at zero, so a stale served entry would make two worlds in the same
/// state hash apart (seed 0XjPAbGXStg2).
/// </summary>
public class PendingContactsTests
{
    private static PendingContact Contact(int collider, Vector3 normal) => new()
    {
        Surface = new Surface { Kind = SurfaceKind.Collider, Index = collider, Anchor = new Double3(collider, 1.0, 2.0), ColliderOrientation = Quaternion.Identity },
        Normal = normal,
    };

    private static byte[] BytesOf(PendingContacts queue) => MemoryMarshal.AsBytes(MemoryMarshal.CreateReadOnlySpan(ref queue, 1)).ToArray();

    [Test]
    public void RemoveFirst_LeavesTheBytesOfAQueueHoldingOnlyTheRest_WhenTwoWereQueued()
    {
        PendingContact wall = Contact(1, Vector3.UnitX);
        PendingContact side = Contact(2, Vector3.UnitZ);
        var served = default(PendingContacts);
        served.TryAdd(wall);
        served.TryAdd(side);

        PendingContact first = served.RemoveFirst();

        var expected = default(PendingContacts);
        expected.TryAdd(side);
        Assert.That(first.Surface.Index, Is.EqualTo(1));
        Assert.That(served.Count, Is.EqualTo(1));
        Assert.That(BytesOf(served), Is.EqualTo(BytesOf(expected)));
    }

    [Test]
    public void RemoveFirst_LeavesAllZeroBytes_WhenTheLastContactIsServed()
    {
        var queue = default(PendingContacts);
        queue.TryAdd(Contact(1, Vector3.UnitX));
        queue.TryAdd(Contact(2, Vector3.UnitZ));

        queue.RemoveFirst();
        queue.RemoveFirst();

        Assert.That(queue.Count, Is.EqualTo(0));
        Assert.That(Array.TrueForAll(BytesOf(queue), b => b == 0), Is.True);
    }

    [Test]
    public void Clear_LeavesAllZeroBytes_WhenThreeWereQueued()
    {
        var queue = default(PendingContacts);
        queue.TryAdd(Contact(1, Vector3.UnitX));
        queue.TryAdd(Contact(2, Vector3.UnitZ));
        queue.TryAdd(Contact(3, Vector3.UnitY));

        queue.Clear();

        Assert.That(queue.Count, Is.EqualTo(0));
        Assert.That(Array.TrueForAll(BytesOf(queue), b => b == 0), Is.True);
    }
}
