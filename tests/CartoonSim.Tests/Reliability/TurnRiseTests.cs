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

    /// <summary>Energy per unit mass (J/kg): kinetic plus the height against gravity.</summary>
    private static double Energy(CartoonWorld world, BodyId body)
    {
        BodyMotion m = world.GetMotion(body);
        return 0.5 * m.Velocity.LengthSquared() - Vector3.Dot(Gravity, m.Center);
    }
}
