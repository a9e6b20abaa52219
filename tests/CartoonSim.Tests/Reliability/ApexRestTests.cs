using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>9c2bc8dE2nI1</c> (3D): a frictionless cylinder lying flat on a hull's top vertex rests there under level
/// gravity; gravity then turns 23.5° off the vertex's normal. Friction cannot hold it, so the rest's own test let it go,
/// the wake met the vertex at zero speed, an edge or vertex within 45° of level settles (there is no plane to slide
/// along), and the rest was let go again at the same instant: wake, impact and rest over and over, 65 events a step,
/// lagging world time for ever. The rest's test now holds where the settling rule rests: on an edge or vertex within
/// 45° of level whatever the friction; a face is still let go of and slid down.
/// </summary>
public class ApexRestTests
{
    // The soak world's gravity after its turn: 23.5° off straight down (along the vertex's normal, +y), 0.435 of it
    // along the surface: tan 23.5° = |(-3.8547, 0.6919)| / 8.9944 = 3.9163 / 8.9944 = 0.4354.
    private static readonly Vector3 Turned = new(-3.8547258f, -8.99436f, 0.69187397f);

    [Test]
    public void FrictionlessCylinderOnAnApex_StaysAtRest_WhenGravityTurnsWithin45Degrees()
    {
        // A square pyramid, apex up at the origin.
        var hull = ColliderDef.ConvexHull(
            new[] { new Vector3(-0.5f, -0.33f, -0.5f), new Vector3(0.5f, -0.33f, -0.5f), new Vector3(-0.5f, -0.33f, 0.5f), new Vector3(0.5f, -0.33f, 0.5f), Vector3.Zero },
            Vector3.Zero,
            Quaternion.Identity);
        (CartoonWorld world, BodyId body) = DropCylinder(hull, apexHeight: 0f);
        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Rest), "the cylinder rests on the apex under level gravity");
        Vector3 start = world.GetPose(body).Center;

        world.Gravity = Turned;
        for (int k = 0; k < 30; k++)
        {
            world.Step(1f / 60f);
            int events = 0;
            foreach (CartoonEvent e in world.Events)
            {
                events += e.Body == body ? 1 : 0;
            }

            Assert.That(world.IsLagging(body), Is.False, $"the cylinder keeps up with world time (step {k} after the turn)");
            Assert.That(events, Is.Zero, $"events of the cylinder at step {k} after the turn");
        }

        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Rest));
        Assert.That(Vector3.Distance(world.GetPose(body).Center, start), Is.LessThan(1e-6f), "held on the apex");
    }

    [Test]
    public void FrictionlessCylinderOnALevelFace_SlidesOff_WhenGravityTurnsWithin45Degrees()
    {
        // A 1 m box, its top face level at y = 0: a face is slid down from still, the vertex's hold does not apply.
        var box = ColliderDef.Box(new Vector3(0f, -0.5f, 0f), new Vector3(0.5f), Quaternion.Identity);
        (CartoonWorld world, BodyId body) = DropCylinder(box, apexHeight: 0f);
        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Rest), "the cylinder rests on the face under level gravity");
        Vector3 start = world.GetPose(body).Center;

        world.Gravity = Turned;
        world.Step(1f / 60f);
        world.Step(1f / 60f);
        Assert.That(world.GetMode(body), Is.Not.EqualTo(BodyMode.Rest), "let go on the face");
        Assert.That(world.IsLagging(body), Is.False);
        // It moves downhill: along gravity's part in the face, (-3.8547, 0, 0.6919).
        Vector3 moved = world.GetPose(body).Center - start;
        Assert.That(moved.X, Is.LessThan(-1e-4f), "downhill along -x");
    }

    /// <summary>Drops the soak world's frictionless cylinder (radius 0.301 m, half length 0.286 m, restitution 0.31) lying flat, its flat end 2 cm above <paramref name="apexHeight"/>, and steps until it rests (at most 4 s).</summary>
    private static (CartoonWorld World, BodyId Body) DropCylinder(ColliderDef support, float apexHeight)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        world.AddCollider(support);
        var style = new CartoonStyle(0.3125f, 2f, 0.4210736f, 0f, 8.670107f, 0f).WithFriction(0f);
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.30107528f, 0.2857143f),
            // Offset 3 cm off the apex, as in the soak world (the vertex 3.1 cm from the axis).
            Position = new Vector3(-0.03f, apexHeight + 0.2857143f + 0.02f, 0.02f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f),
            Style = style,
        });

        for (int k = 0; k < 240 && world.GetMode(body) != BodyMode.Rest; k++)
        {
            world.Step(1f / 60f);
        }

        return (world, body);
    }
}
