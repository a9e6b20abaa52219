using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Model;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Issue 9 (CI seed <c>0000c3-Xy1bA</c>): a collision that never squashes the body below its rest shape (s_min = 1) and
/// leaves it almost still has a stretch half of almost no time (none at all, or microseconds for a take-off of a few
/// cm/s), and its whole stretch turn ran in it: a cylinder settling on a floor in a corner stood up onto the downhill line
/// in one float step at the end of its 1.4 s collision, its centre carried 0.33 m into a wall the pending-contact search
/// never found. Each half's turn is now bounded like the whole collision's: never faster than the body moves.
/// </summary>
public class UnsquashableTurnTests
{
    [Test]
    public void UnsquashableBody_TurnsAtItsOwnSpeed_WhenItsStretchHalfHasAlmostNoTime()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        // The seed's style: no restitution, s_max 1.875, no squash (s_min 1), k_str 0.35, k_sq 15, resting below 1 m/s.
        var style = new CartoonStyle(0f, 1.875f, 1f, 0.35f, 15f, 1f);
        BodyId ball = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Sphere(0.2f),
            Position = new Vector3(0f, 0.3f, 0f),
            Velocity = new Vector3(0.02f, -2f, 0f),
            Style = style,
        });

        double impact = double.NaN, end = double.NaN;
        var samples = new List<(double Time, double Angle)>();
        for (int k = 0; k < 240 && double.IsNaN(end); k++)
        {
            world.Step(1f / 240f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Body == ball && e.Kind == CartoonEventKind.Impact)
                {
                    impact = e.Time;
                }
                else if (e.Body == ball && e.Kind == CartoonEventKind.SlideStarted && !double.IsNaN(impact))
                {
                    end = e.Time;
                }
            }

            if (world.GetMode(ball) == BodyMode.Collision)
            {
                // The axis' angle off the normal line (the floor's normal is +y).
                Vector3 axis = Alignment.PrincipalAxis(world.GetPose(ball).Orientation);
                samples.Add((world.Time, Math.Acos(Math.Min(1.0, Math.Abs(axis.Y))) * 180.0 / Math.PI));
            }
        }

        Assert.That(end, Is.Not.NaN, "the ball lands and slides on within 1 s");
        // It lands at about (0.02, -2.1) m/s stretched to s_in = (0.35 * 2.1 * 1.875 + 1) / (0.35 * 2.1 + 1) = 1.37 along
        // its velocity, and slides on at 0.02 m/s: its axis turns atan(0.02 / 2.1) = 0.55 degrees onto the normal, then 90
        // degrees onto the slide (the stretch of 0.02 m/s is 1.006: a stretch half of 0.9 ms in the paper's timing).
        // Turning about the contact point no faster than it moves, its centre (0.2 s_in = 0.274 m from it) needs
        // 0.274 m * (pi / 2 + 0.0096) / 2.1 m/s = 0.206 s for the whole turn: the collision lasts that long.
        double duration = end - impact;
        Assert.That(duration, Is.EqualTo(0.274 * (Math.PI / 2 + 0.0096) / 2.1).Within(0.005));
        // The turn runs at one rate over the whole collision, so the axis lies abs(90.55 tau / T - 0.55) degrees off the
        // normal (before, the 90 degrees were left to the stretch half, 23 ms at the end: the axis lay on the normal
        // until then, and the centre swung 0.2 m sideways at 10 m/s).
        Assert.That(samples.Count, Is.GreaterThan(40));
        foreach ((double time, double angle) in samples)
        {
            double tau = time - impact;
            double expected = Math.Abs(90.55 * tau / duration - 0.55);
            Assert.That(angle, Is.EqualTo(expected).Within(0.3), $"axis off the normal at {tau:F4} s into the collision");
        }
    }
}
