using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A collider removed while a body's collision against it runs leaves that collision to finish against a frame frozen
/// where the collider was; nothing is there to rest or slide on, so the collision ends in free space and the body falls.
/// </summary>
public class RemovedColliderSupportTests
{
    // Soak world 4cZH5iuGZiP2, cut down: a box collider the game added under a body was removed while the body squashed
    // on it; the collision, planned to end in a slide, slid on the frozen frame, came to rest on it and hung there, on no
    // collider, from t = 2.90 s. Here a ball with restitution 0 squashes on a box; the box is removed mid-collision.
    [Test]
    [Explicit("Open defect (docs/reliability.md, a body at rest on no collider): the ball rests at y = 1.25 m on the removed box's frozen frame. Ending such a collision in free space fixes it and the soak world, but SlideSearchTests.Slide_StopsAtAWall_WhenTheWallIsTheWorldsOnlyCollider slides on a removed slab's frozen plane on purpose; not decided yet")]
    public void BallSquashingOnABox_FallsToTheFloor_WhenTheBoxIsRemovedDuringItsCollision()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        ColliderId floor = scene.Add(ColliderDef.Floor());
        ColliderId box = scene.Add(ColliderDef.Box(new Vector3(0f, 0.9f, 0f), new Vector3(0.5f, 0.1f, 0.5f)));
        var style = CartoonStyle.Soft.WithRestitution(0f).WithRates(0.1f, 0.2f);
        BodyId ball = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(0.25f), Position = new Vector3(0f, 1.6f, 0f), Style = style });
        int steps = 0;
        while (scene.World.GetMode(ball) != BodyMode.Collision)
        {
            scene.World.Step(1f / 60f);
            Assert.That(++steps, Is.LessThan(240), "the ball never met the box");
        }

        scene.World.Step(1f / 60f);
        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Collision), "the collision is too short for the test");
        scene.World.RemoveCollider(box);

        bool restedOnNothing = false;
        for (int k = 0; k < 360; k++)
        {
            scene.World.Step(1f / 60f);
            BodyMode mode = scene.World.GetMode(ball);
            if ((mode == BodyMode.Rest || mode == BodyMode.Slide) && scene.World.SupportOf(ball).IsNull)
            {
                restedOnNothing = true;
            }
        }

        Assert.Multiple(() =>
        {
            Assert.That(restedOnNothing, Is.False, "rested or slid on the removed box's frozen frame");
            Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest));
            Assert.That(scene.World.SupportOf(ball), Is.EqualTo(floor));
            Assert.That(scene.World.GetPose(ball).Center.Y, Is.EqualTo(0.25f).Within(1e-3f), "not on the floor");
        });
    }
}
