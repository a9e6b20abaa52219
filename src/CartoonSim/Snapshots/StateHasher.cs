using System;
using System.Buffers.Binary;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Runtime.Intrinsics;
using System.Runtime.Intrinsics.X86;

namespace CartoonSim.Snapshots;

/// <summary>
/// A streaming 64-bit hash in the style of XXH3 (docs/snapshot-format.md gives the algorithm), written for snapshots: the
/// checksum of the format and <see cref="CartoonWorld.ComputeStateHash"/>. Eight 64-bit lanes take 64-byte stripes:
/// each lane adds the neighbouring lane's input word and the product of the low and high halves of its own word xor a
/// key that differs by the stripe's place in a 1 KiB block; the lanes are scrambled after every block, merged and
/// avalanched at the end. With AVX2 a stripe is two 256-bit multiply-adds; without it the same arithmetic runs on
/// scalars (same result). Bytes may be appended in pieces of any size; the result depends only on the concatenated
/// bytes. Not cryptographic, and not the reference XXH3.
/// </summary>
internal struct StateHasher
{
    /// <summary>Bytes of a stripe.</summary>
    public const int StripeSize = 64;

    /// <summary>Stripes of a block (between scrambles).</summary>
    public const int StripesPerBlock = 16;

    private const ulong P1 = 11400714785074694791UL;
    private const ulong P32 = 0x9E3779B1UL;

    /// <summary>
    /// The keys: ulongs [s, s + 8) key stripe s of a block, [24, 32) the scramble, [32, 40) the merge. SplitMix64 of
    /// 1..40, so anyone can regenerate them.
    /// </summary>
    private static readonly ulong[] s_keys = MakeKeys();

    private Lanes _acc;
    private ulong _length;
    private int _stripe;
    private Buffer _pending;
    private int _pendingLength;

    /// <summary>Starts a hash with the given seed.</summary>
    public StateHasher(ulong seed)
    {
        _acc = default;
        for (int i = 0; i < Lanes.Count; i++)
        {
            _acc[i] = SplitMix(seed + (ulong)(i + 1) * 0x9E3779B97F4A7C15UL);
        }

        _length = 0;
        _stripe = 0;
        _pending = default;
        _pendingLength = 0;
    }

    /// <summary>Appends bytes to the hashed stream.</summary>
    public void Append(ReadOnlySpan<byte> data)
    {
        _length += (ulong)data.Length;
        if (_pendingLength > 0 || data.Length < Buffer.Size)
        {
            // Small pieces (section headers, single components) gather in the buffer and are hashed a buffer at a time.
            Span<byte> pending = _pending;
            int take = Math.Min(data.Length, Buffer.Size - _pendingLength);
            data[..take].CopyTo(pending[_pendingLength..]);
            _pendingLength += take;
            data = data[take..];
            if (_pendingLength < Buffer.Size)
            {
                return;
            }

            Consume(pending, Avx2.IsSupported);
            _pendingLength = 0;
        }

        int whole = data.Length & ~(StripeSize - 1);
        if (whole > 0)
        {
            Consume(data[..whole], Avx2.IsSupported);
            data = data[whole..];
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
        Lanes acc = _acc;
        int stripe = _stripe;
        ReadOnlySpan<byte> pending = ((ReadOnlySpan<byte>)_pending)[.._pendingLength];
        int whole = pending.Length & ~(StripeSize - 1);
        ScalarStripes(ref acc, ref stripe, pending[..whole]);
        if (whole < pending.Length)
        {
            // The last partial stripe, zero-padded (the length, merged below, tells trailing zeros apart).
            Span<byte> last = stackalloc byte[StripeSize];
            last.Clear();
            pending[whole..].CopyTo(last);
            ScalarStripes(ref acc, ref stripe, last);
        }

        ulong h = _length * P1;
        ReadOnlySpan<ulong> keys = s_keys;
        for (int i = 0; i < Lanes.Count; i += 2)
        {
            ulong high = Math.BigMul(acc[i] ^ keys[32 + i], acc[i + 1] ^ keys[33 + i], out ulong low);
            h += high ^ low;
        }

        h ^= h >> 37;
        h *= 0x165667919E3779F9UL;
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

    /// <summary>The hash of <paramref name="data"/> with the scalar path only (tests compare it with the vector path).</summary>
    internal static ulong HashScalar(ReadOnlySpan<byte> data, ulong seed = 0)
    {
        var hasher = new StateHasher(seed);
        hasher._length = (ulong)data.Length;
        int whole = data.Length & ~(StripeSize - 1);
        hasher.Consume(data[..whole], vector: false);
        data[whole..].CopyTo(hasher._pending);
        hasher._pendingLength = data.Length - whole;
        return hasher.Finish();
    }

    /// <summary>Hashes whole stripes (<paramref name="data"/> is a multiple of <see cref="StripeSize"/>).</summary>
    private void Consume(ReadOnlySpan<byte> data, bool vector)
    {
        if (vector)
        {
            VectorStripes(ref _acc, ref _stripe, data);
        }
        else
        {
            ScalarStripes(ref _acc, ref _stripe, data);
        }
    }

    private static void ScalarStripes(ref Lanes acc, ref int stripe, ReadOnlySpan<byte> data)
    {
        ReadOnlySpan<ulong> keys = s_keys;
        for (int at = 0; at < data.Length; at += StripeSize)
        {
            ReadOnlySpan<byte> s = data.Slice(at, StripeSize);
            for (int i = 0; i < Lanes.Count; i++)
            {
                ulong d = BinaryPrimitives.ReadUInt64LittleEndian(s[(i * 8)..]);
                ulong k = d ^ keys[stripe + i];
                acc[i ^ 1] += d;
                acc[i] += (k & 0xFFFFFFFFUL) * (k >> 32);
            }

            if (++stripe == StripesPerBlock)
            {
                stripe = 0;
                for (int i = 0; i < Lanes.Count; i++)
                {
                    ulong a = acc[i];
                    a ^= a >> 47;
                    a ^= keys[24 + i];
                    acc[i] = a * P32;
                }
            }
        }
    }

    private static void VectorStripes(ref Lanes acc, ref int stripe, ReadOnlySpan<byte> data)
    {
        ref ulong keys = ref MemoryMarshal.GetArrayDataReference(s_keys);
        ref ulong lanes = ref Unsafe.As<Lanes, ulong>(ref acc);
        Vector256<ulong> lo = Vector256.LoadUnsafe(ref lanes);
        Vector256<ulong> hi = Vector256.LoadUnsafe(ref lanes, 4);
        ref byte input = ref MemoryMarshal.GetReference(data);
        int s = stripe;
        for (nuint at = 0; at < (nuint)data.Length; at += StripeSize)
        {
            Vector256<ulong> d0 = Vector256.LoadUnsafe(ref input, at).AsUInt64();
            Vector256<ulong> d1 = Vector256.LoadUnsafe(ref input, at + 32).AsUInt64();
            Vector256<ulong> k0 = d0 ^ Vector256.LoadUnsafe(ref keys, (nuint)s);
            Vector256<ulong> k1 = d1 ^ Vector256.LoadUnsafe(ref keys, (nuint)s + 4);
            // acc[i ^ 1] += d[i]: swap the 32-bit pairs that make each 64-bit lane's neighbour (words 2,3,0,1).
            lo += Avx2.Shuffle(d0.AsUInt32(), 0b01_00_11_10).AsUInt64();
            hi += Avx2.Shuffle(d1.AsUInt32(), 0b01_00_11_10).AsUInt64();
            lo += Avx2.Multiply(k0.AsUInt32(), Avx2.ShiftRightLogical(k0, 32).AsUInt32());
            hi += Avx2.Multiply(k1.AsUInt32(), Avx2.ShiftRightLogical(k1, 32).AsUInt32());
            if (++s == StripesPerBlock)
            {
                s = 0;
                lo = Scramble(lo, Vector256.LoadUnsafe(ref keys, 24));
                hi = Scramble(hi, Vector256.LoadUnsafe(ref keys, 28));
            }
        }

        stripe = s;
        lo.StoreUnsafe(ref lanes);
        hi.StoreUnsafe(ref lanes, 4);
    }

    /// <summary>a ^= a >> 47; a ^= key; a *= P32 (mod 2^64, as two 32x32 products: P32 has no high half).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector256<ulong> Scramble(Vector256<ulong> a, Vector256<ulong> key)
    {
        a ^= Avx2.ShiftRightLogical(a, 47);
        a ^= key;
        Vector256<uint> prime = Vector256.Create((uint)P32);
        Vector256<ulong> low = Avx2.Multiply(a.AsUInt32(), prime);
        Vector256<ulong> high = Avx2.Multiply(Avx2.ShiftRightLogical(a, 32).AsUInt32(), prime);
        return low + Avx2.ShiftLeftLogical(high, 32);
    }

    private static ulong SplitMix(ulong z)
    {
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9UL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBUL;
        return z ^ (z >> 31);
    }

    private static ulong[] MakeKeys()
    {
        var keys = new ulong[40];
        for (int i = 0; i < keys.Length; i++)
        {
            keys[i] = SplitMix((ulong)(i + 1) * 0x9E3779B97F4A7C15UL);
        }

        return keys;
    }

    /// <summary>The eight accumulator lanes.</summary>
    [InlineArray(Count)]
    private struct Lanes
    {
        public const int Count = 8;
        private ulong _element;
    }

    /// <summary>Bytes waiting to be hashed: small appends gather here (a whole number of stripes).</summary>
    [InlineArray(Size)]
    private struct Buffer
    {
        public const int Size = 8 * StripeSize;
        private byte _element;
    }
}
