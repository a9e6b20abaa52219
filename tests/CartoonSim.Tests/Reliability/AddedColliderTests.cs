using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A collider the game adds between steps onto a body in a contact mode (colliding, resting, sliding) that overlaps the
/// body's current pose takes the body out of that contact: it goes on in free space with its velocity and is pushed out
/// at once, as a body the game moves is (model.md, "Decision (added collider)").
/// </summary>
public class AddedColliderTests
{
    // Soak world 4Fcc85smWAK1, cut down: a cylinder squashing up onto a hull (gravity along +z) got a box added under it,
    // 0.15 m inside its squashed pose. The collision met the box only as a pending plane, found already penetrated and
    // facing its primary head-on: the body was held inside, 0.40 m deep as it un-squashed. Here a ball squashing on the
    // floor gets a box added across its top, 5 cm inside it, facing the floor head-on.
    [Test]
    public void SquashingBall_IsPushedOutOfTheBoxAtOnce_WhenABoxIsAddedAcrossItsTop()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        scene.Add(ColliderDef.Floor());
        BodyId ball = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(0.25f), Position = new Vector3(0f, 1f, 0f), Style = CartoonStyle.Soft });
        // Stepped into its collision until it is squashed to s < 0.6.
        int steps = 0;
        while (scene.World.GetMode(ball) != BodyMode.Collision || scene.World.GetPose(ball).Stretch > 0.6f)
        {
            scene.World.Step(1f / 240f);
            Assert.That(++steps, Is.LessThan(480), "the ball never squashed on the floor");
        }

        // Squashed symmetrically about its centre and touching the floor, its top is at twice the centre's height; the
        // box's bottom face goes 5 cm below that.
        float top = 2f * scene.World.GetPose(ball).Center.Y;
        scene.Add(ColliderDef.Box(new Vector3(0f, top - 0.05f + 0.2f, 0f), new Vector3(0.2f, 0.2f, 0.2f)));

        Assert.Multiple(() =>
        {
            Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.FreeSpace));
            Assert.That(scene.World.GetPendingContactCount(ball), Is.Zero);
            Assert.That(scene.MinGap(ball), Is.GreaterThanOrEqualTo(-1e-4), "inside a collider as soon as the box is added");
            Assert.That(scene.Gap(ball, 1), Is.LessThan(1.0), "pushed further than the way out of the box and the floor");
        });

        double worst = scene.StepAndWatch(ball, 1f / 60f, 120);
        Assert.That(worst, Is.GreaterThanOrEqualTo(-1e-4), "inside a collider over the next 2 s");
    }

    // The same rule for a body at rest: a box added 5 cm into its side wakes it; it is pushed out at once, falls back
    // to the floor beside the box and rests there again, never inside either.
    [Test]
    public void RestingBox_WakesOutsideTheNewBox_WhenABoxIsAddedIntoItsSide()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        scene.Add(ColliderDef.Floor());
        BodyId body = scene.Body(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.2f)), Position = new Vector3(0f, 0.3f, 0f), Style = CartoonStyle.Rigid });
        int steps = 0;
        while (scene.World.GetMode(body) != BodyMode.Rest)
        {
            scene.World.Step(1f / 60f);
            Assert.That(++steps, Is.LessThan(600), "the box never came to rest");
        }

        float x = scene.World.GetPose(body).Center.X;
        scene.Add(ColliderDef.Box(new Vector3(x + 0.2f + 0.5f - 0.05f, 0.5f, 0f), new Vector3(0.5f)));
        Assert.Multiple(() =>
        {
            Assert.That(scene.World.GetMode(body), Is.EqualTo(BodyMode.FreeSpace));
            Assert.That(scene.MinGap(body), Is.GreaterThanOrEqualTo(-1e-4), "inside a collider as soon as the box is added");
        });

        double worst = scene.StepAndWatch(body, 1f / 60f, 180);
        Assert.Multiple(() =>
        {
            Assert.That(worst, Is.GreaterThanOrEqualTo(-1e-4), "inside a collider over the next 3 s");
            Assert.That(scene.World.GetMode(body), Is.EqualTo(BodyMode.Rest));
            Assert.That(scene.World.GetPose(body).Center.X, Is.LessThan(x - 0.05f + 1e-3f), "not pushed clear of the box's side");
        });
    }
}
