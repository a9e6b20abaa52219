using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A contact that slides on pays the rise of its collision out of its slide speed (the energy rule). Slower, the
/// collision ends less stretched along the plane, so wider across it: rebuilt for the cut speed, it can stand the body
/// higher than the rise the speed was cut for, and that difference must be paid too. Soak world
/// <c>c46bbDlZKVM2</c>: a rigid diamond hull meeting a diamond hull's vertex at 0.96 m/s was planned a 2.05 cm rise and
/// left at 0.73 m/s; the collision as played rose 3.07 cm, and the body fell off the vertex 1 cm of height above its energy.
/// </summary>
public class CutSlideRiseTests
{
    private const float G = 9.81f;

    /// <summary>Energy per unit mass as a height (m): the centre's height plus v^2 / 2g.</summary>
    private static double EnergyHeight(CartoonWorld world, BodyId body)
    {
        BodyMotion m = world.GetMotion(body);
        return world.ExactCenter(body).Y + m.Velocity.LengthSquared() / (2.0 * G);
    }

    [Test]
    public void RigidDiamond_LeavesItsCutSlideWithoutGainingEnergy_WhenTheCollisionRebuiltForTheCutSpeedRisesFurther()
    {
        // The soak world at the origin, its one collider that matters: a diamond hull (2.42 x 2.78 m) turned 45.2 degrees
        // about z. The rigid diamond body (0.41 x 0.50 m, s_max 2.28, restitution 0, rest speed 0, frictionless) created
        // at its centre is pushed out onto its top, slides down its upper right face (3.7 degrees from level) and off its
        // right vertex at 0.92 m/s (t = 2.193 s); turning onto its velocity as it falls, it meets that vertex again at
        // t = 2.217 s, leaving it at 1.4 cm/s along the contact normal (0.318, 0.948): too slow for a visible bounce, so
        // its skim off the vertex, cut for a 2.05 cm rise, goes on as a slide at 0.725 m/s (rise 3.07 cm as rebuilt);
        // it has left the vertex when the 0.54 s collision ends, and falls. Paid at the end: 0.571 m/s.
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -G, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.ConvexHull(new[]
        {
            new Vector3(1.2121212f, 0f, 0f), new Vector3(-1.2121212f, 0f, 0f), new Vector3(0f, 1.3899453f, 0f), new Vector3(0f, -1.3899453f, 0f),
            new Vector3(0f, 0f, 1f), new Vector3(0f, 0f, -1f), new Vector3(0.6060606f, 0.69497263f, 0.5f),
        }, Vector3.Zero, new Quaternion(0f, 0f, 0.38409853f, 0.9232921f)));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.ConvexHull(new[]
            {
                new Vector3(0f, 0.24903089f, 0f), new Vector3(0f, 0f, 0.18990847f), new Vector3(0.20634921f, 0f, 0f),
                new Vector3(0f, -0.24903089f, 0f), new Vector3(0f, 0f, -0.18990847f), new Vector3(-0.20634921f, 0f, 0f),
            }),
            Position = Vector3.Zero,
            Style = new CartoonStyle(0f, 2.278792f, 1f, 0.0353f, 15.365853f, 0f).WithFriction(0f),
        });

        // The energy height in free flight just before the vertex's collision, and the highest after it outside a collision.
        double before = double.NaN;
        double highest = double.NegativeInfinity;
        bool collided = false;
        for (int k = 0; k < 105; k++)
        {
            world.Step(1f / 30f);
            BodyMode mode = world.GetMode(body);
            if (world.Time < 1.0)
            {
                continue;
            }

            if (!collided && mode == BodyMode.FreeSpace)
            {
                before = EnergyHeight(world, body);
            }

            collided |= mode == BodyMode.Collision;
            if (collided && mode != BodyMode.Collision)
            {
                highest = Math.Max(highest, EnergyHeight(world, body));
            }
        }

        TestContext.Out.WriteLine($"energy height {before:F5} m before the vertex's collision, highest after it {highest:F5} m");
        Assert.That(collided && !double.IsNaN(before), "it leaves the face in free flight and meets the vertex again");
        // Before: 1.02 cm above (0.1 J/kg, the soak world's report). After: the rise paid whole, less the 1.4 cm/s along the
        // normal the settling drops (1e-5 m).
        Assert.That(highest, Is.LessThanOrEqualTo(before + 1e-4));
        Assert.That(highest, Is.GreaterThanOrEqualTo(before - 1e-4));
    }
}
