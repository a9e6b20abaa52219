using System;
using System.Buffers.Binary;
using System.Collections.Generic;
using System.Reflection;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using CartoonSim.Snapshots;
using CartoonSim.World;
using NUnit.Framework;

namespace CartoonSim.Tests.Snapshots;

/// <summary>
/// A snapshot with a correct checksum but an impossible value (NaN, infinity, out of the range the world keeps it in) is
/// rejected as Malformed, naming the field and the accepted range, and the target world is untouched.
/// </summary>
public class SnapshotValueTests
{
    // Section tags of the world scalars and the body arrays, in the order CartoonWorld.VisitState lists them.
    private const int TimeTag = 5, BodyFreeTag = 15, BodyCountTag = 16, BodySlotsTag = 17;
    private const int CxTag = 25, VyTag = 29, QxTag = 31, QwTag = 34, StretchTag = 35, BodyTag = 40;

    private static byte[] s_valid = null!;

    [OneTimeSetUp]
    public void WriteValid() => s_valid = SnapshotFormatTests.Snapshot(SnapshotFormatTests.Scene(out _));

    /// <summary>Where element <paramref name="index"/> of the section with <paramref name="tag"/> starts (its element size checked).</summary>
    private static int Element(int tag, int index, int size)
    {
        List<(int At, int Tag, int Size, int Count)> sections = SnapshotFormatTests.Sections(s_valid);
        (int at, int t, int s, int count) = sections[tag - 1];
        Assert.That((t, s), Is.EqualTo((tag, size)), "the section layout this test assumes");
        Assert.That(index, Is.LessThan(count));
        return at + SnapshotFormat.SectionHeaderSize + index * size;
    }

    /// <summary>The valid snapshot with <paramref name="patch"/> applied at <paramref name="at"/>, its checksum recomputed.</summary>
    private static byte[] Forged(int at, Action<Span<byte>> patch)
    {
        byte[] bytes = (byte[])s_valid.Clone();
        patch(bytes.AsSpan(at));
        SnapshotFormatTests.Reseal(bytes);
        return bytes;
    }

    private static void Rejected(byte[] bad, string named) => SnapshotFormatTests.AssertRejected(bad, SnapshotFault.Malformed, named);

    private static int Offset<TStruct, TField>(ref TStruct s, ref TField field) =>
        (int)Unsafe.ByteOffset(ref Unsafe.As<TStruct, byte>(ref s), ref Unsafe.As<TField, byte>(ref field));

    [Test]
    public void Restore_Throws_WhenABodysCentreOrVelocityIsNotFinite_UnderAValidChecksum()
    {
        Rejected(Forged(Element(CxTag, 1, 8), b => BinaryPrimitives.WriteDoubleLittleEndian(b, double.NaN)),
            "Snapshot field _cx of body slot 1 is NaN; accepted: finite");
        Rejected(Forged(Element(VyTag, 2, 4), b => BinaryPrimitives.WriteSingleLittleEndian(b, float.PositiveInfinity)),
            "Snapshot field _vy of body slot 2 is Infinity; accepted: finite");
    }

    [Test]
    public void Restore_Throws_WhenABodysOrientationIsNaNOrNotUnit_UnderAValidChecksum()
    {
        Rejected(Forged(Element(QwTag, 0, 4), b => BinaryPrimitives.WriteSingleLittleEndian(b, float.NaN)),
            "Snapshot field _qx.._qw (orientation) of body slot 0 is");
        // (x, y, z, w) scaled by 1.1: a rotation, but not a unit quaternion (|q| = 1.1, beyond the 1e-3 accepted).
        byte[] scaled = (byte[])s_valid.Clone();
        for (int tag = QxTag; tag <= QwTag; tag++)
        {
            Span<byte> c = scaled.AsSpan(Element(tag, 3, 4));
            BinaryPrimitives.WriteSingleLittleEndian(c, 1.1f * BinaryPrimitives.ReadSingleLittleEndian(c));
        }

        SnapshotFormatTests.Reseal(scaled);
        Rejected(scaled, "of body slot 3 is");
        Rejected(scaled, "accepted: unit length (within 0.001)");
    }

    [Test]
    public void Restore_Throws_WhenABodysStretchIsOutsideEveryStylesRange_UnderAValidChecksum()
    {
        Rejected(Forged(Element(StretchTag, 3, 4), b => BinaryPrimitives.WriteSingleLittleEndian(b, 0f)),
            "Snapshot field _stretch of body slot 3 is 0; accepted: [0.01, 100]");
        Rejected(Forged(Element(StretchTag, 0, 4), b => BinaryPrimitives.WriteSingleLittleEndian(b, 101f)),
            "Snapshot field _stretch of body slot 0 is 101; accepted: [0.01, 100]");
    }

    /// <summary>The valid snapshot with body <paramref name="index"/>'s cold state changed by <paramref name="change"/>.</summary>
    private static byte[] ForgedBody(int index, Func<BodyState, BodyState> change)
    {
        int at = Element(BodyTag, index, Unsafe.SizeOf<BodyState>());
        return Forged(at, b =>
        {
            BodyState state = change(MemoryMarshal.Read<BodyState>(b));
            MemoryMarshal.Write(b, in state);
        });
    }

    /// <summary>A style with one backing field overwritten (the style's own setters refuse such values).</summary>
    private static CartoonStyle WithField(CartoonStyle style, string property, object value)
    {
        object boxed = style;
        typeof(CartoonStyle).GetField($"<{property}>k__BackingField", BindingFlags.Instance | BindingFlags.NonPublic)!.SetValue(boxed, value);
        return (CartoonStyle)boxed;
    }

    [Test]
    public void Restore_Throws_WhenABodysMassOrStyleIsInvalid_UnderAValidChecksum()
    {
        Rejected(ForgedBody(1, b => { b.Mass = -1f; return b; }), "Snapshot field _body.Mass of body slot 1 is -1; accepted: [0, finite]");
        Rejected(ForgedBody(2, b => { b.InverseMass = float.NaN; return b; }), "Snapshot field _body.InverseMass of body slot 2 is NaN; accepted: [0, finite]");
        Rejected(ForgedBody(1, b => { b.Style = WithField(b.Style, nameof(CartoonStyle.Restitution), 1.5f); return b; }),
            "Snapshot field _body.Style.Restitution of body slot 1 is 1.5; accepted: [0, 1]");
        Rejected(ForgedBody(0, b => { b.Style = WithField(b.Style, nameof(CartoonStyle.MinSquash), float.NaN); return b; }),
            "Snapshot field _body.Style.MinSquash of body slot 0 is NaN; accepted: [0.01, 1]");
        Rejected(ForgedBody(4, b => { b.Style = WithField(b.Style, nameof(CartoonStyle.MaxPhaseDuration), 0f); return b; }),
            "Snapshot field _body.Style.MaxPhaseDuration of body slot 4 is 0; accepted: (0, +inf]");
    }

    [Test]
    public void Restore_Throws_WhenAColliderFieldIsNotFiniteOrNotUnit_UnderAValidChecksum()
    {
        List<(int At, int Tag, int Size, int Count)> sections = SnapshotFormatTests.Sections(s_valid);
        (int at, _, int size, int count) = sections.Find(x => x.Size == Unsafe.SizeOf<ColliderState>() && x.Count > 1);
        Assert.That(count, Is.EqualTo(5), "the scene's colliders: floor, two walls, a hull, a kinematic box");
        ColliderState probe = default;
        int position = Offset(ref probe, ref Unsafe.AsRef(in probe.Position));
        int orientation = Offset(ref probe, ref probe.Orientation);
        int normal = Offset(ref probe, ref probe.Normal);
        int velocity = Offset(ref probe, ref probe.LinearVelocity);
        int Field(int collider, int offset) => at + SnapshotFormat.SectionHeaderSize + collider * size + offset;

        Rejected(Forged(Field(3, position), b => BinaryPrimitives.WriteDoubleLittleEndian(b, double.NaN)),
            "Snapshot field _colliders.Position of collider slot 3 is (NaN, ");
        Rejected(Forged(Field(3, orientation + 12), b => BinaryPrimitives.WriteSingleLittleEndian(b, 2f)),
            "Snapshot field _colliders.Orientation of collider slot 3 is");
        Rejected(Forged(Field(1, normal), b => BinaryPrimitives.WriteSingleLittleEndian(b, 3f)),
            "Snapshot field _colliders.Normal of collider slot 1 is");
        Rejected(Forged(Field(4, velocity + 4), b => BinaryPrimitives.WriteSingleLittleEndian(b, float.NegativeInfinity)),
            "Snapshot field _colliders.LinearVelocity of collider slot 4 is");
    }

    [Test]
    public void Restore_Throws_WhenTheTimeIsNotFiniteOrNegative_UnderAValidChecksum()
    {
        Rejected(Forged(Element(TimeTag, 0, 8), b => BinaryPrimitives.WriteDoubleLittleEndian(b, double.NaN)),
            "Snapshot field _time is NaN; accepted: [0, finite]");
        Rejected(Forged(Element(TimeTag, 0, 8), b => BinaryPrimitives.WriteDoubleLittleEndian(b, -1d)),
            "Snapshot field _time is -1; accepted: [0, ");
        Rejected(Forged(Element(TimeTag, 0, 8), b => BinaryPrimitives.WriteDoubleLittleEndian(b, double.PositiveInfinity)),
            "Snapshot field _time is Infinity; accepted: [0, ");
    }

    [Test]
    public void Restore_Throws_WhenTheBodySlotsDisagreeWithTheirCountOrFreeList_UnderAValidChecksum()
    {
        Rejected(Forged(Element(BodyCountTag, 0, 4), b => BinaryPrimitives.WriteInt32LittleEndian(b, 99)),
            "Snapshot field _bodySlots holds 6 live body slots; the body count is 99.");
        Rejected(Forged(Element(BodyFreeTag, 0, 4), b => BinaryPrimitives.WriteInt32LittleEndian(b, 2)),
            "Snapshot field _bodySlots's free list starts at 2; accepted: -1 or a free body slot in [0, ");
        Slot probe = default;
        int generation = Offset(ref probe, ref probe.Generation);
        Rejected(Forged(Element(BodySlotsTag, 1, Unsafe.SizeOf<Slot>()) + generation, b => BinaryPrimitives.WriteInt32LittleEndian(b, -5)),
            "Snapshot field _bodySlots of body slot 1 is alive byte 1, generation -5, next free -1; accepted: alive 0 or 1, generation >= 0");
    }
}
