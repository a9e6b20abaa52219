using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Steady soak world <c>7fz1X_uEBis2</c>: a slide slower than the slide speed on a slope friction cannot hold starts
/// from still, down the fall line, but the segment kept the speed it had dropped, and with it the direction of the
/// velocity it no longer had: the acceleration across that direction made the path "curve", so the segment ended on the
/// next 1/60 s grid time, and the next one, still slower than the slide speed, started from still again, for ever. The
/// body crept down the slope 0.5 a (1/60 s)² a grid time instead of sliding. A rigid cylinder turning back down a
/// hull's slope stopped there with 1e-7 m/s of round-off at 60 Hz (and crept) and at exactly 0 m/s at 30 Hz (and slid):
/// 4.2 mm apart at t = 2 s. A slide starting from still now starts with no speed (docs/model.md, "Slide").
/// </summary>
public class SlowSlideStartTests
{
    // A slope tilted 30 degrees about z (normal (sin 30, cos 30, 0)), friction 0.56 (tan 30 = 0.577 beats it): the
    // fall line is (cos 30, -sin 30, 0) and the slide's acceleration along it g (sin 30 - 0.56 cos 30)
    // = 9.81 (0.5 - 0.484974) = 0.147406 m/s², 2.46 mm/s gained per 1/60 s, under the slide speed (1 cm/s).
    private const float Tilt = MathF.PI / 6f;
    private const double Acceleration = 9.81 * (0.5 - 0.56 * 0.86602540378);

    [TestCase(30)]
    [TestCase(60)]
    public void SlideFromStill_AcceleratesDownTheSlope_WhenItStartsWithASpeedAcrossTheFallLine(int rate)
    {
        // A rigid sphere (r 0.1 m) 1 µm above the slope, moving 5 mm/s across the fall line (along z): it meets the slope
        // at once (a collision at no normal speed, over at t = 1.0823 s) and slides on slower than the slide speed, so
        // from still. About 1 s later (t, measured) it has slid 0.5 a t² (7.37 cm for 1 s) down the fall line at a t
        // (14.7 cm/s), and nothing across it; crept, it had slid 0.4 mm (30 Hz) or 1.1 mm (60 Hz).
        Vector3 n = new(MathF.Sin(Tilt), MathF.Cos(Tilt), 0f);
        Vector3 fall = new(MathF.Cos(Tilt), -MathF.Sin(Tilt), 0f);
        var world = new CartoonWorld(new WorldDef());
        world.AddCollider(ColliderDef.HalfSpace(n, Vector3.Zero));
        BodyId ball = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Sphere(0.1f),
            Position = (0.1f + 1e-6f) * n,
            Velocity = new Vector3(0f, 0f, 0.005f),
            Style = CartoonStyle.Rigid.WithFriction(0.56f),
        });

        double slideStart = double.NaN;
        Vector3 startCenter = default;
        int slides = 0;
        for (int k = 0; k < rate * 25 / 12; k++)
        {
            world.Step(1f / rate);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.SlideStarted)
                {
                    slides++;
                    slideStart = e.Time;
                    startCenter = world.GetPose(ball, e.Time).Center;
                }
            }
        }

        double t = world.Time - slideStart;
        Vector3 moved = world.GetPose(ball).Center - startCenter;
        Vector3 velocity = world.GetMotion(ball).Velocity;
        Assert.That(slides, Is.EqualTo(1), "slides started");
        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.Slide), "mode");
        Assert.That(t, Is.EqualTo(1.0).Within(0.2), "time slid (s)");
        Assert.That(Vector3.Dot(moved, fall), Is.EqualTo(0.5 * Acceleration * t * t).Within(2e-5), "slid down the fall line (m)");
        Assert.That(Vector3.Dot(velocity, fall), Is.EqualTo(Acceleration * t).Within(2e-5), "speed down the fall line (m/s)");
        Assert.That(MathF.Abs(moved.Z), Is.LessThan(1e-6f), "moved across the fall line (m)");
        Assert.That(MathF.Abs(Vector3.Dot(moved, n)), Is.LessThan(1e-6f), "moved off the slope (m)");
    }
}
