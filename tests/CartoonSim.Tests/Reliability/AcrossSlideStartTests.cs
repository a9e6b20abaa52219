using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A slide's start turn from an axis lying across its line: which end of the line is nearer is round-off's choice, and
/// for a body not symmetric under the half turn between the two ends (a prism of odd sides) the two ends are two poses
/// at two heights (or, along a crease, at two distances from the crease surface). The turn goes onto the lower one,
/// whatever side round-off puts the axis on, from a speed or from still.
/// </summary>
public class AcrossSlideStartTests
{
    [Test]
    public void HeptagonalPrism_StartsItsSlideFaceDown_WhenItLandsWithItsAxisAcrossTheLine()
    {
        // Steady soak world dL96PWqOIXz1 cut down to its failing body (planar, brought to the origin): a heptagonal prism
        // (circumradius 0.1237 m, half length 0.3623 m, restitution 0.08) thrown sideways at 0.974 m/s 2.8 m above a floor
        // lands at 0.6827 s, takes off at 0.7743 s with the take-off lift holding it on the floor as its axis turns down
        // through the normal, and lands there again at 0.830071 s, its axis along the normal to round-off (cosine with the
        // line -6e-8 at 30, 60 and 144 Hz, +1.2e-7 at 240 Hz): the nearer end put a face down at the first three (centre
        // r cos(pi/7) / s above the floor, 9.62 cm) and a vertex down at 240 Hz (r / s, 10.68 cm), 1.06 cm apart.
        int[] rates = [30, 60, 144, 240];
        const float floor = -2.8010542f, radius = 0.12373257f;
        for (int k = 0; k < rates.Length; k++)
        {
            var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
            world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, floor, 0f)));
            BodyId body = world.CreateBody(new BodyDef
            {
                Shape = ShapeDef.Cylinder(radius, 0.36231884f, 7),
                // The world's round-off kept: it sets which side of the line the axis lands on.
                Position = new Vector3(0f, -1.00303435E-23f, 0f),
                Velocity = new Vector3(-0.974359f, 3.7405836E-33f, 0f),
                Orientation = new Quaternion(0f, 0f, 4.194479E-32f, 1f),
                Style = new CartoonStyle(0.08163265f, 1.5365007f, 1f, 0.43640554f, 10.25f, 0.05952381f).WithNeverRest(true).WithFriction(0.29761904f),
            });

            // To t = 5/6 s, 3.3 ms into the slide.
            int frames = rates[k] * 5 / 6;
            for (int f = 0; f < frames; f++)
            {
                world.Step(1f / rates[k]);
            }

            Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Slide), $"{rates[k]} Hz");
            // The axis lands pointing down and turns a quarter turn onto +x (against travel, forward sign -1), the end that
            // puts a face of the heptagon on the floor: the centre the apothem over the stretch up, 1.06 cm under the
            // other end's vertex-down pose.
            BodyDeformation d = world.GetDeformation(body);
            Assert.That(d.ForwardSign, Is.EqualTo(-1f), $"{rates[k]} Hz");
            Assert.That(d.PrincipalAxis.X, Is.EqualTo(1f).Within(1e-6), $"{rates[k]} Hz");
            Assert.That(world.ExactCenter(body).Y, Is.EqualTo(floor + radius * Math.Cos(Math.PI / 7) / d.Stretch).Within(2e-6), $"{rates[k]} Hz");
        }
    }

    [Test]
    public void NonagonalPrism_StartsItsCreaseSlideFaceOnTheCeiling_WhenItStartsFromStillWithItsAxisAcrossTheLine()
    {
        // Steady soak world boZUNVGgEeM2 cut down to its failing body and the six walls of its closed box (volume, 100 km
        // out): a nonagonal prism (circumradius 0.0357 m, half length 0.28 m, friction 4.9e-11) thrown at 6 m/s along -y,
        // gravity (-6.2e-10, -6.19, 5.78), meets the ceiling at 0.586 s and the -y wall at 0.796 s, squashing into the
        // corner between them, and starts to slide along the wall from still at 1.0593 s, its axis along the wall's z to
        // round-off. It meets the ceiling at once, and the slide runs along the crease, along -x (gravity's x part less
        // friction): the quarter turn onto that line was round-off's (the axis' x part, +6e-8 at 30 Hz and 0 at 60 Hz),
        // a face up under the ceiling at 30 Hz (the centre r cos(20°) below it) and a vertex up at 60 Hz (r below), the
        // centre 2.15 mm apart ever after.
        Vector3 offset = new(83208.47f, -50215.566f, 23553.12f);
        const float radius = 0.035714287f;
        int[] rates = [30, 60];
        for (int k = 0; k < rates.Length; k++)
        {
            var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(-6.1926375E-10f, -6.1863294f, 5.7757f), Deformation = DeformationMode.Volume });
            for (int axis = 0; axis < 3; axis++)
            {
                Vector3 n = axis switch { 0 => Vector3.UnitX, 1 => Vector3.UnitY, _ => Vector3.UnitZ };
                world.AddCollider(ColliderDef.HalfSpace(n, -6f * n + offset));
                world.AddCollider(ColliderDef.HalfSpace(-n, 6f * n + offset));
            }

            BodyId body = world.CreateBody(new BodyDef
            {
                Shape = ShapeDef.Cylinder(radius, 0.28f, 9),
                // The world's round-off kept: it sets which side of the line the axis lies on.
                Position = new Vector3(0f, 0f, 4.7347116f) + offset,
                Velocity = new Vector3(-6.3042E-41f, -6f, -3.6113998E-09f),
                Orientation = new Quaternion(-1.5054681E-24f, 2.3474833E-07f, -0.47942555f, 0.87758255f),
                Style = new CartoonStyle(0.01242f, 3f, 0.3240652f, 0.6326052f, 7.4615383f, 0.6610966f).WithFriction(4.938E-11f),
            });

            // To t = 7/6 s, 0.11 s into the slide.
            int frames = rates[k] * 7 / 6;
            for (int f = 0; f < frames; f++)
            {
                world.Step(1f / rates[k]);
            }

            Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Slide), $"{rates[k]} Hz");
            // Undeformed along the crease (+x, against travel), a face of the nonagon on the ceiling: the centre
            // r cos(20°) below it, 2.15 mm nearer than the other end's vertex-up pose (r below). (The walls are where
            // the float offset puts them: 23553.119140625 + 6 m.)
            BodyDeformation d = world.GetDeformation(body);
            Assert.That(d.PrincipalAxis.X, Is.EqualTo(1f).Within(1e-6), $"{rates[k]} Hz");
            Assert.That(d.ForwardSign, Is.EqualTo(-1f), $"{rates[k]} Hz");
            double ceiling = (double)offset.Z + 6.0;
            Assert.That(world.ExactCenter(body).Z, Is.EqualTo(ceiling - radius * Math.Cos(Math.PI / 9)).Within(1e-6), $"{rates[k]} Hz");
        }
    }
}
