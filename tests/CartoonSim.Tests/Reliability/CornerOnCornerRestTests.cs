using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A collision that ends in rest rests on the collider only where gravity presses the body onto it in the pose the
/// collision ends in: the normal the collision was played along is the contact's at impact, and a body that turned
/// about a corner can end touching the collider elsewhere, along a normal gravity does not press along (a wall).
/// </summary>
public class CornerOnCornerRestTests
{
    // Soak world 2XuKlP2XjQ92, cut down to its one failing body (planar, a closed 4 m box of box walls): a rigid box body
    // (0.64 x 0.49 m, s_min 1, friction 2.5e-6) created inside a 0.87 x 0.95 m box collider is pushed out onto its
    // top-left corner and collides there at zero speed, normal (-0.565, 0.825), the corner's normal, 34 degrees from
    // vertical: an edge or a vertex within 45 degrees of level, where the settling rule rests a body whatever its friction.
    // The collision turned it 124 degrees about the corner, until its own corner sat on the box's corner, the body hanging
    // beside the box's left side with its centre 0.38 m out past the corner. It rested there, held by the impact's normal,
    // though the two meet along (-1, 0, 0): on a wall. A collision's rest is now taken only where gravity presses along
    // the normal the body and the collider meet at at its end; otherwise the body falls from still (to the floor).
    [Test]
    public void RigidBoxTurnedOffABoxCorner_FallsToTheFloor_InsteadOfRestingOnTheCornersSide()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        const float Wall = 2.060606f, Thin = 0.060606062f, Long = 2.121212f;
        world.AddCollider(ColliderDef.Box(new Vector3(-Wall, 0f, 0f), new Vector3(Thin, Long, 1f), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(new Vector3(Wall, 0f, 0f), new Vector3(Thin, Long, 1f), Quaternion.Identity));
        ColliderId floor = world.AddCollider(ColliderDef.Box(new Vector3(0f, -Wall, 0f), new Vector3(Long, Thin, 1f), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(new Vector3(0f, Wall, 0f), new Vector3(Long, Thin, 1f), Quaternion.Identity));
        // A flat diamond hull inside the box (it shapes the push out at creation).
        world.AddCollider(ColliderDef.ConvexHull(
            [new(0.35726532f, 0f, 0f), new(-0.35726532f, 0f, 0f), new(0f, 0.11428572f, 0f), new(0f, -0.11428572f, 0f), new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.17863266f, 0.05714286f, 0.5f)],
            Vector3.Zero, new Quaternion(0f, 0f, -0.027331684f, 0.9996264f)));
        ColliderId box = world.AddCollider(ColliderDef.Box(Vector3.Zero, new Vector3(0.4340156f, 0.47279593f, 1f), Quaternion.Identity));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.31872314f, 0.24390244f, 0.28132987f)),
            Position = new Vector3(-0.18143518f, 0f, 0f),
            Velocity = new Vector3(-0.80290675f, -0.5492985f, 0f),
            Style = new CartoonStyle(1.44E-07f, 2f, 1f, 0.011494253f, 1f, 1.7639885f).WithFriction(2.5089998E-06f),
        });

        bool restedOnBox = false;
        for (int k = 0; k < 30; k++)
        {
            // The soak's steps: 1/60 s with a 1 s hitch at step 8 (the collision ends, 0.40 s, inside it).
            world.Step(k == 8 ? 1f : 1f / 60f);
            if (world.GetMode(body) != BodyMode.Rest)
            {
                continue;
            }

            ColliderId support = world.SupportOf(body);
            restedOnBox |= support == box;
            float gap = world.SignedDistance(body, support, out Vector3 normal);
            Assert.That(Vector3.Dot(world.Gravity, normal), Is.LessThan(0f),
                $"at t = {world.Time}: rests on {support}, gap {gap}, normal {normal}: gravity does not press it on");
            Assert.That(gap, Is.LessThan(1e-3f));
        }

        Assert.That(restedOnBox, Is.False);
        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Rest));
        Assert.That(world.SupportOf(body), Is.EqualTo(floor));
    }
}
