using System;
using System.Linq;
using System.Runtime.Intrinsics;
using CartoonSim.Model;
using CartoonSim.Tests.Properties;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Model;

/// <summary>
/// The library's own sine and cosine of a collision's phase: within 1 ulp of float of the exact value (Math.Sin and
/// Math.Cos in double, whose error is far below a float's ulp) over the phases the stretch uses and over the whole
/// polynomial range, and the 8-lane form gives the scalar form's bits lane by lane.
/// </summary>
public class PhaseSineTests
{
    // The stretch's phase runs over [0, pi/2] (w_in t up to w_in t_mid = pi/2, w_out (t - t_mid) likewise), a few
    // float roundings beyond at most; this covers it with room.
    private const float PhaseTop = 1.6f;

    private static readonly float[] Awkward = [0f, -0f, MathF.PI / 2f, MathF.PI, -MathF.PI / 2f, PhaseSine.Limit, -PhaseSine.Limit, 1e6f, float.PositiveInfinity, float.NaN];

    [Test]
    public void SinAndCos_GiveTheHandWorkedValues_AtZeroAndTheQuarterTurns()
    {
        Assert.That(BitConverter.SingleToInt32Bits(PhaseSine.Sin(0f)), Is.EqualTo(0), "sin(+0) = +0");
        Assert.That(BitConverter.SingleToInt32Bits(PhaseSine.Sin(-0f)), Is.EqualTo(BitConverter.SingleToInt32Bits(-0f)), "sin(-0) = -0");
        Assert.That(PhaseSine.Cos(0f), Is.EqualTo(1f));

        // float(pi/2) = 1.57079637050628662109375 lies 4.37113900018624e-8 beyond pi/2: its sine is 1 - 9.6e-16 (rounds
        // to 1) and its cosine -sin(4.371139e-8) = -4.37113900018624e-8 (the cube term is 1e-23 of it).
        Assert.That(PhaseSine.Sin(MathF.PI / 2f), Is.EqualTo(1f));
        Assert.That(PhaseSine.Cos(MathF.PI / 2f), Is.EqualTo((float)-4.37113900018624e-8));

        // float(pi) = 3.1415927410125732421875 lies 8.74227800037248e-8 beyond pi: sin = -8.74227800037248e-8, cos = -1.
        Assert.That(PhaseSine.Sin(MathF.PI), Is.EqualTo((float)-8.74227800037248e-8));
        Assert.That(PhaseSine.Cos(MathF.PI), Is.EqualTo(-1f));

        // float(pi/6) = 0.52359879016876220703125 is 1.4570e-8 beyond pi/6: sin = 0.5 + cos(pi/6) 1.457e-8 = 0.5000000126,
        // nearer 0.5 than the next float (0.5 + 5.96e-8).
        Assert.That(PhaseSine.Sin(MathF.PI / 6f), Is.EqualTo(0.5f));

        // float(pi/4) = 0.785398185253143310546875 is 2.18557e-8 beyond pi/4: sin = 0.7071067812 + 0.7071067812 2.18557e-8 =
        // 0.7071067966, between the floats 0.70710676908 (2.76e-8 below) and 0.70710682869 (3.21e-8 above).
        Assert.That(PhaseSine.Sin(MathF.PI / 4f), Is.EqualTo(0.707106769f));
        Assert.That(PhaseSine.Sin(MathF.PI / 4f), Is.EqualTo(BitConverter.Int32BitsToSingle(BitConverter.SingleToInt32Bits(0.70710682869f) - 1)));
    }

    [Test]
    public void SinAndCos_StayWithinOneUlp_OverDensePhasesOfTheStretch()
    {
        // Every 61st float from +0 to 1.6 (17.5 million of them, the tiny ones included), both functions.
        int top = BitConverter.SingleToInt32Bits(PhaseTop);
        double worst = 0;
        for (int bits = 0; bits <= top; bits += 61)
        {
            float x = BitConverter.Int32BitsToSingle(bits);
            worst = Math.Max(worst, Ulps(PhaseSine.Sin(x), Math.Sin(x)));
            worst = Math.Max(worst, Ulps(PhaseSine.Cos(x), Math.Cos(x)));
        }

        Assert.That(worst, Is.LessThanOrEqualTo(1.0));
    }

    [Test]
    public void SinAndCos_StayWithinOneUlp_OverTheWholePolynomialRange()
    {
        PropertySeeds.Sample(Gen.Float[-PhaseSine.Limit, PhaseSine.Limit].Array[64], xs =>
        {
            foreach (float x in xs)
            {
                Assert.That(Ulps(PhaseSine.Sin(x), Math.Sin(x)), Is.LessThanOrEqualTo(1.0), $"sin {x:R}");
                Assert.That(Ulps(PhaseSine.Cos(x), Math.Cos(x)), Is.LessThanOrEqualTo(1.0), $"cos {x:R}");
            }
        }, 400, xs => string.Join(", ", xs));
    }

    [Test]
    public void SinAndCos_StayWithinOneUlp_NearTheMultiplesOfAQuarterTurn()
    {
        // Where the reduction cancels most: the 200 floats either side of k pi/2 for k up to the range's top.
        int quarters = (int)(PhaseSine.Limit / (MathF.PI / 2f));
        for (int k = -quarters; k <= quarters; k += 37)
        {
            int middle = BitConverter.SingleToInt32Bits((float)(k * (Math.PI / 2)));
            for (int d = -200; d <= 200; d++)
            {
                float x = BitConverter.Int32BitsToSingle(middle + d);
                if (k == 0 || !(MathF.Abs(x) <= PhaseSine.Limit))
                {
                    continue;
                }

                Assert.That(Ulps(PhaseSine.Sin(x), Math.Sin(x)), Is.LessThanOrEqualTo(1.0), $"sin {x:R}");
                Assert.That(Ulps(PhaseSine.Cos(x), Math.Cos(x)), Is.LessThanOrEqualTo(1.0), $"cos {x:R}");
            }
        }
    }

    [Test]
    public void SinAndCos_UseTheRuntimes_BeyondThePolynomialRange()
    {
        float[] xs = [PhaseSine.Limit * 1.0001f, -1e9f, 3e38f, float.PositiveInfinity, float.NegativeInfinity, float.NaN];
        foreach (float x in xs)
        {
            Assert.That(BitConverter.SingleToInt32Bits(PhaseSine.Sin(x)), Is.EqualTo(BitConverter.SingleToInt32Bits((float)Math.Sin(x))), $"sin {x:R}");
            Assert.That(BitConverter.SingleToInt32Bits(PhaseSine.Cos(x)), Is.EqualTo(BitConverter.SingleToInt32Bits((float)Math.Cos(x))), $"cos {x:R}");
        }
    }

    [Test]
    public void SinOrCos_GivesTheScalarBits_LaneByLane()
    {
        // Phases of the stretch, anything in the range, and the awkward values (signed zeros, quarter turns, the range's
        // edge and beyond, infinities, NaN): any lane beyond the range sends the vector to the scalar form.
        Gen<float> lane = Gen.OneOf(
            Gen.Float[0f, PhaseTop],
            Gen.Float[-PhaseSine.Limit, PhaseSine.Limit],
            Gen.Int[0, Awkward.Length - 1].Select(i => Awkward[i]),
            Gen.Float);
        var gen = from xs in lane.Array[8] from cosines in Gen.Bool.Array[8] select (xs, cosines);
        PropertySeeds.Sample(gen, t =>
        {
            (float[] xs, bool[] cosine) = t;
            float[] masks = new float[8];
            for (int k = 0; k < 8; k++)
            {
                masks[k] = cosine[k] ? BitConverter.Int32BitsToSingle(-1) : 0f;
            }

            Vector256<float> result = PhaseSine.SinOrCos(Vector256.Create<float>(xs), Vector256.Create<float>(masks));
            for (int k = 0; k < 8; k++)
            {
                float expected = cosine[k] ? PhaseSine.Cos(xs[k]) : PhaseSine.Sin(xs[k]);
                Assert.That(BitConverter.SingleToInt32Bits(result[k]), Is.EqualTo(BitConverter.SingleToInt32Bits(expected)), $"lane {k}: {(cosine[k] ? "cos" : "sin")} {xs[k]:R}");
            }
        }, 2000, t => string.Join(", ", t.Item1) + " / " + string.Join(", ", t.Item2));
    }

    [Test]
    public void SinOrCos_GivesTheScalarBits_OverDensePhasesOfTheStretch()
    {
        // Every 613th float from +0 to 1.6, eight at a time, sines and cosines alternating by lane.
        int top = BitConverter.SingleToInt32Bits(PhaseTop);
        Span<float> xs = stackalloc float[8];
        Vector256<float> alternate = Vector256.Create(0f, BitConverter.Int32BitsToSingle(-1), 0f, BitConverter.Int32BitsToSingle(-1),
            0f, BitConverter.Int32BitsToSingle(-1), 0f, BitConverter.Int32BitsToSingle(-1));
        for (int bits = 0; bits <= top; bits += 8 * 613)
        {
            for (int k = 0; k < 8; k++)
            {
                xs[k] = BitConverter.Int32BitsToSingle(Math.Min(bits + (k * 613), top));
            }

            Vector256<float> result = PhaseSine.SinOrCos(Vector256.Create<float>(xs), alternate);
            for (int k = 0; k < 8; k++)
            {
                float expected = (k & 1) != 0 ? PhaseSine.Cos(xs[k]) : PhaseSine.Sin(xs[k]);
                if (BitConverter.SingleToInt32Bits(result[k]) != BitConverter.SingleToInt32Bits(expected))
                {
                    Assert.Fail($"lane {k} at {xs[k]:R}: {result[k]:R} against {expected:R}");
                }
            }
        }
    }

    /// <summary>
    /// |<paramref name="actual"/> - <paramref name="exact"/>| in units of the float spacing at <paramref name="exact"/>
    /// (the smaller spacing at a power of two, so the measure is never lenient).
    /// </summary>
    private static double Ulps(float actual, double exact)
    {
        float near = MathF.Abs((float)exact);
        double spacing = Math.Min(MathF.BitIncrement(near) - near, near - MathF.BitDecrement(near));
        if (near == 0f)
        {
            spacing = float.Epsilon;
        }

        return Math.Abs(actual - exact) / spacing;
    }
}
