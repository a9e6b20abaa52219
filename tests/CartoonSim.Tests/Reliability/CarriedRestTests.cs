using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Issue 9 (soak world <c>dsnJFf95DT22</c>): a body at rest on a moving kinematic collider is carried by it, and the
/// rest's search for what reaches it looked only at moving colliders. A cylinder resting on a box turning at 2.5 rad/s
/// was swung down into a still hull beside it, 0.5 mm deep at t = 0.183 s and 1.8 cm at 0.200 s, before anything met
/// it. A carried rest now also searches the still colliders its support carries it toward (docs/model.md, "Rest").
/// </summary>
public class CarriedRestTests
{
    [Test]
    public void BoxRestingOnAMovingPlatform_MeetsAStillWall_InsteadOfBeingCarriedIntoIt()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        var platformDef = ColliderDef.Box(new Vector3(-1f, -0.1f, 0f), new Vector3(3f, 0.1f, 1f), Quaternion.Identity);
        platformDef.IsKinematic = true;
        ColliderId platform = scene.Add(platformDef);
        // A still wall across the platform's path, 0.1 m above its top: the 0.4 m box on the platform runs into its face
        // at x = 1.9 once carried 1.7 m.
        scene.Add(ColliderDef.Box(new Vector3(2f, 0.6f, 0f), new Vector3(0.1f, 0.5f, 1f), Quaternion.Identity));
        BodyId box = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.2f, 0.2f, 0.2f)),
            Position = new Vector3(0f, 0.2f, 0f),
            Style = new CartoonStyle(0f, 1f, 1f, 0f, 1f, 0.5f),
        });
        for (int k = 0; k < 30 && scene.World.GetMode(box) != BodyMode.Rest; k++)
        {
            scene.World.Step(1f / 60f);
        }

        Assert.That(scene.World.GetMode(box), Is.EqualTo(BodyMode.Rest), "setup: the box rests on the platform");
        scene.World.SetKinematicVelocity(platform, new Vector3(1f, 0f, 0f), Vector3.Zero);
        double deepest = 0.0;
        double deepestAt = double.NaN;
        int impacts = 0;
        for (int k = 0; k < 150; k++)
        {
            scene.World.Step(1f / 60f);
            double gap = scene.Gap(box, 1);
            if (-gap > deepest)
            {
                deepest = -gap;
                deepestAt = scene.World.Time;
            }

            foreach (CartoonEvent e in scene.World.Events)
            {
                impacts += e.Body == box && e.Kind == CartoonEventKind.Impact && e.Collider == scene.Colliders[1].Id ? 1 : 0;
            }
        }

        // Carried at 1 m/s, the box reaches the wall 1.7 s after the platform starts (20 impacts on it after that, never
        // inside it); before, it never met the wall and was carried through it, 0.30 m deep (its whole width) at 2.017 s.
        TestContext.Out.WriteLine($"{impacts} impacts on the wall; deepest in it {deepest:E3} m at t = {deepestAt}, box at {scene.World.GetPose(box).Center}");
        Assert.That(impacts, Is.GreaterThan(0), "the box meets the wall");
        Assert.That(deepest, Is.LessThanOrEqualTo(1e-4), $"deepest in the wall at t = {deepestAt}");
    }
}
