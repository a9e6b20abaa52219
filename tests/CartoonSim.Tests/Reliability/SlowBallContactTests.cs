using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// An undeformed ball meets a surface with its axis on the line it comes in along, so it squashes straight. Slower than
/// the hold speed it has no such line: its axis was whatever its free flight held, and a steep flight cut in the hold
/// band round its apex (by a step) holds it otherwise than the uncut flight, so the collision's turn about the contact
/// point moved the centre by the step length (steady soak world 6NG34L9KX272: a rigid ball hopping 1.2 ms through its
/// apex on the floor, 1.5 mm apart at 30 and 240 Hz). It comes in along the normal then.
/// </summary>
public sealed class SlowBallContactTests
{
    private const float Radius = 1f;

    // Gravity a tenth of Earth's, so that the hold band round the apex (under 1 cm/s) spans 5 cm of rise, far more than
    // the time of impact's 1e-5 m touch tolerance.
    private const float G = 0.981f;

    // Thrown up at 0.2910375 m/s, 1 mm/s across (a steep path, window sqrt(0.001 G / 2 pi) = 0.0125 m/s). At 69/240 s
    // (0.2875 s, a 240 Hz step's end; the 30 Hz steps end at 0.2667 and 0.3 s) it rises at 9.0 mm/s, inside the hold
    // band, leaning atan(0.009 x 2 pi / G) = 57.6 mrad. The ceiling is met where the centre rises at 6 mm/s; the touch
    // tolerance finds it 1e-5 m before, at sqrt(0.006² + 2 G 1e-5) = 7.457 mm/s (under the hold speed), t =
    // (0.2910375 - 0.007457) / G = 0.289072 s, where the uncut flight leans 47.7 mrad and the cut one held its lean.
    private static readonly Vector3 Throw = new(-0.001f, 0.2910375f, 0f);
    private const float Rise = (0.2910375f * 0.2910375f - 0.006f * 0.006f) / (2f * G);

    private static Vector3 CentreAt(int rate, float seconds)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -G, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.HalfSpace(new Vector3(0f, -1f, 0f), new Vector3(0f, Radius + Rise, 0f)));
        BodyId ball = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Sphere(Radius),
            Position = Vector3.Zero,
            Velocity = Throw,
            Style = new CartoonStyle(0.1f, 1f, 1f, 0f, 0.25f, 1f),
        });
        int frames = (int)MathF.Round(seconds * rate);
        for (int f = 0; f < frames; f++)
        {
            world.Step(1f / rate);
        }

        return world.GetPose(ball).Center;
    }

    [TestCase(30)]
    [TestCase(240)]
    public void RigidBall_LeavesACeilingWhereItTouchedIt_WhenItMeetsItUnderTheHoldSpeed(int rate)
    {
        // Along the normal, a rigid ball turns not at all: it leaves at the bounce floor (restitution 0.1 of 7.5 mm/s is
        // under it) straight down, the 1 mm/s along the ceiling dropped, so its x stays the touch's, -0.001 x 0.289072 m.
        // Before, its axis came in on the lean its flight held and the collision turned it onto the normal about the
        // contact point at the ball's speed, carrying the centre 42 mm along x by 0.5 s at both rates, still turning.
        Vector3 centre = CentreAt(rate, 0.5f);
        TestContext.Out.WriteLine($"{rate} Hz: {centre:R}");
        Assert.That(centre.X, Is.EqualTo(-0.001f * 0.289072f).Within(1e-8f));
    }
}
