using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A slide that meets a second surface it is leaving is not put into the crease with it. Found tracing soak world
/// 4AS6hyyt3MK1: a hull left the left wall at 0.97 m/s onto the floor, gravity (-8.30, -11.46, -0.34) pressing it into
/// both; its floor slide curved (gravity along the floor turns its velocity back toward the wall) and its axis, which
/// follows a curving slide's velocity, swung its long side into the wall at once, so the slide met the wall while its
/// centre moved away from it at 0.67 m/s, and the crease took it, that speed dropped (0.22 J/kg at once). Here a plate
/// (0.04 x 0.5 x 0.5 m, its stretch axis the thin one) does the same: thrown along the floor into the wall, it bounces
/// off at 0.525 m/s, lands on the queued floor at once and slides away at (0.523, 0, -0.042) m/s; 2.4 ms later its turn
/// onto its curving velocity meets the wall with the centre leaving it at 0.490 m/s. Before, the crease slide kept only
/// the -0.042 m/s along the crease line and the plate rested at 1.6955 s.
/// </summary>
public class CreaseLeaveTests
{
    private static readonly Vector3 Gravity = new(-8.302323f, -11.458208f, -0.33508322f);
    private const float Friction = 0.5f;

    // The plate's wall take-off and floor slide start (one instant), then the end of that 1/60 s step (t = 1.7 s).
    // Along the floor the slide's acceleration is g_t - mu p v/|v| (p = 11.458 m/s^2 pressing into the floor), so away
    // from the wall a_x = -8.3023 - 0.5 * 11.458 * 0.9968 = -14.013 m/s^2: over the 13.1 ms to the step's end v_x goes
    // from 0.5235 to 0.340 m/s. Friction takes at most mu p |v0| dt = 0.039 J/kg of its energy (1/2 |v|^2 - g.c) there.
    [Test]
    public void SlideLeavingAWall_KeepsItsSpeedAwayFromIt_WhenItsAxisTurnSwingsItIntoTheWall()
    {
        (Scene scene, BodyId plate, ColliderId floor, ColliderId wall) = Build();
        double t0 = double.NaN;
        Vector3 p0 = default;
        float speed0 = float.NaN;
        for (int k = 0; k < 240 && double.IsNaN(t0); k++)
        {
            scene.World.Step(1f / 60f);
            double tookOff = double.NaN;
            foreach (CartoonEvent e in scene.World.Events)
            {
                if (e.Body != plate)
                {
                    continue;
                }

                if (e.Kind == CartoonEventKind.TakeOff && e.Collider == wall)
                {
                    tookOff = e.Time;
                }
                else if (e.Kind == CartoonEventKind.SlideStarted && e.Collider == floor && e.Time == tookOff && e.Speed > 0.1f)
                {
                    (t0, p0, speed0) = (e.Time, e.Point, e.Speed);
                }
            }
        }

        Assert.That(t0, Is.EqualTo(1.6869).Within(1e-3), "the wall take-off onto the floor (its time as traced)");
        double dt = scene.World.Time - t0;
        BodyMotion m = scene.World.GetMotion(plate);
        TestContext.Out.WriteLine($"take-off at {t0:F6} s, {speed0:F5} m/s, centre {p0}; at {scene.World.Time:F4} s: {scene.World.GetMode(plate)}, v = {m.Velocity}, centre {m.Center}");
        // By hand from the take-off's speed: v0x = sqrt(|v0|^2 - v0z^2) (v_z changes by 1.7 mm/s over the step: 1e-4 in v0x).
        float v0x = MathF.Sqrt(speed0 * speed0 - m.Velocity.Z * m.Velocity.Z);
        float ax = Gravity.X + Friction * Gravity.Y * v0x / speed0;
        float expected = v0x + ax * (float)dt;
        Assert.That(expected, Is.EqualTo(0.340f).Within(2e-3f), "the hand-worked figure");
        Assert.That(m.Velocity.X, Is.EqualTo(expected).Within(1e-3f), "velocity away from the wall (before: 0, in the crease)");

        float e0 = 0.5f * speed0 * speed0 - Vector3.Dot(Gravity, p0);
        float e1 = 0.5f * m.Velocity.LengthSquared() - Vector3.Dot(Gravity, m.Center);
        float friction = -Friction * Gravity.Y * speed0 * (float)dt;
        Assert.That(e0 - e1, Is.LessThanOrEqualTo(friction), "energy lost beyond friction's work (before: 0.091 J/kg against 0.039)");
        Assert.That(scene.World.GetMode(plate), Is.EqualTo(BodyMode.Slide), "still sliding on the floor");
        Assert.That(scene.World.SupportOf(plate), Is.EqualTo(floor));
    }

    // Under gravity it comes back to the wall (meeting it 41 ms after the take-off, slowly: its turn keeps it beside the
    // wall as it slides away) and, by the usual rules, settles in the crease: at rest on the floor touching the wall.
    // Since the take-off stretch relaxes where the free stretch would reach into the floor (TakeOffStretchTests), its
    // slide relaxes on from the collision's stretch and comes to rest touching the wall at 1.7284 s without meeting it
    // again; either way it never meets the wall at its slide's start.
    [Test]
    public void SlideLeavingAWall_ComesBackAndRestsInTheCrease_WhenGravityPressesItIntoBoth()
    {
        (Scene scene, BodyId plate, ColliderId floor, ColliderId wall) = Build();
        double takeOff = double.NaN, back = double.NaN;
        double deepest = scene.StepAndWatch(plate, 1f / 60f, 600, _ =>
        {
            foreach (CartoonEvent e in scene.World.Events)
            {
                if (e.Body == plate && e.Kind == CartoonEventKind.SlideStarted && e.Collider == floor && e.Speed > 0.1f && double.IsNaN(takeOff))
                {
                    takeOff = e.Time;
                }
                else if (e.Body == plate && e.Kind == CartoonEventKind.Impact && e.Collider == wall && e.Time > takeOff && double.IsNaN(back))
                {
                    back = e.Time;
                }
            }
        });

        float toWall = scene.World.SignedDistance(plate, wall, out _);
        float toFloor = scene.World.SignedDistance(plate, floor, out _);
        TestContext.Out.WriteLine($"slid away at {takeOff:F6} s, back at the wall at {back:F6} s; {scene.World.GetMode(plate)} on {scene.World.SupportOf(plate)}, {toWall:E2} m from the wall, {toFloor:E2} m from the floor; deepest {deepest:E2} m");
        Assert.That(double.IsNaN(back) || back - takeOff > 0.02, Is.True, $"meets the wall again later, if at all, not at its slide's start ({back - takeOff} s after it)");
        Assert.That(scene.World.GetMode(plate), Is.EqualTo(BodyMode.Rest));
        Assert.That(scene.World.SupportOf(plate), Is.EqualTo(floor), "on the floor, pressed hardest");
        Assert.That(toWall, Is.InRange(-1e-4f, 1e-4f), "touching the wall");
        Assert.That(toFloor, Is.InRange(-1e-4f, 1e-4f), "on the floor");
        Assert.That(deepest, Is.GreaterThanOrEqualTo(-1e-4), "never in the floor or the wall");
    }

    // Floor y = 0, wall x = 0 (normal +x), the soak world's gravity; a plate thrown from 1 m out at (-3, 0, -0.3) m/s.
    private static (Scene Scene, BodyId Plate, ColliderId Floor, ColliderId Wall) Build()
    {
        var scene = new Scene(new WorldDef { Gravity = Gravity });
        ColliderId floor = scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        ColliderId wall = scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, Vector3.Zero));
        var style = new CartoonStyle(0.5f, 1.5f, 0.7f, 0.1f, 1f, 0.5f).WithFriction(Friction);
        BodyId plate = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.02f, 0.25f, 0.25f)),
            Position = new Vector3(1f, 0.5f, 0f),
            Velocity = new Vector3(-3f, 0f, -0.3f),
            Style = style,
        });
        return (scene, plate, floor, wall);
    }
}
