using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Steady soak world <c>fK0jADfz7s91</c> (volume, a closed 5.9 m box of six thin boxes 62 km from the origin): a box
/// body bouncing off the wall at z = -2.94 m left its collision with its axis about 50 degrees off the plane its path
/// keeps (its take-off velocity and gravity). A free step turns the axis by minimal rotation onto the velocity at the
/// step's end; once the axis lies in that plane every later turn is about the plane's normal and the steps compose to
/// the same orientation however the flight is cut, but the first turn, from off the plane, went onto whichever velocity
/// the first step ended at, and the roll about the axis followed the step length: 1.24 degrees apart between 30 and
/// 240 Hz, and the take-off lift, holding the box's lowest corner out of the wall's plane, moved the centre 5 mm apart.
/// The path's first-instant turn is now taken at the take-off itself (docs/model.md, "Decision (the take-off turn)").
/// </summary>
public class TakeOffRollTests
{
    private static readonly Vector3 Offset = new(0f, 35823.43f, -51309.645f);

    private sealed record Sample(double Time, Double3 Center, Quaternion Orientation, BodyMode Mode, bool Lifted);

    /// <summary>The soak world's body 1 alone in its box, stepped at <paramref name="rate"/> Hz to t = 5/3 s: its impacts' times and the state at every 1/30 s from 1.5 s.</summary>
    private static (List<double> Impacts, List<Sample> Samples) Run(int rate)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        const float Wall = 2.9834292f, Thin = 0.047945205f, Wide = 3.0313745f;
        for (int axis = 0; axis < 3; axis++)
        {
            foreach (float side in new[] { -1f, 1f })
            {
                Vector3 at = axis == 0 ? new(side * Wall, 0f, 0f) : axis == 1 ? new(0f, side * Wall, 0f) : new(0f, 0f, side * Wall);
                Vector3 half = axis == 0 ? new(Thin, Wide, Wide) : axis == 1 ? new(Wide, Thin, Wide) : new(Wide, Wide, Thin);
                world.AddCollider(ColliderDef.Box(Offset + at, half));
            }
        }

        BodyId box = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.097997546f, 0.35096154f, 0.34203202f)),
            Position = Offset + new Vector3(-1.3417501E-05f, 0.73722154f, 0f),
            Velocity = new Vector3(-2.3791604f, -0.32972863f, -2.2980525f),
            Orientation = new Quaternion(0.4249729f, 0f, -0.094452344f, 0.90026486f),
            Style = new CartoonStyle(0.3332671f, 1f, 0.09375f, 0f, 1f, 2f).WithFriction(1.1323545f),
        });

        var impacts = new List<double>();
        var samples = new List<Sample>();
        var offset = new Double3(Offset.X, Offset.Y, Offset.Z);
        for (int k = 1; k <= rate * 5 / 3; k++)
        {
            world.Step(1f / rate);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact)
                {
                    impacts.Add(e.Time);
                }
            }

            if (k % (rate / 30) == 0 && k >= rate * 3 / 2)
            {
                samples.Add(new Sample(k / (double)rate, world.ExactCenter(box) - offset, world.GetDeformation(box).Orientation, world.GetMode(box), world.IsLifted(box)));
            }
        }

        return (impacts, samples);
    }

    [Test]
    public void BoxLeavingAWall_RollsTheSameAtEveryStepLength_WhenItsAxisLeavesOffItsPathsPlane()
    {
        // Three impacts (floor, x wall, z wall at t = 1.47683 s), the last take-off at 1.55753 s, and free flight held
        // out of the z wall's plane by the lift from there to t = 5/3 s, at both rates. The samples at 1.6 s and 5/3 s
        // lie after the take-off: before, 1.24 degrees and 5.0 mm (1.6 s), 1.24 degrees and 4.8 mm (5/3 s) apart.
        var (impacts30, samples30) = Run(30);
        var (impacts240, samples240) = Run(240);
        Assert.That(impacts240.Count, Is.EqualTo(3), "impacts at 240 Hz");
        Assert.That(impacts30.Count, Is.EqualTo(3), "impacts at 30 Hz");
        for (int k = 0; k < 3; k++)
        {
            Assert.That(impacts30[k], Is.EqualTo(impacts240[k]).Within(1e-6), $"impact {k} time (s)");
        }

        Assert.That(impacts30[2], Is.EqualTo(1.47683).Within(1e-5), "the z wall's impact (s)");
        Assert.That(samples30.Count, Is.EqualTo(samples240.Count), "samples");
        for (int s = 0; s < samples30.Count; s++)
        {
            Sample a = samples30[s], b = samples240[s];
            if (a.Time < 1.59)
            {
                // In the collision, or the step that holds the take-off: not yet a free sample at 30 Hz.
                continue;
            }

            Assert.That(a.Mode, Is.EqualTo(BodyMode.FreeSpace), $"mode at {a.Time:0.###} s");
            Assert.That(b.Mode, Is.EqualTo(BodyMode.FreeSpace), $"mode at {a.Time:0.###} s (240 Hz)");
            Assert.That(a.Lifted && b.Lifted, Is.True, $"lifted at {a.Time:0.###} s");
            // Two unit quaternions of one orientation with the same sign (the same turns from the same start): twice the
            // length of their difference is the angle between them to first order, and a quaternion's float round-off
            // is ~1e-7.
            Quaternion d = a.Orientation - b.Orientation;
            double angle = 2.0 * Math.Sqrt((double)d.X * d.X + (double)d.Y * d.Y + (double)d.Z * d.Z + (double)d.W * d.W);
            Assert.That(angle, Is.LessThan(1e-5), $"orientations apart at {a.Time:0.###} s (rad)");
            Assert.That((a.Center - b.Center).Length(), Is.LessThan(1e-5), $"centres apart at {a.Time:0.###} s (m)");
        }
    }
}
