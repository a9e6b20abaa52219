using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using CartoonSim.Snapshots;
using NUnit.Framework;

namespace CartoonSim.Tests.Snapshots;

/// <summary>The lockstep comparison sees a pose's fields, never the padding between them (which no field writes).</summary>
public class LockstepComparisonTests
{
    private static BodyPose SomePose()
    {
        var world = new CartoonWorld();
        BodyId body = world.CreateBody(new BodyDef { Position = new Vector3(0.3f, 2f, -0.1f), Velocity = new Vector3(1f, 2f, 0.5f) });
        world.Step(1f / 60f);
        return world.GetPose(body);
    }

    [Test]
    public void SameBits_IsTrue_WhenOnlyThePaddingBytesDiffer()
    {
        // The crowd lockstep test failed twice under load ("pose differs") while passing alone: it compared the poses'
        // bytes, padding included, and what the padding holds depends on what the stack held before (JIT tier, timing).
        int pad = Array.IndexOf(PaddingMask<BodyPose>.Tile, (byte)0);
        Assert.That(pad, Is.InRange(0, Unsafe.SizeOf<BodyPose>() - 1), "BodyPose has padding bytes");
        BodyPose a = SomePose();
        BodyPose b = a;
        Unsafe.Add(ref Unsafe.As<BodyPose, byte>(ref b), pad) ^= 0xA5;
        Assert.That(MemoryMarshal.AsBytes(new ReadOnlySpan<BodyPose>(in a)).SequenceEqual(MemoryMarshal.AsBytes(new ReadOnlySpan<BodyPose>(in b))), Is.False, "the bytes differ");
        Assert.That(Lockstep.SameBits(a, b), Is.True);
    }

    [Test]
    public void SameBits_IsFalse_WhenOneBitOfAFieldDiffers()
    {
        byte[] tile = PaddingMask<BodyPose>.Tile;
        BodyPose a = SomePose();
        for (int k = 0; k < Unsafe.SizeOf<BodyPose>(); k++)
        {
            if (tile[k] == 0)
            {
                continue;
            }

            BodyPose b = a;
            Unsafe.Add(ref Unsafe.As<BodyPose, byte>(ref b), k) ^= 0x01;
            Assert.That(Lockstep.SameBits(a, b), Is.False, $"byte {k}");
        }
    }
}
