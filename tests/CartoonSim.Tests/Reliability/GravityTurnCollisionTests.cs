using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Gravity turned while a body is in a collision against a wall: the collision pose holds the centre at its impact height
/// along the wall's downhill direction, the one of the gravity at impact. Taken from the current gravity, the held
/// direction switched with it and the centre dropped to its unheld place in one step: soak world bXbizlqvBFf1 (a
/// never-rest cylinder against a wall, gravity turned sideways, 3.33 cm inside the floor below).
/// </summary>
public class GravityTurnCollisionTests
{
    // Floor y = 0.2 (normal +y), wall z = 1 (normal -z). A cylinder (r 0.333, half length 0.122) thrown at 3 m/s along +z
    // from (0, 0.8, 0.2) meets the wall at step 42 (1/240 s steps) with its centre at y = 0.648 (0.29 m above the floor,
    // 0.09 m clear of it); the pose holds that height along the wall. Gravity turned to (9.81, 0, 0) at step 50, mid-collision:
    // with the held direction taken from the new gravity (+x) the centre fell 7.6 cm in that step and 13 cm in all, 4 cm
    // into the floor; held as at impact it keeps y = 0.648 to the end of the collision.
    [Test]
    public void CollisionPose_KeepsItsHeldHeight_WhenGravityTurnsMidCollision()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        ColliderId floor = scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, 0.2f, 0f)));
        ColliderId wall = scene.Add(ColliderDef.HalfSpace(-Vector3.UnitZ, new Vector3(0f, 0f, 1f)));
        var style = new CartoonStyle(0.187f, 1f, 0.966f, 0f, 10.87f, 0.84f).WithNeverRest(true);
        BodyId body = scene.Body(new BodyDef { Shape = ShapeDef.Cylinder(0.333f, 0.122f), Position = new Vector3(0f, 0.8f, 0.2f), Velocity = new Vector3(0f, 0f, 3f), Style = style });
        scene.StepAndWatch(body, 1f / 240f, 50);
        Assert.That(scene.World.GetMode(body), Is.EqualTo(BodyMode.Collision), "in its collision with the wall");
        float held = scene.World.GetPose(body).Center.Y;
        Assert.That(held, Is.EqualTo(0.648f).Within(1e-3f), "the centre's height at impact");

        scene.World.Gravity = new Vector3(9.81f, 0f, 0f);
        int colliding = 0;
        double deepest = scene.StepAndWatch(body, 1f / 240f, 40, _ =>
        {
            if (scene.World.GetMode(body) == BodyMode.Collision)
            {
                colliding++;
                Assert.That(scene.World.GetPose(body).Center.Y, Is.EqualTo(held).Within(1e-5f), "held at its impact height");
            }
        });

        Assert.That(colliding, Is.GreaterThan(10), "the collision went on after the turn");
        Assert.That(deepest, Is.GreaterThan(-1e-4), "never in the floor or the wall");
    }
}
