using System.Numerics;
using CartoonSim.Model;
using CartoonSim.Shapes;
using CartoonSim.World;
using NUnit.Framework;

namespace CartoonSim.Tests.FreeFlight;

/// <summary>The free motion bound under a gravity whose square underflows in float (|g|² of 2.5e-59 is 0 as a float).</summary>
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
}
