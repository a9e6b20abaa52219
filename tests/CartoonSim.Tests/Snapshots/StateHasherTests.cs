using System;
using CartoonSim.Snapshots;
using NUnit.Framework;

namespace CartoonSim.Tests.Snapshots;

/// <summary>The snapshot hash: its value against an independent transcription, its paths, its streaming, what it tells apart.</summary>
public class StateHasherTests
{
    private const ulong Seed = 0x43534E5000000002UL;

    private static byte[] Pattern(int length)
    {
        byte[] data = new byte[length];
        for (int i = 0; i < length; i++)
        {
            data[i] = (byte)(i * 7 + 3);
        }

        return data;
    }

    /// <summary>Vectors printed by state_hasher_reference.py (a Python transcription of docs/snapshot-format.md), seed 0x43534E5000000002.</summary>
    [TestCase(0, 0xAEDACBD4D358F9FAUL)]
    [TestCase(1, 0xB690A4E8A0458B81UL)]
    [TestCase(63, 0x5ECF9BF4370F761CUL)]
    [TestCase(64, 0xB116899FBE6C061DUL)]
    [TestCase(100, 0x2E1E57816E05E2ACUL)]
    [TestCase(1024, 0x570B060EEB706189UL)]
    [TestCase(1500, 0xB4D5268872FD774BUL)]
    public void Hash_EqualsTheReferenceTranscription_ForThePatternBytes(int length, ulong expected)
    {
        byte[] data = Pattern(length);
        Assert.That(StateHasher.Hash(data, Seed).ToString("X16"), Is.EqualTo(expected.ToString("X16")), "vector path (AVX2 when present)");
        Assert.That(StateHasher.HashScalar(data, Seed).ToString("X16"), Is.EqualTo(expected.ToString("X16")), "scalar path");
    }

    [Test]
    public void Hash_IsTheSame_WhateverPiecesTheBytesArriveIn()
    {
        byte[] data = Pattern(5000);
        ulong whole = StateHasher.Hash(data, Seed);
        var random = new Random(3);
        for (int trial = 0; trial < 20; trial++)
        {
            var hasher = new StateHasher(Seed);
            int at = 0;
            while (at < data.Length)
            {
                // Pieces from 0 bytes to more than the gathering buffer (512) and a block (1 KiB).
                int take = Math.Min(data.Length - at, random.Next(0, trial % 2 == 0 ? 80 : 1500));
                hasher.Append(data.AsSpan(at, take));
                at += take;
            }

            Assert.That(hasher.Finish(), Is.EqualTo(whole), $"trial {trial}");
        }
    }

    [Test]
    public void Hash_Changes_WhenOneBitFlips_OrTwoStripesSwap_OrAZeroIsAppended()
    {
        byte[] data = Pattern(4096);
        ulong original = StateHasher.Hash(data, Seed);
        for (int at = 0; at < data.Length; at += 61)
        {
            data[at] ^= 0x04;
            Assert.That(StateHasher.Hash(data, Seed), Is.Not.EqualTo(original), $"bit 2 of byte {at}");
            data[at] ^= 0x04;
        }

        // Two 64-byte stripes of one block exchanged: each place has its own key, so the sum changes.
        byte[] swapped = (byte[])data.Clone();
        data.AsSpan(128, 64).CopyTo(swapped.AsSpan(320));
        data.AsSpan(320, 64).CopyTo(swapped.AsSpan(128));
        Assert.That(StateHasher.Hash(swapped, Seed), Is.Not.EqualTo(original));

        byte[] longer = new byte[data.Length + 1];
        data.CopyTo(longer, 0);
        Assert.That(StateHasher.Hash(longer, Seed), Is.Not.EqualTo(original), "a trailing zero byte");
        Assert.That(StateHasher.Hash(data, Seed + 1), Is.Not.EqualTo(original), "another seed");
    }
}
