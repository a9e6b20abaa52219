using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.Shapes;
using CartoonSim.World;
using NUnit.Framework;

namespace CartoonSim.Tests.Model;

/// <summary>
/// A body pushed level at its apex (docs/model.md, the apex): a steep path whose start axis shows no usable window
/// turns onto the start's lean once, from the start state, so its pose is continuous where the flight starts; and the
/// bound on how fast a free shape moves about its centre (<see cref="FreeTrajectory.MaxShapeSpeed"/>), which the pair
/// contact's opening passes trust no further.
/// </summary>
public sealed class SteepApexLevelStartTests
{
    private const double H = 1e-4;
    private static readonly Vector3 Gravity = new(0f, -10f, 0f);
    private static readonly Vector3 Half = new(0.25f, 0.1f, 0.1f);

    /// <summary>A box's flight from the origin with <paramref name="velocity"/>, its axis along <paramref name="axis"/> (stretch up to 1.3, k = 2 s/m).</summary>
    private static FreeTrajectory Flight(Vector3 velocity, Vector3 axis) => new()
    {
        Velocity = velocity,
        Gravity = Gravity,
        Orientation = Alignment.BetweenAny(Vector3.UnitX, Vector3.Normalize(axis)),
        ForwardSign = 1f,
        MaxStretch = 1.3f,
        StretchRate = 2f,
        BoundingRadius = Half.Length(),
        Deformation = DeformationMode.Volume,
        Shape = ShapeDef.Box(Half),
    };

    private static Vector3 AxisAt(in FreeTrajectory f, double tau)
    {
        f.DeformationAt(tau, out Quaternion q, out _, out _);
        return Alignment.PrincipalAxis(q);
    }

    /// <summary>
    /// A full window's axis turns at MaxApexTurnRate (2 pi rad/s) at the apex: no point within the reach
    /// 0.2872 x 1.3 = 0.373 m moves faster than 2 pi x 0.373 = 2.35 m/s about the centre (the stretch changes by under
    /// 1e-6 over the 1e-4 s at 0.5 m/s). 2.4 m/s covers both.
    /// </summary>
    private const float ApexTurnBound = 2.4f;

    [Test]
    public void LevelStart_StandsUprightAtTauZero_AndLeansAsTheFullWindow_WhenPushedLevelAtTheApex()
    {
        // 0.5 m/s across, exactly 0 along gravity, the axis along the velocity (level): the window W = sqrt(a g / 2 pi) =
        // sqrt(0.5 x 10 / 2 pi) = 0.892 m/s, and a level axis shows none. At tau = 0 the lean has no length; its limit
        // from either side is the vertical line, so the pose there is upright (it used to stay level at tau = 0 and
        // stand upright an instant later). At tau = 0.01 s, u = 0.1 m/s: tan(lean) = a u / W² = 2 pi u / g = 0.06283,
        // a lean of 3.595 degrees from the vertical, sin = 0.06271.
        FreeTrajectory f = Flight(new Vector3(0.5f, 0f, 0f), Vector3.UnitX);

        Vector3 start = AxisAt(f, 0.0);
        Vector3 soon = AxisAt(f, 1e-6);
        Vector3 later = AxisAt(f, 0.01);

        Assert.That(MathF.Abs(start.Y), Is.GreaterThan(1f - 1e-6f), $"upright at tau = 0: {start}");
        // At 2 pi rad/s the lean turns 6.3e-6 rad in the first microsecond; the snap was 1.57 rad.
        Assert.That(Vector3.Cross(start, soon).Length(), Is.LessThan(1e-4f), "no jump within the first instant");
        Assert.That(MathF.Abs(later.X), Is.EqualTo(0.06271f).Within(1e-4f), $"the full window's lean at u = 0.1 m/s: {later}");
        Assert.That(MathF.Abs(later.Z), Is.LessThan(1e-6f));
    }

    [Test]
    public void ShapeRate_StaysWithinTheApexTurn_WhenALevelAxisStartsExactlyAtTheApex()
    {
        // The ball pit's case 1 (docs/reliability.md): read over 1e-4 s, the 90 degree snap upright was 649 to 1,416 m/s.
        FreeTrajectory f = Flight(new Vector3(0.5f, 0f, 0f), Vector3.UnitX);

        Assert.That(ShapeRate.Fastest(f, H), Is.LessThan(ApexTurnBound));
    }

    [Test]
    public void MaxShapeSpeed_IsTheTurnAndStretchRateBound_ByHand()
    {
        // R = |(0.25, 0.1, 0.1)| = sqrt(0.0825) = 0.287228 m; turn 16 x 2 pi = 100.531 rad/s times s_max 1.3 = 130.690;
        // stretch k (s_max - 1) |g| = 2 x 0.3 x 10 = 6 /s. R x 136.690 = 39.261 m/s. Held (a fixed axis), only the
        // stretch: 0.287228 x 6 = 1.7234 m/s.
        FreeTrajectory f = Flight(new Vector3(0.5f, 0f, 0f), Vector3.UnitX);
        FreeTrajectory held = f;
        held.FixedOrientation = true;

        Assert.That(f.MaxShapeSpeed, Is.EqualTo(39.261f).Within(2e-3f));
        Assert.That(held.MaxShapeSpeed, Is.EqualTo(1.7234f).Within(2e-4f));
    }

    [TestCase(0.5f, 0f, 1f, 0f)]
    [TestCase(0.5f, 0.3f, 1f, 0f)]
    [TestCase(2f, 0f, 0f, 1f)]
    [TestCase(3f, -1f, 1f, 1f)]
    [TestCase(0.2f, 2f, 1f, -1f)]
    public void ShapeRate_StaysWithinMaxShapeSpeed_AlongAContinuousFlight(float across, float up, float ax, float ay)
    {
        // Measured over 1e-4 s at 50 times along each flight (the start included), the shape never moves faster than the bound.
        FreeTrajectory f = Flight(new Vector3(across, up, 0f), new Vector3(ax, ay, 0.2f));
        float fastest = 0f;
        for (int k = 0; k < 50; k++)
        {
            double tau = 0.01 * k;
            FreeTrajectory from = f;
            // Re-based at tau (as an event cuts a flight): the same path from its state there.
            from.DeformationAt(tau, out Quaternion q, out float sign, out _);
            from.Velocity = f.VelocityAt(tau);
            from.Orientation = q;
            from.ForwardSign = sign;
            fastest = MathF.Max(fastest, ShapeRate.Fastest(from, H));
        }

        Assert.That(fastest, Is.LessThan(f.MaxShapeSpeed));
        Assert.That(fastest, Is.GreaterThan(0f), "the flights turn or stretch");
    }
}
