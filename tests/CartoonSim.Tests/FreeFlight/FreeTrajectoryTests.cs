using System;
using System.Numerics;
using CartoonSim.Model;
using CartoonSim.Shapes;
using CartoonSim.Tests.Properties;
using CartoonSim.World;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.FreeFlight;

/// <summary>
/// The free motion bound under a gravity whose square underflows in float (|g|² of 2.5e-59 is 0 as a float), and the
/// kept shape-change bound giving exactly the value it replaces.
/// </summary>
public class FreeTrajectoryTests
{
    private static FreeTrajectory Still(Vector3 gravity) => new()
    {
        Velocity = Vector3.Zero,
        Gravity = gravity,
        Orientation = Quaternion.Identity,
        ForwardSign = 1f,
        MaxStretch = 2f,
        StretchRate = 0.1f,
        BoundingRadius = 0.5f,
        Deformation = DeformationMode.Volume,
        Shape = ShapeDef.Sphere(0.5f),
    };

    [Test]
    public void JumpTime_IsTheHoldSpeedOverGravity_WhenGravitySquaredUnderflowsInFloat()
    {
        // From rest, |g u| reaches the hold speed 0.01 m/s at u = 0.01 / |g|; |g| = |(3e-30, 4e-30, 0)| = 5e-30, so
        // u = 2e27 s. (It was 0 / 0 = NaN: the float square of 5e-30 is 0.)
        var g = new Vector3(3e-30f, 4e-30f, 0f);
        Assert.That(g.LengthSquared(), Is.EqualTo(0f), "the premise: |g|² underflows in float");
        Assert.That(Still(g).JumpTime, Is.EqualTo(Alignment.HoldSpeed / 5e-30).Within(1e-5).Percent);
    }

    [Test]
    public void MotionBound_IsFinite_WhenGravitySquaredUnderflowsInFloat()
    {
        // Moving at 1 m/s, the path is straight to float precision: the bound over 1/60 s is the distance covered
        // (1/60 m) and a margin; it was NaN (gravity divided by its zero float length), which stalled every search.
        FreeTrajectory t = Still(new Vector3(3e-30f, 4e-30f, 0f));
        t.Velocity = Vector3.UnitX;
        float bound = t.MaxApproach(-Vector3.UnitX, 0.0, 1.0 / 60.0);
        Assert.That(float.IsFinite(bound), Is.True);
        Assert.That(bound, Is.GreaterThanOrEqualTo(1f / 60f).And.LessThan(1.01f / 60f + 1e-6f));
    }

    [Test]
    public void KeptBound_GivesTheComputedMotionBounds_BitForBit()
    {
        Gen<(FreeTrajectory T, double Horizon, Vector3 N)> gen =
            from v in WorldGen.UnitVector
            from speed in Gen.Float[0f, 25f]
            from g in WorldGen.UnitVector
            from gravity in Gen.Float[0f, 20f]
            from q in WorldGen.Rotation
            from sMax in Gen.Float[1f, 3f]
            from rate in Gen.Float[0.01f, 1f]
            from lift in Gen.Bool
            from liftNormal in WorldGen.UnitVector
            from horizon in Gen.Double[1e-4, 0.1]
            from n in WorldGen.UnitVector
            select (new FreeTrajectory
            {
                Velocity = v * speed,
                Gravity = g * gravity,
                Orientation = q,
                ForwardSign = 1f,
                MaxStretch = sMax,
                StretchRate = rate,
                BoundingRadius = 0.5f,
                Deformation = DeformationMode.Volume,
                Shape = ShapeDef.Sphere(0.5f),
                Lift = lift,
                LiftNormal = liftNormal,
            }, horizon, n);
        PropertySeeds.Sample(gen, c =>
        {
            FreeTrajectory kept = c.T;
            kept.KeepBound(c.Horizon);
            // Over the kept horizon, and over others (the search's later steps): the same floats as the computation.
            Same(kept.MaxDisplacement(0.0, c.Horizon), c.T.MaxDisplacement(0.0, c.Horizon), "MaxDisplacement over the kept horizon");
            Same(kept.MaxApproach(c.N, 0.0, c.Horizon), c.T.MaxApproach(c.N, 0.0, c.Horizon), "MaxApproach over the kept horizon");
            Same(kept.MaxApproach(c.N, 0.0, 0.5 * c.Horizon), c.T.MaxApproach(c.N, 0.0, 0.5 * c.Horizon), "MaxApproach over half of it");
            Same(kept.MaxApproach(c.N, 0.25 * c.Horizon, c.Horizon), c.T.MaxApproach(c.N, 0.25 * c.Horizon, c.Horizon), "MaxApproach from later on");
        }, count: 300, print: c => $"v {c.T.Velocity} g {c.T.Gravity} q {c.T.Orientation} smax {c.T.MaxStretch} lift {c.T.Lift} horizon {c.Horizon:R} n {c.N}");
    }

    private static void Same(float kept, float computed, string what)
    {
        if (BitConverter.SingleToInt32Bits(kept) != BitConverter.SingleToInt32Bits(computed))
        {
            throw new Exception($"{what}: kept {kept:R}, computed {computed:R}");
        }
    }

    // Gravity 9.81 down: steep below 9.81 / 2 pi = 1.561 m/s across it; the axis may be held where the speed along
    // gravity is under 1 cm/s. A level 1 m/s start is at the apex (held at once); 5 m/s up ends a 1/60 s step at
    // 5 - 9.81/60 = 4.836 m/s (never near); 0.02 m/s down only grows; 0.005 m/s down starts inside the band; 2 m/s
    // across is not steep; 0.1 m/s up reaches the apex after 0.0102 s: not within 0.005 s, within 0.011 s.
    [TestCase(1f, 0f, 0.001, true)]
    [TestCase(1f, 5f, 1.0 / 60.0, false)]
    [TestCase(1f, -0.02f, 1.0, false)]
    [TestCase(1f, -0.005f, 1e-6, true)]
    [TestCase(2f, 0f, 0.001, false)]
    [TestCase(1f, 0.1f, 0.005, false)]
    [TestCase(1f, 0.1f, 0.011, true)]
    public void MayHoldAxis_IsTrue_WhenASteepPathComesWithinTheHoldSpeedOfItsApex(float across, float up, double horizon, bool expected)
    {
        FreeTrajectory t = Still(new Vector3(0f, -9.81f, 0f));
        t.Velocity = new Vector3(across, up, 0f);
        Assert.That(t.MayHoldAxis(horizon), Is.EqualTo(expected));
    }
}
