using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A body at rest in a floor-wall corner when the game turns gravity along the floor, into the wall: the floor no longer
/// holds anything up, the wall holds it all. The crease rule keeps a rest its support cannot hold while a partner makes a
/// crease with it; with the support pressed by nothing the body must be let go and settle on the wall, its new support.
/// Soak world 2cbKykzc2nF1: a hull body rested on the floor of a closed box with gravity set to (9.81, 0, 0), on and on.
/// </summary>
public class GravityTurnRestTests
{
    // Floor y = 0 (normal +y), wall x = 0.3 (normal -x). A ball of radius 0.1 m set down in the corner 0.05 mm from the
    // wall (within the crease's reach of 0.1 mm) rests on the floor at (0.19995, 0.1). Gravity then turns to (9.81, 0, 0):
    // the floor's press is -g.n = 0, the wall's 9.81; the ball moves 0.05 mm onto the wall and rests there at x = 0.2.
    [TestCase(DeformationMode.Volume)]
    [TestCase(DeformationMode.Planar)]
    public void Ball_RestsOnTheWall_WhenGravityTurnsAlongTheFloorIntoIt(DeformationMode deformation)
    {
        const float r = 0.1f;
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = deformation });
        ColliderId floor = scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        ColliderId wall = scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(0.3f, 0f, 0f)));
        BodyId ball = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(0.3f - r - 5e-5f, r + 1e-3f, 0f) });
        scene.StepAndWatch(ball, 1f / 60f, 120);
        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest), "at rest in the corner first");
        Assert.That(scene.World.SupportOf(ball), Is.EqualTo(floor), "on the floor");

        scene.World.Gravity = new Vector3(9.81f, 0f, 0f);
        double deepest = scene.StepAndWatch(ball, 1f / 60f, 120, _ =>
        {
            if (scene.World.GetMode(ball) == BodyMode.Rest)
            {
                // Every rest is on a support gravity presses the body onto: never the floor now.
                Assert.That(scene.World.SupportOf(ball), Is.Not.EqualTo(floor), "resting on the floor with gravity along it");
            }
        });

        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest), "settled again");
        Assert.That(scene.World.SupportOf(ball), Is.EqualTo(wall), "on the wall");
        Vector3 c = scene.World.GetPose(ball).Center;
        Assert.That(c.X, Is.EqualTo(0.2f).Within(1e-4f), "touching the wall");
        Assert.That(deepest, Is.GreaterThan(-1e-4), "never in the floor or the wall");
    }

    // A hull floor whose top face rises toward +x by `rise` over its 2 m: 2e-5 m (1e-5 rad: a hull face's normal is level
    // only to float precision, and soak world bRNzUP7v84I1's was 6e-8 rad off the same way) or 2 cm (0.01 rad). A ball
    // (r 0.1 m) set down on it rests at y = 1.2 * rise / 2 + r sqrt(1 + (rise / 2)^2) near x = 0.2; a wall (normal -x) is
    // then added 0.05 mm from it (within the crease's reach of 0.1 mm). With gravity turned to (9.81, 0, 0) the floor is
    // pressed by 9.81 sin(tilt) (1e-5 or 1e-2 of the weight), but across the crease's line -g = a n_floor + b n_wall has
    // a = p_floor - c p_wall = g sin - sin g = 0: the wall, level now, takes up all of it, and the crease must not keep the
    // rest on the floor. In the step the gravity turns the ball wakes, moves 0.05 mm onto the wall and rests there,
    // touching it, its height kept (the floor rises 5e-5 * rise / 2 under that move, 5e-7 m at most).
    [TestCase(DeformationMode.Volume, 2e-5f, 0.100012f)]
    [TestCase(DeformationMode.Planar, 2e-5f, 0.100012f)]
    [TestCase(DeformationMode.Volume, 0.02f, 0.112005f)]
    [TestCase(DeformationMode.Planar, 0.02f, 0.112005f)]
    public void Ball_LeavesTheHullFloorAndRestsOnTheWall_WhenGravityTurnsAlongTheFloorTiltedTowardIt(DeformationMode deformation, float rise, float height)
    {
        const float r = 0.1f;
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = deformation });
        Vector3[] slab =
        [
            new(-1f, -0.2f, -1f), new(1f, -0.2f, -1f), new(-1f, -0.2f, 1f), new(1f, -0.2f, 1f),
            new(-1f, 0f, -1f), new(1f, rise, -1f), new(-1f, 0f, 1f), new(1f, rise, 1f),
        ];
        ColliderId floor = scene.Add(ColliderDef.ConvexHull(slab, Vector3.Zero, Quaternion.Identity));
        BodyId ball = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(0.2f, height + 1e-5f, 0f) });
        scene.StepAndWatch(ball, 1f / 60f, 120);
        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest), "at rest on the floor first");
        Assert.That(scene.World.SupportOf(ball), Is.EqualTo(floor), "on the floor hull");
        Vector3 rested = scene.World.GetPose(ball).Center;
        Assert.That(rested.Y, Is.EqualTo(height).Within(1e-5f), "on the floor's top face");
        float wallX = rested.X + r + 5e-5f;
        ColliderId wall = scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(wallX, 0f, 0f)));
        scene.StepAndWatch(ball, 1f / 60f, 10);
        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest), "still at rest beside the wall");
        Assert.That(scene.World.SupportOf(ball), Is.EqualTo(floor), "still on the floor");

        scene.World.Gravity = new Vector3(9.81f, 0f, 0f);
        scene.World.Step(1f / 60f);
        Assert.That(scene.Count(ball, CartoonEventKind.WokeUp), Is.EqualTo(1), "let go in the step the gravity turned");
        Assert.That(scene.World.GetMode(ball) != BodyMode.Rest || scene.World.SupportOf(ball) != floor, Is.True, "not resting on the floor after it");
        double deepest = scene.StepAndWatch(ball, 1f / 60f, 120, _ =>
        {
            if (scene.World.GetMode(ball) == BodyMode.Rest)
            {
                Assert.That(scene.World.SupportOf(ball), Is.Not.EqualTo(floor), "resting on the floor with the wall taking up all the weight");
            }
        });

        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest), "settled again");
        Assert.That(scene.World.SupportOf(ball), Is.EqualTo(wall), "on the wall");
        Vector3 c = scene.World.GetPose(ball).Center;
        Assert.That(c.X, Is.EqualTo(wallX - r).Within(2e-5f), "touching the wall");
        Assert.That(c.Y, Is.EqualTo(height).Within(1e-5f), "at the height it rested at");
        Assert.That(deepest, Is.GreaterThan(-1e-4), "never in the floor or the wall");
    }
}
