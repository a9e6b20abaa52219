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
}
