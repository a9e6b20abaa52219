using System;
using System.Numerics;
using CartoonSim.Model;
using NUnit.Framework;

namespace CartoonSim.Tests.Model;

/// <summary>
/// <see cref="Alignment.AlignAlongPathBeforeVelocity"/> tells the free passes where a path's rules (apex, steep window,
/// start lean) come to nothing more than <see cref="Alignment.Align"/> onto the end velocity, so a lane keeps the
/// alignment the vector pass stored. Checked against the rules as they were written before the split (the reference
/// below, statement for statement), bit for bit, over random paths crowded round the apex of steep and level flights.
/// </summary>
public sealed class AlongPathVelocityTests
{
    [Test]
    public void AlignAlongPath_GivesTheReferenceRulesBits_ForRandomPathsRoundTheApex()
    {
        var random = new Random(11);
        int plain = 0, turned = 0;
        for (int n = 0; n < 200_000; n++)
        {
            (Quaternion q0, float s0, Vector3 from, Vector3 to, Vector3 gravity) = Draw(random);

            Quaternion expected = q0;
            float expectedSign = s0;
            ReferenceAlignAlongPath(ref expected, ref expectedSign, from, to, gravity);

            Quaternion q = q0;
            float s = s0;
            Alignment.AlignAlongPath(ref q, ref s, from, to, gravity);
            Assert.That(Bits(q, s), Is.EqualTo(Bits(expected, expectedSign)), $"AlignAlongPath, draw {n}: from {from:R} to {to:R}");

            Quaternion kept = q0;
            float keptSign = s0;
            if (Alignment.AlignAlongPathBeforeVelocity(ref kept, ref keptSign, from, to, gravity))
            {
                turned++;
                Assert.That(Bits(kept, keptSign), Is.EqualTo(Bits(expected, expectedSign)), $"turned, draw {n}: from {from:R} to {to:R}");
                continue;
            }

            // False: untouched, and the align onto the end velocity alone is the whole rule.
            plain++;
            Assert.That(Bits(kept, keptSign), Is.EqualTo(Bits(q0, s0)), $"untouched, draw {n}");
            Alignment.Align(ref kept, ref keptSign, to);
            Assert.That(Bits(kept, keptSign), Is.EqualTo(Bits(expected, expectedSign)), $"plain, draw {n}: from {from:R} to {to:R}");
        }

        // Both answers must be common among these paths (about seven in eight come to the plain align).
        Assert.That(plain, Is.GreaterThan(100_000), "paths whose rules are the plain align");
        Assert.That(turned, Is.GreaterThan(15_000), "paths through an apex, a steep window or a start lean");
    }

    [Test]
    public void PlainAlongPathLanes_MarkOnlyPathsWhoseRulesAreThePlainAlign_ForRandomPathsRoundTheApex()
    {
        var random = new Random(12);
        int plain = 0, left = 0;
        Span<float> f = stackalloc float[6 * 16];
        var q = new Quaternion[16];
        var from = new Vector3[16];
        var to = new Vector3[16];
        for (int n = 0; n < 12_000; n++)
        {
            // One gravity per block, as in a world.
            Vector3 gravity = Draw(random).Gravity;
            for (int k = 0; k < 16; k++)
            {
                Vector3 g;
                do
                {
                    (q[k], _, from[k], to[k], g) = Draw(random);
                }
                while (g != new Vector3(0f, -9.81f, 0f) && gravity == new Vector3(0f, -9.81f, 0f));

                // Re-aim the path under this block's gravity (the same kinds of start, the end a step later).
                float dt = (float)(1.0 / (20 + random.Next(221)));
                to[k] = from[k] + (gravity * dt);
                f[k] = from[k].X;
                f[16 + k] = from[k].Y;
                f[32 + k] = from[k].Z;
                f[48 + k] = to[k].X;
                f[64 + k] = to[k].Y;
                f[80 + k] = to[k].Z;
            }

            float gg = (gravity.X * gravity.X) + (gravity.Y * gravity.Y) + (gravity.Z * gravity.Z);
            uint lanes = CartoonWorld.PlainAlongPathLanes512(Row(f, 0), Row(f, 1), Row(f, 2), Row(f, 3), Row(f, 4), Row(f, 5), gravity, gg);
            for (int k = 0; k < 16; k++)
            {
                Quaternion turned = q[k];
                float sign = 1f;
                bool rules = Alignment.AlignAlongPathBeforeVelocity(ref turned, ref sign, from[k], to[k], gravity);
                if ((lanes & (1u << k)) != 0)
                {
                    plain++;
                    Assert.That(rules, Is.False, $"block {n} lane {k}: from {from[k]:R} to {to[k]:R} under {gravity:R} marked plain");
                }
                else
                {
                    left++;
                }
            }
        }

        // Most paths are plain; the ones left are the apex passes, the steep starts inside their window and the steep ends in it.
        Assert.That(plain, Is.GreaterThan(100_000), "lanes marked plain");
        Assert.That(left, Is.GreaterThan(15_000), "lanes left to the scalar rules");
    }

    private static System.Runtime.Intrinsics.Vector512<float> Row(Span<float> f, int row) => System.Runtime.Intrinsics.Vector512.Create((ReadOnlySpan<float>)f.Slice(16 * row, 16));

    [Test]
    public void AlignAlongPathBeforeVelocity_LeavesAVerticalBounceToThePlainAlign_WhenItIsOutOfItsWindow()
    {
        // Straight up at 3 m/s, 1/60 s of gravity later: steep (no speed across), window 0, no apex in the step.
        var gravity = new Vector3(0f, -9.81f, 0f);
        var from = new Vector3(0f, 3f, 0f);
        Vector3 to = from + (gravity / 60f);
        Quaternion q = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);
        float sign = 1f;
        Assert.That(Alignment.AlignAlongPathBeforeVelocity(ref q, ref sign, from, to, gravity), Is.False);
        // Through its apex (3 mm/s up to 0.16 m/s down) the axis is turned through the vertical: not the plain align.
        from = new Vector3(0f, 0.003f, 0f);
        to = from + (gravity / 60f);
        Assert.That(Alignment.AlignAlongPathBeforeVelocity(ref q, ref sign, from, to, gravity), Is.True);
    }

    /// <summary>A start orientation, sign and a path of one step (1/240 to 1/20 s) under gravity, of one of four kinds.</summary>
    private static (Quaternion Q, float Sign, Vector3 From, Vector3 To, Vector3 Gravity) Draw(Random random)
    {
        Vector3 gravity = random.Next(4) == 0 ? RandomUnit(random) * (float)(0.5 + (19.5 * random.NextDouble())) : new Vector3(0f, -9.81f, 0f);
        float g = gravity.Length();
        Vector3 down = gravity / g;
        Vector3 side = Vector3.Normalize(Vector3.Cross(down, RandomUnit(random)));
        float steep = Alignment.SteepSpeed(g);
        float dt = (float)(1.0 / (20 + random.Next(221)));
        float along = (float)((random.NextDouble() - 0.6) * 6.0) * steep;
        float across = random.Next(4) switch
        {
            0 => 0f,                                                   // exactly vertical
            1 => (float)Math.Pow(10, -8 + (7 * random.NextDouble())),  // within round-off of it
            2 => (float)(random.NextDouble() * 1.2) * steep,           // steep or just not
            _ => (float)(1 + (4 * random.NextDouble())) * steep,       // level enough to have an apex direction
        };
        Vector3 from = (down * along) + (side * across);
        if (random.Next(8) == 0)
        {
            from = (down * (float)((random.NextDouble() - 0.5) * 0.02)) + (side * across);
        }

        Vector3 to = from + (gravity * dt);
        Quaternion q = random.Next(3) switch
        {
            // Along the start velocity (as a free flight keeps it), upright, or anywhere.
            0 when from.LengthSquared() > 1e-12f => Between(Vector3.UnitX, Vector3.Normalize(from)),
            1 => Between(Vector3.UnitX, -down),
            _ => Quaternion.Normalize(new Quaternion(RandomUnit(random), (float)(random.NextDouble() * 2 - 1))),
        };
        return (q, random.Next(2) == 0 ? 1f : -1f, from, to, gravity);
    }

    private static Quaternion Between(Vector3 a, Vector3 b)
    {
        Vector3 axis = Vector3.Cross(a, b);
        float w = 1f + Vector3.Dot(a, b);
        return w < 1e-6f ? Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI) : Quaternion.Normalize(new Quaternion(axis, w));
    }

    private static Vector3 RandomUnit(Random random)
    {
        while (true)
        {
            var v = new Vector3((float)(random.NextDouble() * 2 - 1), (float)(random.NextDouble() * 2 - 1), (float)(random.NextDouble() * 2 - 1));
            float l = v.Length();
            if (l > 0.1f && l <= 1f)
            {
                return v / l;
            }
        }
    }

    private static (uint, uint, uint, uint, uint) Bits(Quaternion q, float s) =>
        (BitConverter.SingleToUInt32Bits(q.X), BitConverter.SingleToUInt32Bits(q.Y), BitConverter.SingleToUInt32Bits(q.Z), BitConverter.SingleToUInt32Bits(q.W), BitConverter.SingleToUInt32Bits(s));

    /// <summary><see cref="Alignment.AlignAlongPath"/> as it was written in one piece, before the plain case was split out.</summary>
    private static void ReferenceAlignAlongPath(ref Quaternion orientation, ref float forwardSign, Vector3 from, Vector3 to, Vector3 gravity)
    {
        float gg = gravity.X * gravity.X + gravity.Y * gravity.Y + gravity.Z * gravity.Z;
        if (gg > Alignment.MinGravitySquared)
        {
            float g = MathF.Sqrt(gg);
            float steep = Alignment.SteepSpeed(g);
            float alongFrom = (from.X * gravity.X + from.Y * gravity.Y + from.Z * gravity.Z) / g;
            Vector3 acrossFrom = from - gravity * (alongFrom / g);
            float acrossSq = acrossFrom.LengthSquared();
            if (acrossSq < steep * steep)
            {
                float alongTo = (to.X * gravity.X + to.Y * gravity.Y + to.Z * gravity.Z) / g;
                Vector3 across = to - gravity * (alongTo / g);
                Vector3 down = gravity * (1f / g);
                float window = Alignment.SteepWindowFrom(orientation, down, alongFrom, MathF.Sqrt(acrossSq), g, out bool noWindow);
                if (noWindow)
                {
                    Alignment.Align(ref orientation, ref forwardSign, Alignment.SteepTarget(from, down, alongFrom, acrossFrom, window));
                }

                if (alongFrom < 0f && alongTo > 0f)
                {
                    Alignment.Align(ref orientation, ref forwardSign, down);
                }

                float fromSq = (from.X * from.X) + (from.Y * from.Y) + (from.Z * from.Z);
                Vector3 target = Alignment.SteepTarget(to, down, alongTo, across, window, fromSq >= Alignment.HoldSpeed * Alignment.HoldSpeed);
                Alignment.Align(ref orientation, ref forwardSign, target);
                return;
            }

            Vector3 change = to - from;
            float span = (change.X * gravity.X + change.Y * gravity.Y + change.Z * gravity.Z) / gg;
            float apex = -(from.X * gravity.X + from.Y * gravity.Y + from.Z * gravity.Z) / gg;
            if (apex > 0f && apex <= span)
            {
                Alignment.Align(ref orientation, ref forwardSign, from + gravity * apex);
            }
        }

        Alignment.Align(ref orientation, ref forwardSign, to);
    }
}
