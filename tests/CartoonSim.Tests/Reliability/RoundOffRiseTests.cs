using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Steady soak world <c>0gv41NGyluw2</c>: a rigid, restitution-0, frictionless box lands flat on a wedge hull's top edge,
/// takes off along it and is met again by its lift at the hop's apex, 0.1 ms later, at no normal speed. Having no plane
/// to slide along off the edge, it skims off at the bounce floor (1 mm/s along the normal), and its collision's turn
/// rises the centre by round-off: +3e-8 m at 144 Hz, -4.5e-8 m at 30 Hz. Paid by the energy rule, the positive rise cut
/// the skim's speed 6e-8 under the floor and the body slid instead (no speed along the normal); with nothing to pay, it
/// took off. A normal speed within the floor's round-off (1e-3 of it) below the floor now still reaches it.
/// </summary>
public class RoundOffRiseTests
{
    private static (Vector3 Center, Vector3 Velocity) StateAt(int rate, float seconds)
    {
        // The soak world cut down to the failing body, the floor and the wedge it lands on.
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -5.5438595f, 0f)));
        Vector3[] wedge =
        [
            new(2.3099413f, 0f, -2.3099413f), new(-2.3099413f, 0f, -2.3099413f), new(-2.3099413f, 0.6929826f, -2.3099413f),
            new(-2.3099413f, 0f, 2.3099413f), new(2.3099413f, 0f, 2.3099413f), new(-2.3099413f, 0.69298244f, 2.3099413f),
        ];
        world.AddCollider(ColliderDef.ConvexHull(wedge, new Vector3(1.8786353f, -5.5438595f, 0f), Quaternion.Identity));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.17236252f, 0.020558497f, 0.4f)),
            Position = new Vector3(0f, -2.927985f, -1.4421728f),
            Velocity = new Vector3(-0.38964924f, 0f, -0.7284264f),
            Orientation = new Quaternion(2.517862E-15f, 0.0010649997f, 1.7684398E-31f, 0.9999994f),
            Style = new CartoonStyle(0f, 1f, 1f, 0f, 19f, 0f).WithFriction(0f),
        });

        int frames = (int)MathF.Round(seconds * rate);
        for (int f = 0; f < frames; f++)
        {
            world.Step(1f / rate);
        }

        BodyMotion motion = world.GetMotion(body);
        return (motion.Center, motion.Velocity);
    }

    [Test]
    public void EdgeSkim_TakesOffAtTheBounceFloor_AtEveryStepLength_WhenItsTurnRisesByRoundOff()
    {
        // At t = 0.7 s the box is in the collision of its skim off the edge (met at 0.67902 s, 0.66 s long): it leaves at
        // the bounce floor, 1 mm/s along the normal (up, to 2.3e-7 rad; at 144 Hz less the 6e-8 m/s the round-off rise
        // took), at both rates (before: 1.0 mm/s at 30 Hz, -6e-8 m/s at 144 Hz, a slide).
        foreach (int rate in new[] { 30, 144 })
        {
            Vector3 velocity = StateAt(rate, 0.7f).Velocity;
            Assert.That(velocity.Y, Is.EqualTo(1e-3f).Within(1e-6f), $"{rate} Hz: velocity {velocity}");
        }
    }

    [Test]
    public void EdgeSkim_GivesTheSameMotion_AtEveryStepLength_WhenItsTurnRisesByRoundOff()
    {
        // The same collision played at both rates: the centres agree to the pose's round-off at t = 7/6 s (before: the
        // skim and the slide turned the box differently, 0.235 m apart).
        Vector3 slow = StateAt(30, 7f / 6f).Center;
        Vector3 fast = StateAt(144, 7f / 6f).Center;
        Assert.That(Vector3.Distance(slow, fast), Is.LessThan(1e-5f), $"30 Hz {slow} vs 144 Hz {fast}");
    }
}
