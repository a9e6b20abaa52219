using System;
using System.Buffers.Binary;
using System.Numerics;
using System.Runtime.CompilerServices;

namespace CartoonSim.Snapshots;

/// <summary>
/// A streaming 64-bit hash in the style of XXH64 (four multiply-rotate lanes over 32-byte stripes, then a tail and an
/// avalanche), written for snapshots: the checksum of the format and <see cref="CartoonWorld.ComputeStateHash"/>. Bytes
/// may be appended in pieces of any size; the result depends only on the concatenated bytes. Not cryptographic, and not
/// guaranteed equal to the reference XXH64.
/// </summary>
internal struct StateHasher
{
    private const ulong P1 = 11400714785074694791UL;
    private const ulong P2 = 14029467366897019727UL;
    private const ulong P3 = 1609587929392839161UL;
    private const ulong P4 = 9650029242287828579UL;
    private const ulong P5 = 2870177450012600261UL;

    private ulong _a, _b, _c, _d;
    private ulong _length;
    private Stripe _pending;
    private int _pendingLength;

    /// <summary>Starts a hash with the given seed.</summary>
    public StateHasher(ulong seed)
    {
        _a = seed + P1 + P2;
        _b = seed + P2;
        _c = seed;
        _d = seed - P1;
        _length = 0;
        _pending = default;
        _pendingLength = 0;
    }

    /// <summary>Appends bytes to the hashed stream.</summary>
    public void Append(ReadOnlySpan<byte> data)
    {
        _length += (ulong)data.Length;
        if (_pendingLength > 0)
        {
            Span<byte> pending = _pending;
            int take = Math.Min(data.Length, Stripe.Size - _pendingLength);
            data[..take].CopyTo(pending[_pendingLength..]);
            _pendingLength += take;
            data = data[take..];
            if (_pendingLength < Stripe.Size)
            {
                return;
            }

            Round(pending);
            _pendingLength = 0;
        }

        while (data.Length >= Stripe.Size)
        {
            Round(data);
            data = data[Stripe.Size..];
        }

        if (data.Length > 0)
        {
            data.CopyTo(_pending);
            _pendingLength = data.Length;
        }
    }

    /// <summary>The hash of everything appended so far (the hasher can keep appending afterwards).</summary>
    public readonly ulong Finish()
    {
        ulong h = _length >= Stripe.Size
            ? BitOperations.RotateLeft(_a, 1) + BitOperations.RotateLeft(_b, 7) + BitOperations.RotateLeft(_c, 12) + BitOperations.RotateLeft(_d, 18)
            : _c + P5;
        if (_length >= Stripe.Size)
        {
            h = Merge(h, _a);
            h = Merge(h, _b);
            h = Merge(h, _c);
            h = Merge(h, _d);
        }

        h += _length;
        Stripe copy = _pending;
        ReadOnlySpan<byte> tail = ((ReadOnlySpan<byte>)copy)[.._pendingLength];
        while (tail.Length >= 8)
        {
            h ^= Lane(0, BinaryPrimitives.ReadUInt64LittleEndian(tail));
            h = BitOperations.RotateLeft(h, 27) * P1 + P4;
            tail = tail[8..];
        }

        if (tail.Length >= 4)
        {
            h ^= BinaryPrimitives.ReadUInt32LittleEndian(tail) * P1;
            h = BitOperations.RotateLeft(h, 23) * P2 + P3;
            tail = tail[4..];
        }

        foreach (byte b in tail)
        {
            h ^= b * P5;
            h = BitOperations.RotateLeft(h, 11) * P1;
        }

        h ^= h >> 33;
        h *= P2;
        h ^= h >> 29;
        h *= P3;
        h ^= h >> 32;
        return h;
    }

    /// <summary>The hash of <paramref name="data"/> alone.</summary>
    public static ulong Hash(ReadOnlySpan<byte> data, ulong seed = 0)
    {
        var hasher = new StateHasher(seed);
        hasher.Append(data);
        return hasher.Finish();
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void Round(ReadOnlySpan<byte> stripe)
    {
        _a = Lane(_a, BinaryPrimitives.ReadUInt64LittleEndian(stripe));
        _b = Lane(_b, BinaryPrimitives.ReadUInt64LittleEndian(stripe[8..]));
        _c = Lane(_c, BinaryPrimitives.ReadUInt64LittleEndian(stripe[16..]));
        _d = Lane(_d, BinaryPrimitives.ReadUInt64LittleEndian(stripe[24..]));
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static ulong Lane(ulong acc, ulong input) => BitOperations.RotateLeft(acc + input * P2, 31) * P1;

    private static ulong Merge(ulong h, ulong lane) => (h ^ Lane(0, lane)) * P1 + P4;

    /// <summary>A partial 32-byte stripe waiting for more bytes.</summary>
    [InlineArray(Size)]
    private struct Stripe
    {
        public const int Size = 32;
        private byte _element;
    }
}
