using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// The rise of a slide's start turn (docs/model.md, "Decision (the rise of a slide's start turn)"): a slide keeps the
/// body's lowest point on its surface, so the turn onto the slide line where a segment starts moves the centre along the
/// normal by the change of the body's extent there; it may not raise the centre against gravity, which nothing pays for.
/// </summary>
public class SlideStartRiseTests
{
    private static readonly Vector3 Gravity = new(0f, -9.81f, 0f);

    [Test]
    public void RigidDiscStartingToSlideOnAHullFace_KeepsItsCentreFromRising()
    {
        // Soak world 4jGT7qR9QMx1 cut down to its failing body and the hull it bounces on (planar, taken 0.55 s into the
        // world, brought to the origin): a rigid disc-like cylinder (r = 0.2889 m, half length 0.0539 m, restitution 0.5)
        // bounces off the hull's face n1 = (0.538, 0.843) at 0.045 s, flies over the ridge and meets the next face,
        // n2 = (0.6156, 0.7880), at 0.1788 s at 4.3 mm/s along n2 and 0.708 m/s along it: a grazing touch, a slide at once.
        // Its axis then stood 107.42 degrees from +x, 55.42 degrees from n2. The slide's start turn onto its line (the
        // tangent, 90 degrees from n2) with its lowest point kept on the face carried the centre from the disc's extent
        // along n2 at 55.42 degrees to its radius, 1.6 cm up against gravity: 0.157 J/kg above its flight.
        var world = new CartoonWorld(new WorldDef { Gravity = Gravity, Deformation = DeformationMode.Planar });
        ColliderId hull = world.AddCollider(ColliderDef.ConvexHull(new[]
        {
            new Vector3(0.6996165f, 0f, 0f), new Vector3(-0.6996165f, 0f, 0f), new Vector3(0f, 0.54657537f, 0f), new Vector3(0f, -0.54657537f, 0f),
            new Vector3(0f, 0f, 1f), new Vector3(0f, 0f, -1f), new Vector3(0.34980825f, 0.27328768f, 0.5f),
        }, Vector3.Zero, Quaternion.Identity));
        const float Radius = 0.2888889f, HalfLength = 0.05387032f;
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(Radius, HalfLength),
            Position = new Vector3(0.060841847f, 0.67333984f, 0f),
            Velocity = new Vector3(-1.1210951f, -1.3151325f, 0f),
            Style = new CartoonStyle(0.5f, 1f, 1f, 0f, 1f, 0.5f),
        });

        var n2 = new Vector3(0.61564404f, 0.78802437f, 0f);
        var onFace = new Vector3(0.6996165f, 0f, 0f);
        double slideStart = double.NaN, flight = double.NaN, highestSlide = double.NegativeInfinity;
        float firstHeight = float.NaN;
        for (int k = 0; k < 60; k++)
        {
            BodyMode before = world.GetMode(body);
            double energyBefore = Energy(world, body);
            world.Step(1f / 240f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.SlideStarted && e.Collider == hull && double.IsNaN(slideStart))
                {
                    slideStart = e.Time;
                    // The flight's energy at the step before the slide (a free flight keeps it).
                    flight = before == BodyMode.FreeSpace ? energyBefore : double.NaN;
                }
            }

            if (world.GetMode(body) == BodyMode.Slide)
            {
                firstHeight = float.IsNaN(firstHeight) ? Vector3.Dot(world.GetMotion(body).Center - onFace, n2) : firstHeight;
                highestSlide = Math.Max(highestSlide, Energy(world, body));
            }
        }

        // By hand: the disc's extent along n2 with its axis at 55.42 degrees from it is h cos + r sin =
        // 0.05387 * 0.56758 + 0.28889 * 0.82332 = 0.26842 m; turned onto the face's line it is r = 0.28889 m, 0.02047 m
        // more along n2, 0.02047 * 0.78802 = 0.01613 m against gravity (0.158 J/kg). The whole turn raises the centre
        // (the extent grows to its most, sqrt(h^2 + r^2) = 0.29387 m at 79.4 degrees, and ends above where it starts), so
        // none of it is kept: the slide starts from the pose it met the face with.
        const double HeldExtent = 0.26842;
        Assert.That(slideStart, Is.EqualTo(0.1788454).Within(1e-5), "the grazing touch of the soak world (s)");
        Assert.Multiple(() =>
        {
            // Before: 0.28889 m (the radius: the disc stood on its rim across the face).
            Assert.That(firstHeight, Is.EqualTo(HeldExtent).Within(1e-4), "the centre's height above the face as the slide starts (m)");
            Assert.That(flight, Is.Not.NaN, "free flight up to the slide");
            // Before: 0.157 J/kg above the flight's energy.
            Assert.That(highestSlide, Is.LessThanOrEqualTo(flight + 1e-4), "the slide's highest energy (J/kg)");
        });
    }

    /// <summary>Energy per unit mass (J/kg): kinetic plus the height against gravity.</summary>
    private static double Energy(CartoonWorld world, BodyId body)
    {
        BodyMotion m = world.GetMotion(body);
        return 0.5 * m.Velocity.LengthSquared() - Vector3.Dot(Gravity, m.Center);
    }
}
