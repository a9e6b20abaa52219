using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Steady soak world <c>dI4Cljw7NBH2</c>: a slide's centre rises as its stretch eases (the body grows taller across its
/// motion and its lowest point is kept on the support), and the contact search's closing test left that rise out of the
/// centre's velocity while it counted the shape's growth below the centre: a point that stays on the floor read as
/// sinking at the rate the centre rises. A stretched cylinder leaving a floor hull's foot at 1.53 m/s, its trailing
/// corner on the hull's 9 degree slope at no distance, so read as closing on it at the slide's first instant, was taken
/// into a crease with the hull and came to rest at once at 60 Hz, where at 30 Hz the touch rounded to 0.2 um apart and
/// it slid 0.127 m on. Where the path leaves the surface, the closing test now takes the centre's move with the shape too.
/// </summary>
public class EasingSlideLeaveTests
{
    // The tilted plane meets the floor at x = foot and rises 1 degree to the left of it (under the floor to the right).
    private static readonly float Tilt = 1f * MathF.PI / 180f;

    // Friction 0.5 slows the slide by 0.5 g = 4.905 m/s² along a straight line: from 1.5 m/s it stops after
    // 1.5 / 4.905 = 0.305810 s and 1.5² / (2 · 4.905) = 0.229358 m.
    private const double Speed = 1.5;
    private const double Deceleration = 0.5 * 9.81;

    [TestCase(30)]
    [TestCase(60)]
    public void Slide_RunsOnToItsStop_WhenItsEasingStretchLeavesASlopeItTouches(int rate)
    {
        // A ball (r 0.333 m) with the soak body's stretch style (s_max 2.873, k_str 0.468): at 1.5 m/s stretched
        // s = (0.702 · 2.873 + 1) / 1.702 = 1.77250 along x (planar: semi-axes a = 0.59025 m, b = 0.18787 m). Created
        // 1 um over the floor moving along +x, it grazes the floor at once and slides. Its point lowest along the tilted
        // plane's normal n = (sin 1°, cos 1°) lies at -(a² n_x, b² n_y) / |(a n_x, b n_y)| = (-0.03230, -0.18753) from
        // its centre, placed 4 um from the plane (within the contact skin). Slowing, the ball eases at ds/dt = -1.484 /s:
        // its centre rises at 0.157 m/s and that point, which stays on the floor to first order, leaves the plane at
        // about 1.5 m/s · sin 1° = +0.026 m/s along n (with the path's velocity alone, 0.026 - 0.157 = -0.13 m/s: closing,
        // and a crease rest at once).
        Vector3 n = new(MathF.Sin(Tilt), MathF.Cos(Tilt), 0f);
        var style = new CartoonStyle(0.2755f, 2.873257f, 0.48282546f, 0.4680851f, 13f, 0.3f).WithFriction(0.5f);
        double s = CartoonSim.Model.Stretch.FreeSpace((float)Speed, style);
        double a = 0.333 * s, b = 0.333 / s;
        double norm = Math.Sqrt((a * a * n.X * n.X) + (b * b * n.Y * n.Y));
        double lowX = -a * a * n.X / norm, lowY = -b * b * n.Y / norm;
        const double cx = 0.5;
        double cy = b + 1e-6;
        // The plane's foot where that point is 4 um from it: (cx + lowX - foot) sin + (cy + lowY) cos = 4e-6.
        double foot = cx + lowX + (((cy + lowY) * n.Y) - 4e-6) / n.X;
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        world.AddCollider(ColliderDef.HalfSpace(n, new Vector3((float)foot, 0f, 0f)));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Sphere(0.333f),
            Style = style,
            Position = new Vector3((float)cx, (float)cy, 0f),
            Velocity = new Vector3((float)Speed, 0f, 0f),
        });

        double restAt = double.NaN, slideAt = double.NaN;
        double slideX = double.NaN;
        int slides = 0;
        for (int k = 0; k < rate / 2; k++)
        {
            world.Step(1f / rate);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Body != body)
                {
                    continue;
                }

                if (e.Kind == CartoonEventKind.SlideStarted)
                {
                    slides++;
                    slideAt = e.Time;
                    slideX = world.GetPose(body, e.Time).Center.X;
                }

                if (e.Kind == CartoonEventKind.CameToRest && double.IsNaN(restAt))
                {
                    restAt = e.Time;
                }
            }
        }

        Vector3 center = world.GetPose(body).Center;
        TestContext.Out.WriteLine($"{rate} Hz: foot {foot:R}, {slides} slide(s) from {slideAt:R} s at x {slideX:R}, at rest from {restAt:R} s, centre x {center.X:R}");
        Assert.That(slides, Is.EqualTo(1), "slides started");
        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Rest), "mode at 0.5 s");
        Assert.That(restAt - slideAt, Is.EqualTo(Speed / Deceleration).Within(1e-6), "slid for (s): until friction stops it");
        Assert.That(center.X - slideX, Is.EqualTo(Speed * Speed / (2.0 * Deceleration)).Within(1e-5), "slid (m)");
    }
}
