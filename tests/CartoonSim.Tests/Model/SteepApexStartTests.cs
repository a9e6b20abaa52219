using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.Shapes;
using CartoonSim.World;
using NUnit.Framework;

namespace CartoonSim.Tests.Model;

/// <summary>
/// A free flight that starts within round-off of the apex of a steep path, as a body the pair contact pushes level along
/// a floor does. The pair contact measures how fast the shapes' turn closes the pair by a forward difference over 1e-4 s
/// (<c>BodyPair.ApproachRate</c>), and its opening passes add what that reads to the bodies' velocities.
/// </summary>
public sealed class SteepApexStartTests
{
    private const double H = 1e-4;
    private static readonly Vector3 Gravity = new(0f, -9.81f, 0f);

    /// <summary>A box's free flight from the origin with <paramref name="velocity"/> and <paramref name="orientation"/> (the ball pit's styles: stretch up to 1.3).</summary>
    private static FreeTrajectory Flight(Vector3 velocity, Quaternion orientation, float sign) => new()
    {
        Velocity = velocity,
        Gravity = Gravity,
        Orientation = orientation,
        ForwardSign = sign,
        MaxStretch = 1.3f,
        StretchRate = 2f,
        BoundingRadius = new Vector3(0.25f, 0.1f, 0.1f).Length(),
        Deformation = DeformationMode.Volume,
        Shape = ShapeDef.Box(new Vector3(0.25f, 0.1f, 0.1f)),
    };

    /// <summary>
    /// The hand bound: the axis of a full-window steep path turns at MaxApexTurnRate (2 pi rad/s) at its apex, so no point
    /// within the reach 0.287 x 1.3 = 0.373 m moves faster than 2 pi x 0.373 = 2.35 m/s about the centre; the stretch
    /// changes by under 1e-6 over the 1e-4 s at 1.48 m/s. 2.4 m/s covers both.
    /// </summary>
    private const float TurnBound = 2.4f;

    [Test]
    public void ShapeRate_StaysWithinTheApexTurn_WhenAnUprightAxisCarriesRoundOffAtTheApex()
    {
        // The ball pit's box 1 at 2.3287 s: pushed to 1.5e-8 m/s along gravity, 1.476 m/s across (full window 1.518 m/s),
        // its axis upright but 1.2e-7 off in float. Read as a lean, that showed a window of 0.43 m/s, which turns the axis
        // at 1.476 x 9.81 / 0.43² = 78 rad/s: 16 m/s at that box's end, 23 m/s at this one's. Within round-off the axis
        // is upright: the full window.
        var velocity = new Vector3(-1.4661478f, -1.5145861e-8f, -0.17385378f);
        var q = new Quaternion(-0.52861935f, -0.5286193f, 0.46963984f, 0.4696399f);
        FreeTrajectory f = Flight(velocity, q, -1f);

        Assert.That(ShapeRate.Fastest(f, H), Is.LessThan(TurnBound));
    }
}
