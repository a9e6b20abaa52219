using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A contact that settles (its normal approach under the rest speed) keeps no take-off speed for the energy rule to
/// take its rise out of: the collision's turn about the contact point must not lift the centre higher than the body's
/// energy at impact reaches. Soak worlds <c>aYqJdpTOov02</c> (a rigid hull settling on a face 73 degrees from level turned
/// 163 degrees onto the slide line and slid off from still, 5.7 cm of height above its energy) and <c>adN2MTVUaKe1</c>
/// (a disc whose 3.7 cm/s slide the energy rule took back was stood on its rim along the slide line of a 17 degree slope,
/// then rested there, 7.3 mm above its energy). Soak world <c>fBR_BOhOzUp1</c>: a never-rest cylinder bouncing with
/// its axis held 15 degrees into a hull's face, whose bounce the rise of its turn took back, rested standing on its end,
/// 3 cm above its energy.
/// </summary>
public class SettleEnergyTests
{
    private const float G = 9.81f;

    /// <summary>Energy per unit mass as a height (m): the centre's height plus v^2 / 2g.</summary>
    private static double EnergyHeight(CartoonWorld world, BodyId body)
    {
        BodyMotion m = world.GetMotion(body);
        return m.Center.Y + m.Velocity.LengthSquared() / (2.0 * G);
    }

    /// <summary>Steps until <paramref name="seconds"/> and returns the highest energy height seen after a step outside a collision, and the modes it went through.</summary>
    private static double HighestAfterImpact(CartoonWorld world, BodyId body, float seconds, out BodyMode settled)
    {
        double highest = double.NegativeInfinity;
        bool collided = false;
        settled = BodyMode.FreeSpace;
        for (int k = 0; k < (int)(seconds * 144f); k++)
        {
            world.Step(1f / 144f);
            BodyMode mode = world.GetMode(body);
            collided |= mode == BodyMode.Collision;
            if (collided && mode != BodyMode.Collision)
            {
                settled = settled == BodyMode.FreeSpace ? mode : settled;
                highest = Math.Max(highest, EnergyHeight(world, body));
            }
        }

        return highest;
    }

    [Test]
    public void RigidHull_SlidesOffASteepFace_WithoutGainingEnergy_WhenItsTurnWouldLiftItsCentre()
    {
        // The soak world's body: a hull 0.45 m along its axis and 0.67 m across, restitution 0, s_min = 1, rest speed
        // 1.52 m/s, falling axis down onto a face 73.4 degrees from level (normal (-0.9585, 0.285)) from 3.9 cm above
        // the impact, so its normal speed (0.25 m/s) settles it; friction cannot hold it there: it slides from still.
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -G, 0f), Deformation = DeformationMode.Planar });
        Vector3 n = Vector3.Normalize(new Vector3(-0.95850253f, 0.2850842f, 0f));
        world.AddCollider(ColliderDef.HalfSpace(n, Vector3.Zero));
        ShapeDef hull = ShapeDef.ConvexHull(new[]
        {
            new Vector3(0f, -0.33333334f, 0f), new Vector3(0.22666667f, 0f, 0f), new Vector3(0f, 0f, 0.31729683f), new Vector3(0f, 0.33333334f, 0f),
            new Vector3(-0.22666667f, 0f, 0f), new Vector3(0f, 0f, -0.31729683f), new Vector3(-0.10371724f, 0.1513229f, 0.10901261f),
        });
        // Axis down (local x onto -y): its vertex (0, 0.333) in the body points at the face, 0.319 m along -n from the
        // centre; the centre starts 0.33 m from the plane, 1.1 cm clear.
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = hull,
            Position = new Vector3(-0.5f, (0.33f - 0.5f * 0.95850253f) / 0.2850842f, 0f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, -MathF.PI / 2f),
            Style = new CartoonStyle(0f, 1.0882039f, 1f, 0.7721082f, 9f, 1.5207753f),
        });

        double start = EnergyHeight(world, body);
        double highest = HighestAfterImpact(world, body, 2f, out BodyMode settled);
        TestContext.Out.WriteLine($"energy height {start:F5} m at the start, highest after the impact {highest:F5} m ({settled})");
        Assert.That(settled, Is.EqualTo(BodyMode.Slide), "too steep for friction: it slides off the face");
        // Before: 1.07 cm above (the turn onto the slide line carried the centre up the face; 5.7 cm in the soak world). After: 7.6 cm below.
        Assert.That(highest, Is.LessThanOrEqualTo(start + 1e-4));
    }

    [Test]
    public void Disc_RestsLyingOnASlope_WhenTheEnergyRuleTakesBackItsSlide()
    {
        // The soak world's body and wedge, from its state 28 ms before the impact: a disc (radius 4.7 cm, 2.5 cm thick,
        // axis along it), SoftAndHeavy (rest speed 0.8 m/s), falling onto the wedge's 17.3 degree slope, where it meets it
        // at (-0.19, -0.735) m/s, axis nearly on the normal (lying flat). Its normal speed settles it; the 3.7 cm/s left
        // along the slope is taken back whole by the rise of the centre. Before: it rested standing on its rim, 7.3 mm
        // above its energy at the start; after: lying flat, 3.6 cm below.
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -G, 0f), Deformation = DeformationMode.Planar });
        Vector3 n = Vector3.Normalize(new Vector3(0.29753834f, 0.9547099f, 0f));
        world.AddCollider(ColliderDef.ConvexHull(new[] { new Vector3(-2f, 0f, -1f), new Vector3(2f, 0f, -1f), new Vector3(-2f, 0f, 1f), new Vector3(2f, 0f, 1f), new Vector3(-2f, 1.2466127f, -1f), new Vector3(-2f, 1.2466127f, 1f) }, new Vector3(0f, -4f, 0f), Quaternion.Identity));
        var velocity = new Vector3(-0.18999204f, -0.4548079f, 0f);
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.047058824f, 0.0125f),
            Position = new Vector3(-1.8378467793774564f, -2.7677305750620302f, 0f),
            Velocity = velocity,
            Orientation = new Quaternion(0f, 0f, -0.79989845f, 0.60013545f),
            Style = CartoonStyle.SoftAndHeavy,
        });

        double start = EnergyHeight(world, body);
        double highest = HighestAfterImpact(world, body, 1f, out BodyMode settled);
        Vector3 axis = Vector3.Transform(Vector3.UnitX, world.GetPose(body).Orientation);
        TestContext.Out.WriteLine($"energy height {start:F5} m at the start, highest after the impact {highest:F5} m ({settled}), axis {axis}, mode {world.GetMode(body)}");
        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Rest));
        // Lying flat: the axis on the normal line (before: along the slope, the disc standing on its rim).
        Assert.That(MathF.Abs(Vector3.Dot(axis, n)), Is.GreaterThan(0.9999f));
        Assert.That(highest, Is.LessThanOrEqualTo(start + 1e-4));
    }

    [Test]
    public void NeverRestCylinder_RestsNoHigherThanItsEnergy_WhenItsTurnTakesBackItsBounce()
    {
        // A never-rest cylinder (radius 4 cm, half length 10 cm, restitution 0.6, frictionless) slides lying along a 3 cm
        // slab at 0.1 m/s and off its edge onto the floor; it tips as it leaves, its front end meeting the floor first
        // (axis 19 degrees into it) at 0.16 m/s. Its bounce (0.096 m/s along the normal, 0.1 m/s along the floor) is planned
        // a turn onto the leaving line about that end, which lifts the centre more than the 1 mm the bounce reaches: the
        // energy rule takes it back and the body rests. Its energy height throughout is the start's:
        // 0.07 + 0.1^2 / 2g = 0.070510 m. Before: the rest turned the axis onto the normal line and stood the body on its
        // end, centre 0.1 m up, 2.95 cm above that; now the rest's turn is cut to what the impact reaches.
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -G, 0f), Deformation = DeformationMode.Volume });
        ColliderId floor = world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        world.AddCollider(ColliderDef.Box(new Vector3(-0.5f, 0.015f, 0f), new Vector3(0.5f, 0.015f, 0.5f), Quaternion.Identity));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.04f, 0.1f),
            Position = new Vector3(-0.12f, 0.07f, 0f),
            Velocity = new Vector3(0.1f, 0f, 0f),
            Orientation = Quaternion.Identity,
            Style = new CartoonStyle(0.6f, 1.25f, 0.93f, 0f, 15.8f, 0.01f).WithNeverRest(true).WithFriction(0f),
        });

        double start = EnergyHeight(world, body);
        Assert.That(start, Is.EqualTo(0.07 + (0.01 / (2.0 * G))).Within(1e-6), "energy height at the start (m)");
        double highest = HighestAfterImpact(world, body, 3f, out BodyMode settled);
        TestContext.Out.WriteLine($"energy height {start:F6} m at the start, highest after the impact {highest:F6} m ({settled}), centre {world.GetMotion(body).Center}");
        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Rest), "the bounce taken back: it rests on the floor");
        Assert.That(world.SupportOf(body), Is.EqualTo(floor));
        Assert.That(world.SignedDistance(body, floor, out _), Is.LessThanOrEqualTo(1e-4f), "touching the floor it rests on");
        // Before: 0.1 m (standing on its end), 2.95 cm above.
        Assert.That(world.GetMotion(body).Center.Y, Is.LessThanOrEqualTo(start + 1e-4), "the rest's centre height (m)");
        Assert.That(highest, Is.LessThanOrEqualTo(start + 1e-4));
    }
}
