using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A slide beside a wall it is leaving is not put into a collision with that wall by its own axis's turn, where gravity
/// presses the body into the surface it slides on but not into the wall. Found tracing soak world c3nyQrv0Fsq2: a rigid
/// cylinder slid along a wall-ceiling crease into an end wall at 2.2 m/s and bounced off it at 1.0 m/s, touching the
/// side wall, where it slid at once; gravity along that wall (7.3 m/s^2, toward the ceiling) curved its slide, and its
/// axis, which follows a curving slide's velocity, swept its flat end's rim (r = 0.165 m) into the end wall at
/// 0.165 * 7.3 / 1.0 = 1.2 m/s, faster than its centre left it. The slide's search met the end wall at once, the
/// crease rule refused it (gravity does not press the end wall), and a collision began with the body moving away from
/// the wall; it took off at 1.0 m/s, met the side wall at zero speed, slid, and so on, 20 times a millisecond: its clock
/// fell behind world time for good (CatchesUp).
/// </summary>
public class WallLeaveTurnTests
{
    // Side wall x = 0 (normal +x), end wall y = 0 (normal +y), floor z = 0; gravity presses into the side wall (3 m/s^2)
    // and the floor (4 m/s^2), none along y. A rigid, frictionless disc (r 0.4 m, half length 0.1 m, axis along y,
    // restitution 1) is set in the side wall-floor crease 0.6 m from the end wall moving at 1 m/s toward it: it slides
    // along the crease (nothing acts along its line) and meets the end wall flat at t = (0.6 - 0.1 - 1e-5) / 1 = 0.49999 s
    // (the contact is taken 1e-5 m out; the collision then holds its flat end on the wall, centre at y = 0.1). Restitution
    // 1 and nothing to squash: it leaves at 1 m/s, and slides back along the crease at that speed: y = 0.1 + (t - 0.49999). Back on the side wall alone its slide curves toward the
    // floor at 4 m/s^2, and the turn of its axis onto that path sweeps its rim into the end wall at 0.4 * 4 / 1 = 1.6 m/s,
    // faster than the 1 m/s its centre leaves at. Before: collided with the end wall at once again, for ever, its clock
    // held at 0.49999 s (98-196 events a step).
    [Test]
    public void DiscBouncingOffAnEndWallAlongACrease_SlidesBackAtItsSpeed_WhenItsSlideTurnWouldSweepItsRimIntoThatWall()
    {
        var gravity = new Vector3(-3f, 0f, -4f);
        var scene = new Scene(new WorldDef { Gravity = gravity });
        ColliderId side = scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, Vector3.Zero));
        ColliderId end = scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitZ, Vector3.Zero));
        const float R = 0.4f, L = 0.1f;
        BodyId disc = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Cylinder(R, L),
            Position = new Vector3(R, 0.6f, R),
            Velocity = new Vector3(0f, -1f, 0f),
            // The cylinder's axis is its local x: turned onto y.
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f),
            Style = new CartoonStyle(1f, 1f, 1f, 0f, 4f, 0.5f).WithFriction(0f),
        });

        const double Hit = 0.49999;
        double bounced = double.NaN;
        int mostEvents = 0;
        for (int k = 0; k < 45; k++)
        {
            scene.World.Step(1f / 60f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                if (e.Body == disc && e.Kind == CartoonEventKind.TakeOff && e.Collider == end && double.IsNaN(bounced))
                {
                    bounced = e.Time;
                    Assert.That(e.Speed, Is.EqualTo(1f).Within(1e-5f), "restitution 1, rigid: it leaves at the speed it met the wall with");
                }
            }

            mostEvents = Math.Max(mostEvents, scene.World.Events.Length);
            Assert.That(scene.World.BodyClock(disc), Is.EqualTo(scene.World.Time), $"the disc's clock keeps world time (step {k})");
        }

        Assert.That(bounced, Is.EqualTo(Hit).Within(1e-6), "the bounce off the end wall");
        Assert.That(mostEvents, Is.LessThanOrEqualTo(10), "events in a step (before: 98 in the bounce's step, 196 after)");
        BodyMotion m = scene.World.GetMotion(disc);
        double t = scene.World.Time;
        TestContext.Out.WriteLine($"t = {t:F6}: {scene.World.GetMode(disc)} on {scene.World.SupportOf(disc)}, centre {m.Center}, v = {m.Velocity}");
        Assert.That(scene.World.GetMode(disc), Is.EqualTo(BodyMode.Slide));
        Assert.That(scene.World.SupportOf(disc), Is.EqualTo(side), "sliding on the side wall, along the crease with the floor");
        Assert.That(m.Velocity.Y, Is.EqualTo(1f).Within(1e-5f), "away from the end wall at its bounce speed");
        Assert.That(MathF.Abs(m.Velocity.X) + MathF.Abs(m.Velocity.Z), Is.LessThan(1e-5f), "along the crease line");
        Assert.That(m.Center.Y, Is.EqualTo(0.1 + (t - Hit)).Within(1e-5), "y = 0.1 + (t - 0.49999) = 0.35001");
        Assert.That(m.Center.X, Is.EqualTo(R).Within(1e-5f), "touching the side wall");
        Assert.That(m.Center.Z, Is.EqualTo(R).Within(1e-5f), "on the floor");
    }
}
