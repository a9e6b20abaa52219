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
}
