using System;
using System.Numerics;
using CartoonSim.Model;
using NUnit.Framework;

namespace CartoonSim.Tests.Model;

/// <summary>
/// <see cref="Alignment.AlignAlongPath"/> on a steep path gives the same orientation whatever steps the path is cut into:
/// a pair search evaluates a body's flight from where it starts, while the body itself is moved step by step to each
/// event, and the two must agree (a crowd overlapped by centimetres where they did not).
/// </summary>
public sealed class SteepPathCutTests
{
    private static readonly Vector3 Gravity = new(0f, -9.81f, 0f);

    /// <summary>The axis (times the forward sign) after aligning from <paramref name="v0"/> through the cut times to the end, as a free body is moved.</summary>
    private static Vector3 AxisAfter(Quaternion q, float sign, Vector3 v0, float[] cuts, float end)
    {
        Vector3 previous = v0;
        foreach (float c in cuts)
        {
            Vector3 v = v0 + Gravity * c;
            Alignment.AlignAlongPath(ref q, ref sign, previous, v, Gravity);
            previous = v;
        }

        Alignment.AlignAlongPath(ref q, ref sign, previous, v0 + Gravity * end, Gravity);
        return Alignment.PrincipalAxis(q) * sign;
    }

    [Test]
    public void SteepPath_EndsAlignedAsUncut_WhenCutInsideTheBandRoundItsApex()
    {
        // Rising at 0.17 m/s, 0.29 m/s across (steep: under 9.81 / 2 pi), ending 1/60 s later 9.7 mm/s short of the
        // apex: the lean there (along 9.7 mm/s, across part scaled by (u/W)^2) is shorter than the hold speed. Uncut,
        // the axis kept its start lean; cut at 10 ms it followed the lean to there. Both now follow it to the end.
        var v0 = new Vector3(0.0969f, 0.1732f, -0.2689f);
        Quaternion q = Quaternion.Identity;
        float sign = 1f;
        Alignment.AlignAlongPath(ref q, ref sign, v0, v0, Gravity);
        Vector3 whole = AxisAfter(q, sign, v0, [], 1f / 60f);
        Vector3 cut = AxisAfter(q, sign, v0, [0.01f], 1f / 60f);
        Assert.That((whole - cut).Length(), Is.LessThan(1e-4f));
    }

    [Test]
    public void SteepPath_EndsAlignedAsUncut_WhenCutWithinAQuarterOfItsWindow()
    {
        // Across 1.50 m/s (steep, window W = 1.53 m/s), rising at 0.46 m/s (inside the window, above W/4 = 0.38): the
        // start axis's lean fixes a narrower window. A cut at 0.37 m/s (under W/4) used to take the full window there
        // and swing the axis about 60 degrees in one step (a body in a crowd overlapped another by 4.8 mm).
        var v0 = new Vector3(-1.3776f, 0.4626f, -0.5846f);
        var q = Quaternion.Normalize(new Quaternion(-0.8631f, 0.0980f, -0.2568f, 0.4237f));
        float sign = -1f;
        float cutAt = (0.4626f - 0.3687f) / 9.81f;
        Vector3 whole = AxisAfter(q, sign, v0, [], 1f / 60f);
        Vector3 cut = AxisAfter(q, sign, v0, [cutAt], 1f / 60f);
        Assert.That((whole - cut).Length(), Is.LessThan(1e-4f));
    }

    [Test]
    public void SteepPath_TurnsThroughTheVertical_WhenOneStepCrossesTheApexOfANarrowWindow()
    {
        // Across 1.5 m/s along x (steep, full window 1.53 m/s), rising at 0.1 m/s, the axis on the lean of a window of
        // 0.427 m/s (a body thrown up at 0.427 m/s, 1/30 s earlier): target (1.5 (0.1 / 0.427)², 0.1) = (0.0823, 0.1),
        // 50.55 degrees above +x. 1/30 s later it falls at 0.227 m/s: target (1.5 (0.227 / 0.427)², -0.227) =
        // (0.4239, -0.227), 28.17 degrees below +x. Through the upright (the uncut path), the axis turns 101.28 degrees
        // to 151.83 degrees about z, the forward sign flipped to -1. One turn onto the end lean went 78.72 degrees the
        // other way, through the level, to -28.17 degrees with the sign kept: the same axis times sign, the body half a
        // turn about the path plane's normal from where the cut path puts it.
        var v0 = new Vector3(1.5f, 0.1f, 0f);
        float start = MathF.Atan2(0.1f, 1.5f * (0.1f / 0.427f) * (0.1f / 0.427f));
        Quaternion q = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, start);
        Quaternion whole = q, cut = q;
        float wholeSign = 1f, cutSign = 1f;
        Alignment.AlignAlongPath(ref whole, ref wholeSign, v0, v0 + Gravity / 30f, Gravity);
        Vector3 previous = v0;
        for (int k = 1; k <= 8; k++)
        {
            Vector3 v = v0 + Gravity * (k / 240f);
            Alignment.AlignAlongPath(ref cut, ref cutSign, previous, v, Gravity);
            previous = v;
        }

        float end = MathF.PI - MathF.Atan2(0.227f, 1.5f * (0.227f / 0.427f) * (0.227f / 0.427f));
        Quaternion expected = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, end);
        Assert.That(end * 180f / MathF.PI, Is.EqualTo(151.83f).Within(0.01f));
        // |q . q'| = cos(half the angle between the rotations): within 1e-3 rad of each other.
        Assert.That(MathF.Abs(Quaternion.Dot(whole, expected)), Is.GreaterThan(MathF.Cos(5e-4f)), $"whole step: {whole}");
        Assert.That(MathF.Abs(Quaternion.Dot(cut, expected)), Is.GreaterThan(MathF.Cos(5e-4f)), $"cut: {cut}");
        Assert.That(wholeSign, Is.EqualTo(-1f));
        Assert.That(cutSign, Is.EqualTo(-1f));
    }

    [Test]
    public void SteepPath_EndsAlignedAsUncut_OverRandomPathsAndCuts()
    {
        // 20,000 paths (half of them slow, most steep), each cut into 1 to 8 random steps of one frame: before the fixes
        // 2,411 ended more than 1 cm (on a unit axis) from the uncut pose, up to 0.99; now the worst is round-off.
        var random = new Random(1);
        float worst = 0f;
        for (int trial = 0; trial < 20000; trial++)
        {
            var v0 = new Vector3(random.NextSingle() * 3f - 1.5f, random.NextSingle() * 3f - 1.5f, random.NextSingle() * 3f - 1.5f) * (trial % 2 == 0 ? 1f : 0.2f);
            var q = Quaternion.Normalize(new Quaternion(random.NextSingle() - 0.5f, random.NextSingle() - 0.5f, random.NextSingle() - 0.5f, random.NextSingle() - 0.5f));
            float sign = 1f;
            Alignment.AlignAlongPath(ref q, ref sign, v0, v0, Gravity);
            var cuts = new float[1 + random.Next(8)];
            for (int k = 0; k < cuts.Length; k++)
            {
                cuts[k] = random.NextSingle() / 60f;
            }

            Array.Sort(cuts);
            worst = MathF.Max(worst, (AxisAfter(q, sign, v0, [], 1f / 60f) - AxisAfter(q, sign, v0, cuts, 1f / 60f)).Length());
        }

        Assert.That(worst, Is.LessThan(1e-3f));
    }
}
