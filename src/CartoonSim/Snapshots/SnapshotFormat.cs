using System;
using System.Buffers.Binary;

namespace CartoonSim.Snapshots;

/// <summary>
/// The snapshot header (docs/snapshot-format.md): 32 little-endian bytes before the body.
/// <code>
///  0  u32  magic "CSNP"
///  4  u16  format version
///  6  u16  header size (32)
///  8  u64  total length in bytes, header included
/// 16  u64  layout fingerprint (the element size of every section, hashed)
/// 24  u64  checksum of bytes [32, length)
/// </code>
/// The body is a sequence of sections, each a 12-byte header (u32 tag = its 1-based position, u32 element size,
/// u32 element count) followed by count × size bytes.
/// </summary>
internal static class SnapshotFormat
{
    /// <summary>"CSNP" read as a little-endian u32.</summary>
    public const uint Magic = 0x504E5343;

    /// <summary>The format version this build writes and reads.</summary>
    public const ushort Version = 2;

    /// <summary>Bytes before the body.</summary>
    public const int HeaderSize = 32;

    /// <summary>Bytes of a section header.</summary>
    public const int SectionHeaderSize = 12;

    /// <summary>Seed of the body checksum (distinct from the state hash's).</summary>
    public const ulong ChecksumSeed = 0x43534E5000000000UL | Version;

    /// <summary>Seed of <see cref="CartoonWorld.ComputeStateHash"/>.</summary>
    public const ulong StateHashSeed = 0x5354415445000000UL | Version;

    /// <summary>Seed of the layout fingerprint.</summary>
    public const ulong FingerprintSeed = 0x4C41594F55540000UL | Version;

    /// <summary>Writes the header in front of a body already written at <c>destination[HeaderSize..length]</c>.</summary>
    public static void WriteHeader(Span<byte> destination, int length, ulong fingerprint, ulong checksum)
    {
        BinaryPrimitives.WriteUInt32LittleEndian(destination, Magic);
        BinaryPrimitives.WriteUInt16LittleEndian(destination[4..], Version);
        BinaryPrimitives.WriteUInt16LittleEndian(destination[6..], HeaderSize);
        BinaryPrimitives.WriteUInt64LittleEndian(destination[8..], (ulong)length);
        BinaryPrimitives.WriteUInt64LittleEndian(destination[16..], fingerprint);
        BinaryPrimitives.WriteUInt64LittleEndian(destination[24..], checksum);
    }

    /// <summary>
    /// Checks the header and the checksum of <paramref name="snapshot"/> against this build's layout
    /// <paramref name="fingerprint"/>, and returns the snapshot's body (the bytes after the header, up to its length).
    /// </summary>
    /// <exception cref="SnapshotFormatException">The header or the checksum is wrong.</exception>
    public static ReadOnlySpan<byte> CheckHeader(ReadOnlySpan<byte> snapshot, ulong fingerprint)
    {
        if (snapshot.Length < 4 || BinaryPrimitives.ReadUInt32LittleEndian(snapshot) != Magic)
        {
            if (snapshot.Length < 4 && StartsLikeMagic(snapshot))
            {
                throw new SnapshotFormatException(SnapshotFault.Truncated, $"The snapshot is truncated: {snapshot.Length} bytes, shorter than its {HeaderSize}-byte header.");
            }

            throw new SnapshotFormatException(SnapshotFault.NotASnapshot, "The buffer is not a CartoonSim snapshot: it does not start with the magic \"CSNP\".");
        }

        if (snapshot.Length < HeaderSize)
        {
            throw new SnapshotFormatException(SnapshotFault.Truncated, $"The snapshot is truncated: {snapshot.Length} bytes, shorter than its {HeaderSize}-byte header.");
        }

        ushort version = BinaryPrimitives.ReadUInt16LittleEndian(snapshot[4..]);
        if (version != Version)
        {
            throw new SnapshotFormatException(SnapshotFault.UnsupportedVersion, $"The snapshot has format version {version}; this build reads version {Version} only.");
        }

        ushort headerSize = BinaryPrimitives.ReadUInt16LittleEndian(snapshot[6..]);
        if (headerSize != HeaderSize)
        {
            throw new SnapshotFormatException(SnapshotFault.Malformed, $"The snapshot header size is {headerSize}; version {Version} headers are {HeaderSize} bytes.");
        }

        ulong length = BinaryPrimitives.ReadUInt64LittleEndian(snapshot[8..]);
        if (length < HeaderSize || length > int.MaxValue)
        {
            throw new SnapshotFormatException(SnapshotFault.Malformed, $"The snapshot header gives a length of {length} bytes, outside [{HeaderSize}, {int.MaxValue}].");
        }

        if ((ulong)snapshot.Length < length)
        {
            throw new SnapshotFormatException(SnapshotFault.Truncated, $"The snapshot is truncated: {snapshot.Length} bytes of the {length} its header gives.");
        }

        ulong written = BinaryPrimitives.ReadUInt64LittleEndian(snapshot[16..]);
        if (written != fingerprint)
        {
            throw new SnapshotFormatException(SnapshotFault.LayoutMismatch, $"The snapshot's state layout (fingerprint 0x{written:X16}) differs from this build's (0x{fingerprint:X16}): it was written by another version of CartoonSim.");
        }

        ReadOnlySpan<byte> body = snapshot[HeaderSize..(int)length];
        ulong checksum = BinaryPrimitives.ReadUInt64LittleEndian(snapshot[24..]);
        ulong actual = StateHasher.Hash(body, ChecksumSeed);
        if (checksum != actual)
        {
            throw new SnapshotFormatException(SnapshotFault.ChecksumMismatch, $"The snapshot's checksum does not match its body (header 0x{checksum:X16}, body 0x{actual:X16}): the bytes were changed after writing.");
        }

        return body;
    }

    private static bool StartsLikeMagic(ReadOnlySpan<byte> snapshot)
    {
        ReadOnlySpan<byte> magic = "CSNP"u8;
        return snapshot.Length > 0 && magic.StartsWith(snapshot);
    }
}
