using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A collision keeps the touching point on the contact point while the body un-stretches, and against a ceiling that
/// carries the centre up. A body meeting a ceiling slowly is still stretched by its speed (the stretch grows linearly
/// with a small speed, the height that speed reaches with its square), so the un-stretching can lift the centre above
/// what the impact speed reaches, which the energy rule cannot pay out of a take-off speed of at most the impact speed.
/// Soak world <c>0IBaeqv_OF_1</c>: a rigid box (s_min 1, s_max 2.5) thrown up at 5 m/s met a box's underside at
/// 0.97 m/s stretched to 1.58 along the normal; its centre rose 6.6 cm where the impact reached 4.8 cm, and it fell from
/// the ceiling at the bounce floor 0.173 J/kg above its energy.
/// </summary>
public class CeilingRiseTests
{
    private const float G = 9.81f;

    /// <summary>Energy per unit mass as a height (m): the centre's height plus v^2 / 2g.</summary>
    private static double EnergyHeight(CartoonWorld world, BodyId body)
    {
        BodyMotion m = world.GetMotion(body);
        return world.ExactCenter(body).Y + m.Velocity.LengthSquared() / (2.0 * G);
    }

    [Test]
    public void RigidBox_LeavesACeilingWithTheEnergyItCameWith_WhenItsUnstretchingWouldLiftItAboveItsReach()
    {
        // A box (0.2 x 0.6 m, its short axis its principal one, held along the velocity) thrown up at 5 m/s from the
        // origin: its energy height is 25 / 2g = 1.27421 m. Its top, at the centre's height 1.27421 - v^2 / 2g plus 0.1 m
        // times its stretch (0.63 x 2.5 v + 1) / (0.63 v + 1), meets the ceiling's underside at y = 1.39 at about
        // 0.85 m/s (centre 1.2374 m, stretch 1.523, top 1.3897 m), where the speed reaches 0.0368 m. Un-stretching to
        // about 1 about the contact point lifts the centre about 0.1 x 0.523 = 0.052 m: it left about 0.016 m above its
        // energy. Held under its reach, the centre ends at the impact height plus that reach, the energy height it came
        // with, and takes off at the bounce floor (1 mm/s, 5e-8 m of height).
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -G, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.Box(new Vector3(0f, 1.44f, 0f), new Vector3(4f, 0.05f, 1f), Quaternion.Identity));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.1f, 0.3f, 0.4f)),
            Position = Vector3.Zero,
            Velocity = new Vector3(0f, 5f, 0f),
            Style = new CartoonStyle(0.135f, 2.5f, 1f, 0.63f, 15f, 0.018f),
        });

        double before = double.NaN;
        double highestInCollision = double.NegativeInfinity;
        double lowestAfter = double.PositiveInfinity, highestAfter = double.NegativeInfinity;
        bool collided = false, impact = false;
        for (int k = 0; k < 70; k++)
        {
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events)
            {
                impact |= e.Body == body && e.Kind == CartoonEventKind.Impact && e.Normal.Y < -0.999f;
            }

            BodyMode mode = world.GetMode(body);
            if (!collided && mode == BodyMode.FreeSpace && !impact)
            {
                before = EnergyHeight(world, body);
            }

            if (mode == BodyMode.Collision)
            {
                collided = true;
                highestInCollision = Math.Max(highestInCollision, world.ExactCenter(body).Y);
            }
            else if (collided && mode == BodyMode.FreeSpace && !world.IsLifted(body))
            {
                // (While its take-off lift holds it off its path the centre is off the ballistic path by design.)
                lowestAfter = Math.Min(lowestAfter, EnergyHeight(world, body));
                highestAfter = Math.Max(highestAfter, EnergyHeight(world, body));
            }
        }

        TestContext.Out.WriteLine($"energy height {before:F6} m before, {lowestAfter:F6}..{highestAfter:F6} m after; centre at most {highestInCollision:F6} m in the collision");
        Assert.That(impact && collided && highestAfter > double.NegativeInfinity, "it meets the ceiling, collides and flies on");
        Assert.That(before, Is.EqualTo(1.27421).Within(1e-4), "25 / 2g");
        // Before: 0.016 m above. The centre never passes the height its energy reaches, and it flies on with that energy.
        Assert.That(highestInCollision, Is.LessThanOrEqualTo(before + 1e-5));
        Assert.That(highestAfter, Is.LessThanOrEqualTo(before + 1e-5));
        Assert.That(lowestAfter, Is.GreaterThanOrEqualTo(before - 1e-5));
    }
}
