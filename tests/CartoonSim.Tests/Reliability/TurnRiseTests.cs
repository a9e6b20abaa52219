using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// The rise of a collision's turn (docs/model.md, "Decision (the rise of a turn)"): gravity is off while a collision
/// turns the body about its contact point, and the turn may not carry the centre up against gravity further than the
/// impact speed reaches, |v_in|^2 / 2|g|.
/// </summary>
public class TurnRiseTests
{
    private static readonly Vector3 Gravity = new(-10.372254f, -4.1489015f, -13.747339f);

    [Test]
    public void RigidCylinderTurningOffABoxCorner_RisesNoMoreThanItsImpactSpeedReaches()
    {
        // Soak world 8N94xbjrbfu1 cut down to its failing body and the box it meets (3D, gravity (-10.37, -4.15, -13.75),
        // |g| = 17.714 m/s^2): a rigid cylinder (radius 0.393 m, half length 0.234 m, restitution 0.556) thrown at 4 m/s
        // along +z meets the box's lower corner region at t = 0.0943 s, normal (-0.228, 0.813, -0.535): no face (the level
        // rule does not act on an edge or a corner) and a plane gravity pulls the body away from (g.n = +6.35). Its
        // take-off collision (0.164 s) turned it 60 degrees about the contact point and carried its centre 0.336 m up
        // against gravity (5.96 J/kg of height) where its impact had 4.21 J/kg: the energy rule took the whole take-off
        // speed back (it left at the bounce floor) and the flight was 2.99 J/kg above the energy before the impact.
        var world = new CartoonWorld(new WorldDef { Gravity = Gravity });
        ColliderId box = world.AddCollider(ColliderDef.Box(new Vector3(0.4242424f, 0f, 0f), new Vector3(0.41290325f, 0.3913258f, 0.54857147f), new Quaternion(0.4780889f, -0.03577536f, 0f, 0.87758255f)));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.39282072f, 0.23404256f),
            Position = new Vector3(0f, 0.680744f, -1.1673844f),
            Velocity = new Vector3(0f, 0f, 4f),
            Orientation = new Quaternion(0f, 0f, 0.2973007f, 0.9547839f),
            Style = new CartoonStyle(0.55567324f, 1f, 1f, 0f, 6f, 0.8005161f).WithFriction(0f),
        });

        double g = Gravity.Length();
        double before = Energy(world, body);
        double impact = double.NaN, takeOff = double.NaN;
        Vector3 centreIn = default, centreOut = default;
        double maxFree = double.NegativeInfinity;
        for (int k = 0; k < 36; k++)
        {
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Collider == box && e.Kind == CartoonEventKind.Impact && double.IsNaN(impact))
                {
                    impact = e.Time;
                    centreIn = world.GetPose(body, e.Time).Center;
                }
                else if (e.Collider == box && e.Kind == CartoonEventKind.TakeOff && double.IsNaN(takeOff))
                {
                    takeOff = e.Time;
                    // A take-off's point is the body's centre.
                    centreOut = e.Point;
                }
            }

            if (!double.IsNaN(takeOff) && world.GetMode(body) == BodyMode.FreeSpace && !world.IsLifted(body))
            {
                maxFree = Math.Max(maxFree, Energy(world, body));
            }
        }

        // By hand: free flight to the impact at t = 0.0942593 s, v_in = v0 + g t = (-0.97768, -0.39107, 2.70419) m/s,
        // |v_in|^2 = 8.42142 (4.2107 J/kg), so the impact speed reaches |v_in|^2 / 2|g| = 8.42142 / 35.42803 = 0.237705 m.
        const double Reach = 0.237705;
        Assert.That(impact, Is.EqualTo(0.0942593).Within(1e-6), "the impact of the soak world");
        double rise = -Vector3.Dot(centreOut - centreIn, Gravity) / Gravity.Length();
        Assert.Multiple(() =>
        {
            // Before: 0.4065 m (7.20 J/kg). Now the turn is cut to the largest part (to 1/4096 of its 60 degrees, about
            // 1.2e-4 m of rise at its 0.45 m arm) that stays within the reach: 0.23761 m.
            Assert.That(rise, Is.LessThanOrEqualTo(Reach + 1e-5), "the centre's rise through the collision (m)");
            Assert.That(rise, Is.GreaterThan(Reach - 5e-4), "the turn kept up to the reach (m)");
            // Before: -2.2348 J/kg in free flight, 2.99 J/kg above the energy it was thrown with (-5.2241 J/kg).
            Assert.That(maxFree, Is.Not.EqualTo(double.NegativeInfinity), "free flight after the take-off");
            Assert.That(maxFree, Is.LessThanOrEqualTo(before + 1e-3), "free-flight energy after the bounce (J/kg)");
        });
    }

    [Test]
    public void RigidDiamondSettlingIntoASlide_RisesNoMoreThanItsImpactSpeedReaches_WhenTheWholeTurnWouldStandItOnItsTip()
    {
        // Soak world aFNsoiaibZa2 cut down to its mechanism (planar, gravity (0, -9.81)): a rigid diamond hull (half widths
        // 0.16 m along its axis, 0.4 m across it) falling still from 1 cm above a 35 degree slope with its long side level
        // meets it with its lower corner at 0.36 m/s along the normal: under the rest speed, it settles, and friction 0.5
        // cannot hold it on the slope (tan 35 = 0.70), so it slides from still. The collision turns the axis onto the
        // normal, then onto the downhill line: the diamond stands on its tip. The level rule keeps the centre's height
        // along the slope, but the centre still rises along the normal as the body's extent along it grows, from
        // 0.4 sin 35 = 0.22943 m to 0.4 m: 0.17057 cos 35 = 0.13972 m up, where its impact speed reaches 1 cm.
        var gravity = new Vector3(0f, -9.81f, 0f);
        var world = new CartoonWorld(new WorldDef { Gravity = gravity, Deformation = DeformationMode.Planar });
        float slope = 35f * MathF.PI / 180f;
        var n = new Vector3(-MathF.Sin(slope), MathF.Cos(slope), 0f);
        ColliderId ground = world.AddCollider(ColliderDef.HalfSpace(n, Vector3.Zero));
        // The right corner (0.4, 0) lies 1 cm above the slope's height there, 0.4 tan 35.
        float y0 = (0.4f * MathF.Tan(slope)) + 0.01f;
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.ConvexHull(new[]
            {
                new Vector3(0.16f, 0f, 0f), new Vector3(-0.16f, 0f, 0f), new Vector3(0f, 0.4f, 0f), new Vector3(0f, -0.4f, 0f),
                new Vector3(0f, 0f, 0.3f), new Vector3(0f, 0f, -0.3f),
            }),
            Position = new Vector3(0f, y0, 0f),
            // Its axis (the 0.16 m half width) down, along the fall: the long side level.
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, -MathF.PI / 2f),
            Style = new CartoonStyle(0.5f, 1f, 1f, 0f, 1f, 0.5f),
        });

        double before = Energy(world, body, gravity);
        double impact = double.NaN, slideStart = double.NaN;
        Vector3 centreIn = default, centreOut = default;
        float angleOut = float.NaN;
        double maxSlide = double.NegativeInfinity;
        for (int k = 0; k < 960; k++)
        {
            world.Step(1f / 240f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Collider == ground && e.Kind == CartoonEventKind.Impact && double.IsNaN(impact))
                {
                    impact = e.Time;
                    centreIn = world.GetPose(body, e.Time).Center;
                }
                else if (e.Collider == ground && e.Kind == CartoonEventKind.SlideStarted && double.IsNaN(slideStart))
                {
                    slideStart = e.Time;
                    // A slide's start point is the body's centre.
                    centreOut = e.Point;
                    Quaternion q = world.GetPose(body, e.Time).Orientation;
                    angleOut = 2f * MathF.Atan2(q.Z, q.W) * 180f / MathF.PI;
                }
            }

            if (world.GetMode(body) == BodyMode.Slide)
            {
                maxSlide = Math.Max(maxSlide, Energy(world, body, gravity));
            }
        }

        // By hand: it falls from still, so its impact speed reaches back the height it fell, g t^2 / 2 = 9.9878 mm at
        // t = 0.045125 s (the corner met 12 um above the plane, in its contact skin). The turn is cut to the largest part
        // (to 1/4096 of its 125 degrees) that stays within it: the extent along n may grow to 0.22943 + 0.0099878 / cos 35
        // = 0.24162 m, which the long half width reaches 37.16 degrees past the slope's line, 72.16 degrees from where it
        // met the slope (0.4 sin(phi - 35) = 0.24162); a 1/4096 step is 0.0305 degrees, 1.4e-4 m of rise.
        double reach = 0.5 * 9.81 * impact * impact;
        Assert.That(impact, Is.EqualTo(0.045125).Within(1e-5), "the impact (s)");
        Assert.That(slideStart, Is.Not.NaN, "the collision ends in a slide");
        double rise = centreOut.Y - centreIn.Y;
        Assert.Multiple(() =>
        {
            // Before: 0.13972 m (the whole turn, as worked out above), and the slide started 9.81 (0.13972 - 0.00999) =
            // 1.27 J/kg above the energy it fell with.
            Assert.That(rise, Is.LessThanOrEqualTo(reach + 1e-5), "the centre's rise through the collision (m)");
            Assert.That(rise, Is.GreaterThan(reach - 1.5e-4), "the turn kept up to the reach (m)");
            // Before: 35 degrees (-90 + 125: the whole turn, the long half width along the normal).
            Assert.That(angleOut, Is.EqualTo(-90f + 72.16f).Within(0.04f), "the axis as the slide starts (degrees from +x)");
            Assert.That(maxSlide, Is.LessThanOrEqualTo(before + 1e-4), "the slide's highest energy (J/kg)");
        });
    }

    /// <summary>Energy per unit mass (J/kg): kinetic plus the height against gravity.</summary>
    private static double Energy(CartoonWorld world, BodyId body)
    {
        BodyMotion m = world.GetMotion(body);
        return 0.5 * m.Velocity.LengthSquared() - Vector3.Dot(Gravity, m.Center);
    }

    /// <summary>Energy per unit mass (J/kg) under <paramref name="gravity"/>.</summary>
    private static double Energy(CartoonWorld world, BodyId body, Vector3 gravity)
    {
        BodyMotion m = world.GetMotion(body);
        return 0.5 * m.Velocity.LengthSquared() - Vector3.Dot(gravity, m.Center);
    }
}
