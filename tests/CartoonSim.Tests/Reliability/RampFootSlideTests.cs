using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A slide down a shallow floor wedge (a ramp whose top meets the floor at its foot) onto the floor: the grazing touch
/// at the foot hands the body across once, and the body is not handed back onto the ramp it left.
/// </summary>
public class RampFootSlideTests
{
    // Soak world 4HSjPGcattH1, cut down: planar, a sphere (r 0.3176 m, k_str 0.2, friction 0.5) lands on a 3 m floor
    // wedge whose top falls 1.08 degrees to the floor at x = 1.5, squashes for 1.5 s and slides off the foot at 2.3 m/s,
    // stretched 1.47 along its path. Friction slows it, so its stretch eases and it widens: across the foot, sliding on
    // the floor, its widening met the ramp it was leaving at 0.06 m/s while its centre left it at 0.043 m/s. Handed back
    // onto the ramp as a grazing touch across the line of two faces within 1.7 degrees (the rule as first written on
    // branch seed9za), it met the floor again at once, and so on at one instant: 195 events in the 1/60 s step it
    // reached the foot (ending at 1.65 s), 390 (its budget) in every step after, 0.1 ms of its own time a step.
    [Test]
    public void Slide_IsNotHandedBackOntoTheRamp_WhenItsWideningMeetsTheRampItSlidOff()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        const float slope = 0.0189f;
        Vector3[] points =
        {
            new(-1.5f, 0f, -1f), new(1.5f, 0f, -1f), new(-1.5f, 0f, 1f), new(1.5f, 0f, 1f),
            new(-1.5f, 3f * slope, -1f), new(-1.5f, 3f * slope, 1f),
        };
        world.AddCollider(ColliderDef.ConvexHull(points, Vector3.Zero, Quaternion.Identity));
        // The soak body's style: restitution 0.3, stretch to 2.5, squash to 0.25, k_str 0.2, k_sq 0.5, rest under 0.8 m/s.
        var style = new CartoonStyle(0.3f, 2.5f, 0.25f, 0.2f, 0.5f, 0.8f).WithFriction(0.5f);
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Sphere(0.3176f),
            Style = style,
            Position = new Vector3(0.5f, (1.0f * slope) + 0.3276f, 0f),
            Velocity = new Vector3(2.5f, 0f, 0f),
        });

        int most = 0;
        for (int k = 0; k < 120; k++)
        {
            world.Step(1f / 60f);
            int events = 0;
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Body == body)
                {
                    events++;
                }
            }

            most = Math.Max(most, events);
            Assert.That(world.BodyClock(body), Is.EqualTo(world.Time).Within(1e-9), $"the body keeps world time (step {k})");
            Assert.That(world.IsLagging(body), Is.False, $"not lagging (step {k})");
        }

        Vector3 center = world.GetPose(body).Center;
        TestContext.Out.WriteLine($"x = {center.X:F4} m at 2 s, {world.GetMode(body)}, at most {most} events a step");
        Assert.That(center.X, Is.GreaterThan(1.45f), "it reached the ramp's foot (x = 1.5)");
        // At the foot: the slide on the ramp ends, the impact on the floor, the slide there; then what the crease rule
        // makes of the touch on the ramp it leaves (it ends the slide, at rest: five events in all).
        Assert.That(most, Is.LessThanOrEqualTo(5), "a hand-over at the foot, not a loop");
    }
}
