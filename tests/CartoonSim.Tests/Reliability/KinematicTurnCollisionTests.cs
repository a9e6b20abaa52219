using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A kinematic wall set turning, or stopped, while a body is in a collision against it: the collision pose holds the
/// centre at its impact height along the wall's downhill direction, but not against a turning surface. Read from the
/// wall's angular velocity at each instant, the rule came or went with a <c>SetKinematicVelocity</c> call and the centre
/// jumped between its held and its unheld place in one step. Whether the surface turns is now taken at impact.
/// </summary>
public class KinematicTurnCollisionTests
{
    // The scene of GravityTurnCollisionTests with a kinematic box as the wall: floor y = 0.2, the box's face z = 1 (normal
    // -z). A cylinder (r 0.333, half length 0.122) thrown at 3 m/s along +z from (0, 0.8, 0.2) meets the wall at step 42
    // (1/240 s steps) with its centre at y = 0.648; against the still wall the pose holds that height, against one turning
    // at 1e-3 rad/s about y from the start it drops along the wall (0.578 at step 49). At step 50, mid-collision, the
    // wall's angular velocity is switched (0 to 1e-3 rad/s, or 1e-3 to 0): a turn about y moves no point up or down, so
    // the centre's height must go on as in the same world without the switch. Before, it jumped 7.6 cm down (the wall set
    // turning) or 7.0 cm up (stopped, 7.7 cm above its place) in that step.
    [TestCase(0f, 1e-3f)]
    [TestCase(1e-3f, 0f)]
    public void CollisionPose_KeepsItsHeightRule_WhenItsKinematicWallStartsOrStopsTurningMidCollision(float before, float after)
    {
        Scene switched = Wall(before, out ColliderId wall, out BodyId body);
        Scene kept = Wall(before, out _, out BodyId same);
        int colliding = 0;
        double deepest = double.PositiveInfinity;
        for (int step = 0; step < 90; step++)
        {
            if (step == 50)
            {
                Assert.That(switched.World.GetMode(body), Is.EqualTo(BodyMode.Collision), "in its collision with the wall");
                Assert.That(switched.World.GetPose(body).Center.Y, Is.EqualTo(before == 0f ? 0.648f : 0.578f).Within(1e-3f), "the height before the switch");
                switched.World.SetKinematicVelocity(wall, Vector3.Zero, new Vector3(0f, after, 0f));
            }

            switched.World.Step(1f / 240f);
            kept.World.Step(1f / 240f);
            deepest = Math.Min(deepest, switched.MinGap(body));
            if (step >= 50 && switched.World.GetMode(body) == BodyMode.Collision)
            {
                colliding++;
                Assert.That(switched.World.GetPose(body).Center.Y, Is.EqualTo(kept.World.GetPose(same).Center.Y).Within(1e-4f), $"the height at step {step}");
            }
        }

        Assert.That(colliding, Is.GreaterThan(20), "the collision went on after the switch");
        Assert.That(deepest, Is.GreaterThan(-1e-4), "never in the floor or the wall");
    }

    private static Scene Wall(float omega, out ColliderId wall, out BodyId body)
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, 0.2f, 0f)));
        ColliderDef box = ColliderDef.Box(new Vector3(0f, 1f, 1.5f), new Vector3(3f, 3f, 0.5f));
        box.IsKinematic = true;
        wall = scene.Add(box);
        if (omega != 0f)
        {
            scene.World.SetKinematicVelocity(wall, Vector3.Zero, new Vector3(0f, omega, 0f));
        }

        var style = new CartoonStyle(0.187f, 1f, 0.966f, 0f, 10.87f, 0.84f).WithNeverRest(true);
        body = scene.Body(new BodyDef { Shape = ShapeDef.Cylinder(0.333f, 0.122f), Position = new Vector3(0f, 0.8f, 0.2f), Velocity = new Vector3(0f, 0f, 3f), Style = style });
        return scene;
    }
}
