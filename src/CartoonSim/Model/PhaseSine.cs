using System;
using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics;

namespace CartoonSim.Model;

/// <summary>
/// The library's own sine and cosine of a collision's phase (the stretch's <c>sin(w_in t)</c> and <c>cos(w_out (t - t_mid))</c>,
/// docs/model.md): a range reduction to [-pi/4, pi/4] and Taylor polynomials, evaluated in double and rounded to float,
/// with a scalar form and an 8-lane form (in two vectors of four doubles, or one of eight where the CPU has 512-bit vectors) that give the same bits lane by lane (the same operations in the same order,
/// no fused multiply-adds in either), so the collision pass's vector lanes and the scalar pose agree, and motion does
/// not depend on the platform's libm. Within 1 ulp of float of the exact value for |x| &lt;= <see cref="Limit"/>
/// (tested); beyond it (a phase the model never reaches) the runtime's <see cref="Math.Sin(double)"/> is used.
/// </summary>
internal static class PhaseSine
{
    /// <summary>The largest |x| the polynomial path takes (2^16): the reduction's quotient then stays below 2^16, so k P1 is exact.</summary>
    internal const float Limit = 65536f;

    // 2/pi, rounded to double.
    private const double TwoOverPi = 0.6366197723675814;

    // pi/2 = P1 + P2: P1 is pi/2 rounded to 33 significant bits, so k P1 is exact for |k| < 2^20 (53 - 33 bits), and
    // x - k P1 is exact too (both are multiples of P1's last bit within a factor of the result); P2 is the rest, rounded
    // to double. The reduced r is within about 2^-72 + 2^-53 |r| of x - k pi/2.
    private const double P1 = 1.5707963267341256;
    private const double P2 = 6.077100506506192e-11;

    // Adding 1.5 * 2^52 rounds a double of magnitude below 2^51 to the nearest integer (ties to even), which then sits
    // in the low bits of the sum's significand: the quotient k both as a double and as an integer, with adds only.
    private const double RoundShift = 6755399441055744.0;

    // Taylor coefficients 1/n! with the signs of sin and cos. On |r| <= pi/4 the first omitted terms are r^15/15! (2.9e-14
    // of sin r) and r^16/16! (1.0e-15 of cos r): far below float's half ulp (3e-8), so the double result rounds to the
    // float nearest the exact value except within a few 1e-14 of a halfway point.
    private const double S3 = -0.16666666666666666, S5 = 0.008333333333333333, S7 = -0.0001984126984126984;
    private const double S9 = 2.7557319223985893e-06, S11 = -2.505210838544172e-08, S13 = 1.6059043836821613e-10;
    private const double C2 = -0.5, C4 = 0.041666666666666664, C6 = -0.001388888888888889, C8 = 2.48015873015873e-05;
    private const double C10 = -2.755731922398589e-07, C12 = 2.08767569878681e-09, C14 = -1.1470745597729725e-11;

    /// <summary>sin <paramref name="x"/>, rounded to float.</summary>
    public static float Sin(float x) => MathF.Abs(x) <= Limit ? Quadrant(x, 0) : (float)Math.Sin(x);

    /// <summary>cos <paramref name="x"/>, rounded to float.</summary>
    public static float Cos(float x) => MathF.Abs(x) <= Limit ? Quadrant(x, 1) : (float)Math.Cos(x);

    /// <summary>
    /// Lane by lane, cos of <paramref name="x"/> where <paramref name="cosine"/> is set (all bits) and sin where it is 0:
    /// the bits of <see cref="Sin"/> or <see cref="Cos"/> of each lane.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector256<float> SinOrCos(Vector256<float> x, Vector256<float> cosine)
    {
        // cos x = sin(x + pi/2): one quadrant on, the same reduction.
        (Vector256<long> shiftLow, Vector256<long> shiftHigh) = Vector256.Widen(cosine.AsInt32() & Vector256.Create(1));
        (Vector256<double> low, Vector256<double> high) = Vector256.Widen(x);
        Vector256<float> result;
        if (Vector512.IsHardwareAccelerated)
        {
            // The eight doubles in one vector: each lane's operations are the same, so are its bits.
            Vector512<double> both = Quadrant(Vector512.Create(low, high), Vector512.Create(shiftLow, shiftHigh));
            result = Vector256.Narrow(both.GetLower(), both.GetUpper());
        }
        else
        {
            result = Vector256.Narrow(Quadrant(low, shiftLow), Quadrant(high, shiftHigh));
        }

        Vector256<float> inRange = Vector256.LessThanOrEqual(Vector256.Abs(x), Vector256.Create(Limit));
        return inRange.ExtractMostSignificantBits() == 0xFFu ? result : LaneByLane(x, cosine);
    }

    // A lane beyond the polynomial's range (or NaN): the scalar form for every lane, so each is what it gives.
    [MethodImpl(MethodImplOptions.NoInlining)]
    private static Vector256<float> LaneByLane(Vector256<float> x, Vector256<float> cosine)
    {
        Span<float> lanes = stackalloc float[Vector256<float>.Count];
        for (int k = 0; k < lanes.Length; k++)
        {
            lanes[k] = BitConverter.SingleToInt32Bits(cosine.GetElement(k)) != 0 ? Cos(x.GetElement(k)) : Sin(x.GetElement(k));
        }

        return Vector256.Create<float>(lanes);
    }

    /// <summary>sin(<paramref name="x"/> + <paramref name="shift"/> pi/2) for |x| &lt;= <see cref="Limit"/>, rounded to float.</summary>
    private static float Quadrant(float x, long shift)
    {
        double xd = x;
        double shifted = (xd * TwoOverPi) + RoundShift;
        double k = shifted - RoundShift;
        long quadrant = BitConverter.DoubleToInt64Bits(shifted) + shift;
        double r = (xd - (k * P1)) - (k * P2);
        double r2 = r * r;
        double sp = S11 + (r2 * S13);
        sp = S9 + (r2 * sp);
        sp = S7 + (r2 * sp);
        sp = S5 + (r2 * sp);
        sp = S3 + (r2 * sp);
        // r (1 + r^2 p), not r + r^3 p: the same to a double's rounding, and sin(-0) keeps its sign.
        double sin = r * (1.0 + (r2 * sp));
        double cp = C12 + (r2 * C14);
        cp = C10 + (r2 * cp);
        cp = C8 + (r2 * cp);
        cp = C6 + (r2 * cp);
        cp = C4 + (r2 * cp);
        cp = C2 + (r2 * cp);
        double cos = 1.0 + (r2 * cp);
        // Quadrant q: sin, cos, -sin, -cos of r (bit 0 picks the polynomial, bit 1 flips the sign).
        double value = (quadrant & 1) != 0 ? cos : sin;
        return (float)BitConverter.Int64BitsToDouble(BitConverter.DoubleToInt64Bits(value) ^ ((quadrant & 2) << 62));
    }

    /// <summary><see cref="Quadrant(float, long)"/> lane by lane, in four doubles.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector256<double> Quadrant(Vector256<double> xd, Vector256<long> shift)
    {
        Vector256<double> roundShift = Vector256.Create(RoundShift);
        Vector256<double> shifted = (xd * Vector256.Create(TwoOverPi)) + roundShift;
        Vector256<double> k = shifted - roundShift;
        Vector256<long> quadrant = shifted.AsInt64() + shift;
        Vector256<double> r = (xd - (k * Vector256.Create(P1))) - (k * Vector256.Create(P2));
        Vector256<double> r2 = r * r;
        Vector256<double> sp = Vector256.Create(S11) + (r2 * Vector256.Create(S13));
        sp = Vector256.Create(S9) + (r2 * sp);
        sp = Vector256.Create(S7) + (r2 * sp);
        sp = Vector256.Create(S5) + (r2 * sp);
        sp = Vector256.Create(S3) + (r2 * sp);
        Vector256<double> sin = r * (Vector256.Create(1.0) + (r2 * sp));
        Vector256<double> cp = Vector256.Create(C12) + (r2 * Vector256.Create(C14));
        cp = Vector256.Create(C10) + (r2 * cp);
        cp = Vector256.Create(C8) + (r2 * cp);
        cp = Vector256.Create(C6) + (r2 * cp);
        cp = Vector256.Create(C4) + (r2 * cp);
        cp = Vector256.Create(C2) + (r2 * cp);
        Vector256<double> cos = Vector256.Create(1.0) + (r2 * cp);
        Vector256<long> one = Vector256.Create(1L), two = Vector256.Create(2L);
        Vector256<double> value = Vector256.ConditionalSelect(Vector256.Equals(quadrant & one, one).AsDouble(), cos, sin);
        return (value.AsInt64() ^ ((quadrant & two) << 62)).AsDouble();
    }

    /// <summary><see cref="Quadrant(float, long)"/> lane by lane, in eight doubles (the same operations as in four).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector512<double> Quadrant(Vector512<double> xd, Vector512<long> shift)
    {
        Vector512<double> roundShift = Vector512.Create(RoundShift);
        Vector512<double> shifted = (xd * Vector512.Create(TwoOverPi)) + roundShift;
        Vector512<double> k = shifted - roundShift;
        Vector512<long> quadrant = shifted.AsInt64() + shift;
        Vector512<double> r = (xd - (k * Vector512.Create(P1))) - (k * Vector512.Create(P2));
        Vector512<double> r2 = r * r;
        Vector512<double> sp = Vector512.Create(S11) + (r2 * Vector512.Create(S13));
        sp = Vector512.Create(S9) + (r2 * sp);
        sp = Vector512.Create(S7) + (r2 * sp);
        sp = Vector512.Create(S5) + (r2 * sp);
        sp = Vector512.Create(S3) + (r2 * sp);
        Vector512<double> sin = r * (Vector512.Create(1.0) + (r2 * sp));
        Vector512<double> cp = Vector512.Create(C12) + (r2 * Vector512.Create(C14));
        cp = Vector512.Create(C10) + (r2 * cp);
        cp = Vector512.Create(C8) + (r2 * cp);
        cp = Vector512.Create(C6) + (r2 * cp);
        cp = Vector512.Create(C4) + (r2 * cp);
        cp = Vector512.Create(C2) + (r2 * cp);
        Vector512<double> cos = Vector512.Create(1.0) + (r2 * cp);
        Vector512<long> one = Vector512.Create(1L), two = Vector512.Create(2L);
        Vector512<double> value = Vector512.ConditionalSelect(Vector512.Equals(quadrant & one, one).AsDouble(), cos, sin);
        return (value.AsInt64() ^ ((quadrant & two) << 62)).AsDouble();
    }
}
