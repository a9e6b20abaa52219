using System;
using System.Buffers;
using System.Buffers.Binary;
using System.Collections.Generic;
using System.Linq;
using System.Runtime.CompilerServices;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Snapshots;
using CartoonSim.World;
using NUnit.Framework;

namespace CartoonSim.Tests.Snapshots;

/// <summary>The snapshot format: header, checksum, every kind of bad buffer (the target world untouched), buffers, allocation.</summary>
public class SnapshotFormatTests
{
    /// <summary>A small scene in every mode after a second: a box room, a hull, a kinematic platform, spheres, boxes, a hull body, a driven body.</summary>
    internal static CartoonWorld Scene(out BodyId[] bodies, DeformationMode deformation = DeformationMode.Volume)
    {
        var world = new CartoonWorld(new WorldDef { Deformation = deformation });
        world.AddCollider(ColliderDef.Floor());
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-3f, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(3f, 0f, 0f)));
        world.AddCollider(ColliderDef.ConvexHull([new(-0.5f, 0f, -0.5f), new(0.5f, 0f, -0.5f), new(0f, 0f, 0.5f), new(0f, 0.6f, 0f)], new Vector3(1.5f, 0.3f, 0f), Quaternion.Identity));
        ColliderDef platformDef = ColliderDef.Box(new Vector3(-1.5f, 1f, 0f), new Vector3(0.6f, 0.1f, 0.6f));
        platformDef.IsKinematic = true;
        ColliderId platform = world.AddCollider(platformDef);
        world.SetKinematicVelocity(platform, new Vector3(0.2f, 0.1f, 0f), new Vector3(0f, 0f, 0.5f));
        var hull = ShapeDef.ConvexHull([new(-0.2f, -0.2f, -0.2f), new(0.25f, -0.2f, -0.2f), new(0f, 0.25f, -0.2f), new(0f, 0f, 0.3f), new(0.1f, 0.1f, 0.1f)]);
        bodies =
        [
            world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.2f), Position = new Vector3(0f, 2f, 0f), Velocity = new Vector3(1f, 0f, 0f) }),
            world.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.2f, 0.15f, 0.1f)), Position = new Vector3(-1.5f, 2f, 0f), Style = CartoonStyle.Soft }),
            world.CreateBody(new BodyDef { Shape = hull, Position = new Vector3(1.5f, 2f, 0f), Velocity = new Vector3(-0.5f, 1f, 0f) }),
            world.CreateBody(new BodyDef { Shape = hull, Position = new Vector3(0.5f, 3f, 0f), Style = CartoonStyle.Stiff }),
            world.CreateBody(new BodyDef { Shape = ShapeDef.Cylinder(0.15f, 0.3f), Position = new Vector3(2f, 0.5f, 0f), Velocity = new Vector3(-2f, -0.5f, 0f) }),
            world.CreateDrivenBody(new DrivenBodyDef { Shape = ShapeDef.Sphere(0.25f), Position = new Vector3(-2.5f, 1f, 0f), Velocity = new Vector3(0f, -3f, 0f) }),
        ];
        for (int k = 0; k < 60; k++)
        {
            world.Drive(bodies[5], new Vector3(-2.5f, MathF.Max(0.25f, 1f - 3f * k / 60f), 0f), new Vector3(0f, k < 15 ? -3f : 0f, 0f));
            if (k == 15)
            {
                world.ReportImpact(bodies[5], new Vector3(-2.5f, 0f, 0f), Vector3.UnitY, new Vector3(0f, -3f, 0f));
            }

            world.Step(1f / 60f);
        }

        // Waiting for the next step: a kinematic target, a host contact report.
        world.MoveKinematic(platform, new Vector3(-1.4f, 1.05f, 0f));
        world.ReportContact(bodies[5], new Vector3(-2.5f, 0f, 0f), Vector3.UnitY);
        return world;
    }

    internal static byte[] Snapshot(CartoonWorld world)
    {
        byte[] bytes = new byte[world.GetSnapshotSize()];
        Assert.That(world.WriteSnapshot(bytes), Is.EqualTo(bytes.Length));
        return bytes;
    }

    internal static void AssertRejected(byte[] bad, SnapshotFault fault, string named)
    {
        CartoonWorld target = Scene(out _);
        target.Step(1f / 60f);
        ulong before = target.ComputeStateHash();
        var e = Assert.Throws<SnapshotFormatException>(() => target.Restore(bad))!;
        Assert.That(e.Fault, Is.EqualTo(fault), e.Message);
        Assert.That(e.Message, Does.Contain(named));
        Assert.That(target.ComputeStateHash(), Is.EqualTo(before), "the target world is untouched");
        Assert.That(() => CartoonWorld.FromSnapshot(bad), Throws.InstanceOf<SnapshotFormatException>().With.Property(nameof(SnapshotFormatException.Fault)).EqualTo(fault));
    }

    /// <summary>Recomputes the checksum after a deliberate edit of the body (a consistent but wrong buffer).</summary>
    internal static void Reseal(byte[] bytes)
    {
        ulong checksum = StateHasher.Hash(bytes.AsSpan(SnapshotFormat.HeaderSize), SnapshotFormat.ChecksumSeed);
        BinaryPrimitives.WriteUInt64LittleEndian(bytes.AsSpan(24), checksum);
    }

    [Test]
    public void Header_StartsWithMagicVersionAndLength_InLittleEndian()
    {
        byte[] bytes = Snapshot(Scene(out _));
        Assert.That(bytes[..4], Is.EqualTo("CSNP"u8.ToArray()));
        Assert.That(BinaryPrimitives.ReadUInt16LittleEndian(bytes.AsSpan(4)), Is.EqualTo(2));
        Assert.That(BinaryPrimitives.ReadUInt16LittleEndian(bytes.AsSpan(6)), Is.EqualTo(32));
        Assert.That(BinaryPrimitives.ReadUInt64LittleEndian(bytes.AsSpan(8)), Is.EqualTo((ulong)bytes.Length));
        Assert.That(BinaryPrimitives.ReadUInt64LittleEndian(bytes.AsSpan(24)), Is.EqualTo(StateHasher.Hash(bytes.AsSpan(32), SnapshotFormat.ChecksumSeed)));
        // The first section: tag 1, a 4-byte element, one of them (the deformation mode, Volume = 0).
        Assert.That(BinaryPrimitives.ReadInt32LittleEndian(bytes.AsSpan(32)), Is.EqualTo(1));
        Assert.That(BinaryPrimitives.ReadInt32LittleEndian(bytes.AsSpan(36)), Is.EqualTo(4));
        Assert.That(BinaryPrimitives.ReadInt32LittleEndian(bytes.AsSpan(40)), Is.EqualTo(1));
    }

    [Test]
    public void WriteSnapshot_Throws_WhenTheSpanIsTooSmall()
    {
        CartoonWorld world = Scene(out _);
        int size = world.GetSnapshotSize();
        var e = Assert.Throws<ArgumentException>(() => world.WriteSnapshot(new byte[size - 1]))!;
        Assert.That(e.ParamName, Is.EqualTo("destination"));
        Assert.That(e.Message, Does.Contain(size.ToString(System.Globalization.CultureInfo.InvariantCulture)));
    }

    [Test]
    public void WriteSnapshot_IntoABufferWriter_GivesTheSpanBytes()
    {
        CartoonWorld world = Scene(out _);
        byte[] direct = Snapshot(world);
        var writer = new ArrayBufferWriter<byte>();
        writer.Write(new byte[] { 7, 7, 7 });
        int written = world.WriteSnapshot(writer);
        Assert.That(written, Is.EqualTo(direct.Length));
        Assert.That(writer.WrittenSpan[3..].ToArray(), Is.EqualTo(direct));
    }

    [Test]
    public void Restore_Throws_WhenTruncated([Values(0.0, 0.5, 0.999)] double keep)
    {
        byte[] bytes = Snapshot(Scene(out _));
        int length = Math.Max(33, (int)(bytes.Length * keep));
        AssertRejected(bytes[..length], SnapshotFault.Truncated, "truncated");
        AssertRejected(bytes[..20], SnapshotFault.Truncated, "header");
        AssertRejected(bytes[..2], SnapshotFault.Truncated, "header");
    }

    [Test]
    public void Restore_Throws_WhenABodyByteIsChanged()
    {
        byte[] bytes = Snapshot(Scene(out _));
        foreach (int at in new[] { 40, bytes.Length / 2, bytes.Length - 1 })
        {
            byte[] bad = (byte[])bytes.Clone();
            bad[at] ^= 0x10;
            AssertRejected(bad, SnapshotFault.ChecksumMismatch, "checksum");
        }
    }

    [Test]
    public void Restore_Throws_WhenTheVersionIsAnother()
    {
        byte[] bytes = Snapshot(Scene(out _));
        BinaryPrimitives.WriteUInt16LittleEndian(bytes.AsSpan(4), 3);
        AssertRejected(bytes, SnapshotFault.UnsupportedVersion, "version 3");

        // Version 1 (every component stored for every body) is no longer read.
        BinaryPrimitives.WriteUInt16LittleEndian(bytes.AsSpan(4), 1);
        AssertRejected(bytes, SnapshotFault.UnsupportedVersion, "has format version 1; this build reads version 2 only");
    }

    [Test]
    public void Restore_Throws_WhenTheLayoutFingerprintIsAnother()
    {
        byte[] bytes = Snapshot(Scene(out _));
        bytes[16] ^= 1;
        AssertRejected(bytes, SnapshotFault.LayoutMismatch, "another version of CartoonSim");
    }

    [Test]
    public void Restore_Throws_WhenTheBufferIsNotASnapshot()
    {
        AssertRejected([], SnapshotFault.NotASnapshot, "CSNP");
        AssertRejected([0x89, (byte)'P', (byte)'N', (byte)'G', 13, 10, 26, 10, 0, 0, 0, 13], SnapshotFault.NotASnapshot, "CSNP");
        var random = new Random(5);
        byte[] noise = new byte[4096];
        random.NextBytes(noise);
        AssertRejected(noise, SnapshotFault.NotASnapshot, "CSNP");
    }

    [Test]
    public void Restore_Throws_WhenASectionIsInconsistentUnderAValidChecksum()
    {
        byte[] bytes = Snapshot(Scene(out _));

        // Element size of the first section: 4 → 8.
        byte[] size = (byte[])bytes.Clone();
        BinaryPrimitives.WriteInt32LittleEndian(size.AsSpan(36), 8);
        Reseal(size);
        AssertRejected(size, SnapshotFault.Malformed, "section 1 (Deformation) has element size 8, expected 4");

        // Tag of the first section.
        byte[] tag = (byte[])bytes.Clone();
        BinaryPrimitives.WriteInt32LittleEndian(tag.AsSpan(32), 9);
        Reseal(tag);
        AssertRejected(tag, SnapshotFault.Malformed, "has tag 9, expected 1");

        // Trailing bytes inside the given length.
        byte[] longer = new byte[bytes.Length + 8];
        bytes.CopyTo(longer, 0);
        BinaryPrimitives.WriteUInt64LittleEndian(longer.AsSpan(8), (ulong)longer.Length);
        Reseal(longer);
        AssertRejected(longer, SnapshotFault.Malformed, "8 bytes after its last section");
    }

    /// <summary>Every section of a snapshot: where its header is, its tag, element size and count.</summary>
    internal static List<(int At, int Tag, int Size, int Count)> Sections(byte[] bytes)
    {
        var sections = new List<(int, int, int, int)>();
        int at = SnapshotFormat.HeaderSize;
        while (at < bytes.Length)
        {
            int tag = BinaryPrimitives.ReadInt32LittleEndian(bytes.AsSpan(at));
            int size = BinaryPrimitives.ReadInt32LittleEndian(bytes.AsSpan(at + 4));
            int count = BinaryPrimitives.ReadInt32LittleEndian(bytes.AsSpan(at + 8));
            sections.Add((at, tag, size, count));
            at += SnapshotFormat.SectionHeaderSize + size * count;
        }

        return sections;
    }

    /// <summary>The position in <see cref="Sections"/> of the bodies' cold state (the mode components follow its six shape sections).</summary>
    private static int BodyStateSection(List<(int At, int Tag, int Size, int Count)> sections) =>
        sections.FindIndex(x => x.Size == Unsafe.SizeOf<BodyState>() && x.Count > 1);

    /// <summary>The scene, stepped on until some body is in each of free flight, a collision and rest.</summary>
    private static CartoonWorld SceneInEveryMode(out BodyId[] bodies)
    {
        CartoonWorld world = Scene(out bodies);
        for (int k = 0; k < 600; k++)
        {
            BodyId[] all = bodies;
            bool free = Array.Exists(all, b => world.GetMode(b) == BodyMode.FreeSpace);
            bool colliding = Array.Exists(all, b => world.GetMode(b) == BodyMode.Collision);
            bool resting = Array.Exists(all, b => world.GetMode(b) == BodyMode.Rest);
            if (free && colliding && resting)
            {
                return world;
            }

            world.Step(1f / 120f);
        }

        Assert.Fail("the scene never had a free, a colliding and a resting body at once");
        return world;
    }

    [Test]
    public void WriteSnapshot_StoresEachModeComponent_OnlyForTheBodiesThatHoldIt()
    {
        CartoonWorld world = SceneInEveryMode(out BodyId[] bodies);
        byte[] bytes = Snapshot(world);
        List<(int At, int Tag, int Size, int Count)> sections = Sections(bytes);
        int first = BodyStateSection(sections) + 7;
        (string Name, int Size, Func<BodyId, bool> Holds)[] components =
        [
            ("collision", Unsafe.SizeOf<CollisionState>(), b => world.GetMode(b) == BodyMode.Collision),
            ("pending contacts", Unsafe.SizeOf<PendingContacts>(), b => world.GetPendingContactCount(b) > 0),
            ("rest", Unsafe.SizeOf<RestState>(), b => world.GetMode(b) == BodyMode.Rest),
            ("lift", Unsafe.SizeOf<LiftState>(), world.IsLifted),
            ("relax", Unsafe.SizeOf<RelaxState>(), world.IsRelaxing),
            ("slide", Unsafe.SizeOf<SlideState>(), b => world.GetMode(b) == BodyMode.Slide),
        ];
        for (int c = 0; c < components.Length; c++)
        {
            (int at, _, int indexSize, int count) = sections[first + 2 * c];
            (_, _, int size, int elements) = sections[first + 2 * c + 1];
            int[] expected = Array.FindAll(bodies, b => components[c].Holds(b)).Select(b => b.Index).ToArray();
            int[] stored = new int[count];
            for (int k = 0; k < count; k++)
            {
                stored[k] = BinaryPrimitives.ReadInt32LittleEndian(bytes.AsSpan(at + SnapshotFormat.SectionHeaderSize + 4 * k));
            }

            Assert.That((indexSize, size, elements), Is.EqualTo((4, components[c].Size, count)), components[c].Name);
            Assert.That(stored, Is.EqualTo(expected), components[c].Name);
        }

        Assert.That(sections[first].Count + sections[first + 4].Count, Is.GreaterThan(0), "the scene has a colliding and a resting body");
    }

    [Test]
    public void Restore_Throws_WhenABodysModeAndItsModeComponentsDisagree_UnderAValidChecksum()
    {
        CartoonWorld world = SceneInEveryMode(out BodyId[] bodies);
        byte[] bytes = Snapshot(world);
        List<(int At, int Tag, int Size, int Count)> sections = Sections(bytes);
        int bodyState = BodyStateSection(sections);
        BodyId free = Array.Find(bodies, b => world.GetMode(b) == BodyMode.FreeSpace && !world.IsLifted(b));
        int modeAt = sections[bodyState].At + SnapshotFormat.SectionHeaderSize + free.Index * Unsafe.SizeOf<BodyState>();
        Assert.That(bytes[modeAt], Is.EqualTo((byte)BodyMode.FreeSpace), "the mode is the first byte of BodyState");

        // A free body said to rest, without a rest record.
        byte[] resting = (byte[])bytes.Clone();
        resting[modeAt] = (byte)BodyMode.Rest;
        Reseal(resting);
        AssertRejected(resting, SnapshotFault.Malformed, $"(_rest) stores no component for body slot {free.Index}, which holds one (mode Rest");

        // A collision record moved to a body slot that is not colliding.
        (int at, int tag, _, int count) = sections[bodyState + 7];
        Assert.That(count, Is.GreaterThan(0));
        byte[] moved = (byte[])bytes.Clone();
        BinaryPrimitives.WriteInt32LittleEndian(moved.AsSpan(at + SnapshotFormat.SectionHeaderSize), free.Index);
        Reseal(moved);
        AssertRejected(moved, SnapshotFault.Malformed, $"Snapshot section {tag + 1} (_collision)");

        // An index past the bodies.
        byte[] outside = (byte[])bytes.Clone();
        BinaryPrimitives.WriteInt32LittleEndian(outside.AsSpan(at + SnapshotFormat.SectionHeaderSize + 4 * (count - 1)), 1_000);
        Reseal(outside);
        AssertRejected(outside, SnapshotFault.Malformed, "(_collision)");
    }

    [Test]
    public void Restore_Throws_WhenTheTargetHasAnotherDeformationMode()
    {
        byte[] planar = Snapshot(Scene(out _, DeformationMode.Planar));
        CartoonWorld target = Scene(out _);
        ulong before = target.ComputeStateHash();
        var e = Assert.Throws<SnapshotFormatException>(() => target.Restore(planar))!;
        Assert.That(e.Fault, Is.EqualTo(SnapshotFault.IncompatibleWorld));
        Assert.That(e.Message, Does.Contain("Deformation is 1; the target world's is 0"));
        Assert.That(target.ComputeStateHash(), Is.EqualTo(before));
        Assert.That(CartoonWorld.FromSnapshot(planar).Deformation, Is.EqualTo(DeformationMode.Planar));
    }

    [Test]
    public void FromSnapshot_Throws_WhenTheWorkerCountIsOutOfRange()
    {
        byte[] bytes = Snapshot(Scene(out _));
        var e = Assert.Throws<ArgumentOutOfRangeException>(() => CartoonWorld.FromSnapshot(bytes, 0))!;
        Assert.That(e.ParamName, Is.EqualTo("workerCount"));
    }

    [Test]
    public void FromSnapshot_KeepsHandlesEventsTimeAndQueuedReports()
    {
        CartoonWorld world = Scene(out BodyId[] bodies);
        CartoonWorld copy = CartoonWorld.FromSnapshot(Snapshot(world));
        Assert.That(copy.Time, Is.EqualTo(world.Time));
        Assert.That(copy.StepCount, Is.EqualTo(60));
        Assert.That(copy.BodyCount, Is.EqualTo(world.BodyCount));
        Assert.That(copy.QueuedReportCount, Is.EqualTo(1));
        Assert.That(copy.Events.ToArray(), Is.EqualTo(world.Events.ToArray()));
        foreach (BodyId body in bodies)
        {
            Assert.That(copy.IsValid(body), Is.True);
            Assert.That(Lockstep.SameBits(copy.GetPose(body), world.GetPose(body)), Is.True, body.ToString());
            Assert.That(copy.GetShape(body).Kind, Is.EqualTo(world.GetShape(body).Kind));
        }

        Assert.That(copy.IsDriven(bodies[5]), Is.True);
        Assert.That(copy.ComputeStateHash(), Is.EqualTo(world.ComputeStateHash()));
    }

    [Test]
    public void Restore_IntoAnotherWorld_KeepsItsIdentity_AndRetargetsEveryStoredHandle()
    {
        CartoonWorld world = Scene(out BodyId[] bodies);
        world.Step(1f / 60f);
        Assert.That(world.Events.Length, Is.GreaterThan(0), "the scene has events to retarget");
        CartoonWorld rebuilt = Scene(out BodyId[] rebuiltBodies);
        rebuilt.Restore(Snapshot(world));
        Assert.That(rebuilt.IsValid(bodies[0]), Is.False, "the original world's handles stay the original's");
        Assert.That(rebuilt.IsValid(rebuiltBodies[0]), Is.True, "the rebuilt scene's handles name the restored bodies");
        foreach (CartoonEvent e in rebuilt.Events)
        {
            Assert.That(rebuilt.IsValid(e.Body), Is.True, e.ToString());
            Assert.That(e.Collider.IsNull || rebuilt.IsValid(e.Collider), Is.True, e.ToString());
        }

        Assert.That(rebuilt.ComputeStateHash(), Is.EqualTo(world.ComputeStateHash()));
        for (int k = 0; k < 300; k++)
        {
            world.Step(1f / 60f);
            rebuilt.Step(1f / 60f);
        }

        Assert.That(rebuilt.ComputeStateHash(), Is.EqualTo(world.ComputeStateHash()));
        Assert.That(Lockstep.SameBits(rebuilt.GetPose(rebuiltBodies[4]), world.GetPose(bodies[4])), Is.True);
    }

    [Test]
    public void ComputeStateHash_Differs_WhenOneBodyMovesByOneUlp()
    {
        CartoonWorld world = Scene(out BodyId[] bodies);
        CartoonWorld copy = CartoonWorld.FromSnapshot(Snapshot(world));
        Vector3 p = copy.GetPose(bodies[0]).Center;
        copy.SetPosition(bodies[0], new Vector3(p.X, MathF.BitIncrement(p.Y), p.Z));
        world.SetPosition(bodies[0], p);
        Assert.That(copy.ComputeStateHash(), Is.Not.EqualTo(world.ComputeStateHash()));
    }

    [Test]
    public void PaddingMask_MarksTheFieldBytesOfASlot()
    {
        // Slot: int Generation, int NextFree, bool Alive, then 3 bytes of padding.
        byte[] tile = PaddingMask<Slot>.Tile;
        Assert.That(tile.Length % 12, Is.EqualTo(0));
        Assert.That(tile[..12], Is.EqualTo(new byte[] { 255, 255, 255, 255, 255, 255, 255, 255, 255, 0, 0, 0 }));
        Assert.That(PaddingMask<double>.HasPadding, Is.False);
    }

    [Test]
    public void ComputeStateHash_IgnoresPaddingBytes()
    {
        CartoonWorld world = Scene(out _);
        byte[] bytes = Snapshot(world);
        ulong hash = world.ComputeStateHash();

        // Write garbage into the padding of the first Slot in the snapshot and restore it: the hash is the same.
        // Section layout: find the Slot array of the bodies by its element size (12) after the body count.
        int at = SnapshotFormat.HeaderSize;
        bool changed = false;
        while (at < bytes.Length)
        {
            int elementSize = BinaryPrimitives.ReadInt32LittleEndian(bytes.AsSpan(at + 4));
            int count = BinaryPrimitives.ReadInt32LittleEndian(bytes.AsSpan(at + 8));
            if (elementSize == 12 && count > 1 && !changed)
            {
                bytes[at + 12 + 9] = 0xAB;
                changed = true;
            }

            at += 12 + elementSize * count;
        }

        Reseal(bytes);
        Assert.That(changed, Is.True);
        CartoonWorld copy = CartoonWorld.FromSnapshot(bytes);
        Assert.That(copy.ComputeStateHash(), Is.EqualTo(hash));
    }

    [Test]
    public void SnapshotRestoreAndHash_AllocateNothing_InASteadyGame()
    {
        CartoonWorld world = Scene(out _);
        byte[] buffer = new byte[world.GetSnapshotSize() * 2];
        int length = world.WriteSnapshot(buffer);
        world.Step(1f / 60f);
        world.Restore(buffer.AsSpan(0, length));
        world.ComputeStateHash();

        long before = GC.GetAllocatedBytesForCurrentThread();
        for (int k = 0; k < 20; k++)
        {
            length = world.WriteSnapshot(buffer);
            world.Step(1f / 60f);
            world.Restore(buffer.AsSpan(0, length));
            world.ComputeStateHash();
        }

        Assert.That(GC.GetAllocatedBytesForCurrentThread() - before, Is.EqualTo(0));
    }
}
