using System;
using System.Globalization;
using System.Runtime.Intrinsics;
using CartoonSim.Tests.Properties;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.FreeFlight;

/// <summary>
/// The free pass's apex lane test has no division: it must flag every lane where the scalar
/// <c>Alignment.AlignAlongPath</c> takes its apex (apex = rise / gg &gt; 0 and apex &lt;= span = change / gg,
/// in float), or the vector lane would align otherwise than the scalar code; flagging more only costs a scalar call.
/// </summary>
public class ApexLanesTests
{
    /// <summary>The scalar rule's test, with its operations (the numerators are the same floats).</summary>
    private static bool ScalarApex(float rise, float change, float gg)
    {
        float apex = rise / gg;
        float span = change / gg;
        return apex > 0f && apex <= span;
    }

    private static bool Flagged512(float rise, float change, float gg) =>
        CartoonWorld.ApexLanes512(Vector512.Create(rise), Vector512.Create(change), gg).ExtractMostSignificantBits() == 0xFFFFUL;

    private static bool Flagged256(float rise, float change, float gg) =>
        CartoonWorld.ApexLanes256(Vector256.Create(rise), Vector256.Create(change), gg).ExtractMostSignificantBits() == 0xFFu;

    [TestCase(1f, 2f, 4f, true)] // apex 0.25 <= span 0.5
    [TestCase(1f, 0.5f, 4f, false)] // apex 0.25 > span 0.125, and 0.999999 x 1 > 0.5
    [TestCase(-1f, 5f, 4f, false)] // apex -0.25: past the apex already
    [TestCase(0f, 5f, 4f, false)] // apex 0 is not > 0
    [TestCase(2f, 2f, 9.81f, true)] // apex == span
    public void ApexLanes_FlagTheApex_AsWorkedOutByHand(float rise, float change, float gg, bool expected)
    {
        Assert.That(ScalarApex(rise, change, gg), Is.EqualTo(expected), "the hand-worked scalar answer");
        Assert.That(Flagged512(rise, change, gg), Is.EqualTo(expected), "Vector512");
        Assert.That(Flagged256(rise, change, gg), Is.EqualTo(expected), "Vector256");
    }

    [Test]
    public void ApexLanes_FlagALane_WhoseQuotientsRoundTogether()
    {
        // rise = 1.5 + 2 ulp > change = 1.5 + 1 ulp, yet both quotients by 1.5 round to 1 + 2^-23: the scalar test
        // takes the apex (apex == span), so the lane must be flagged although rise > change.
        float change = MathF.BitIncrement(1.5f), rise = MathF.BitIncrement(change);
        Assert.That(rise / 1.5f, Is.EqualTo(change / 1.5f));
        Assert.That(rise / 1.5f, Is.EqualTo(1f + MathF.Pow(2f, -23f)));
        Assert.That(ScalarApex(rise, change, 1.5f), Is.True);
        Assert.That(Flagged512(rise, change, 1.5f), Is.True);
        Assert.That(Flagged256(rise, change, 1.5f), Is.True);
    }

    [Test]
    public void ApexLanes_FlagEveryLaneTheScalarApexTakes_ForAnyFloats()
    {
        // Any bit pattern (NaN, infinities, subnormals included) for rise; change a few ulps from rise, or any float;
        // gg over the whole positive range, tiny and huge included.
        Gen<float> any = Gen.UInt.Select(BitConverter.UInt32BitsToSingle);
        Gen<float> positive = Gen.OneOf(
            Gen.UInt[0x00000001u, 0x7F7FFFFFu].Select(BitConverter.UInt32BitsToSingle),
            Gen.Float[0.5f, 200f],
            Gen.Const(1.5f),
            Gen.Const(96.2361f));
        Gen<(float Rise, float Change, float Gg)> gen =
            from rise in Gen.OneOf(any, Gen.Float[-1e3f, 1e3f], Gen.UInt[0x00000001u, 0x00FFFFFFu].Select(BitConverter.UInt32BitsToSingle))
            from near in Gen.Bool
            from ulps in Gen.Int[-6, 6]
            from other in any
            from gg in positive
            select (rise, near ? Step(rise, ulps) : other, gg);
        PropertySeeds.Sample(gen, c =>
        {
            if (ScalarApex(c.Rise, c.Change, c.Gg))
            {
                Assert.That(Flagged512(c.Rise, c.Change, c.Gg), Is.True, "Vector512");
                Assert.That(Flagged256(c.Rise, c.Change, c.Gg), Is.True, "Vector256");
            }
        }, 50_000, c => string.Create(CultureInfo.InvariantCulture, $"rise {c.Rise:R} change {c.Change:R} gg {c.Gg:R}"));
    }

    /// <summary><paramref name="x"/> moved by <paramref name="ulps"/> representable floats.</summary>
    private static float Step(float x, int ulps)
    {
        for (; ulps > 0; ulps--)
        {
            x = MathF.BitIncrement(x);
        }

        for (; ulps < 0; ulps++)
        {
            x = MathF.BitDecrement(x);
        }

        return x;
    }
}
