using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Issue 9 (soak world <c>1zX1df846-q1</c>): a kinematic collider's frame was taken as unturned while its turn since the
/// contact's reference time had a quaternion W that rounds to 1 in float (here for 7 ms at 0.119 rad/s). A
/// body sliding on such a collider then kept its world place while the face turned into it: a hull body wedged between a
/// box turning at -0.119 rad/s and a wall sank 14.6 mm/s into the box, 0.117 mm at t = 5.667 s. The frame now turns with
/// any turn that has an axis part.
/// </summary>
public class TurningSupportSlideTests
{
    [Test]
    public void BoxSlidingOnASlowlyTurningBox_StaysOnItsFace_AsTheFaceRisesUnderIt()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        // A 4 m platform turning clockwise at 0.119 rad/s about its centre: at x = -0.1 its top rises at 11.9 mm/s.
        var platformDef = ColliderDef.Box(Vector3.Zero, new Vector3(2f, 0.1f, 1f), Quaternion.Identity);
        platformDef.IsKinematic = true;
        ColliderId platform = scene.Add(platformDef);
        scene.World.SetKinematicVelocity(platform, Vector3.Zero, new Vector3(0f, 0f, -0.119f));
        BodyId box = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.1f, 0.1f, 0.1f)),
            Position = new Vector3(-0.1f, 0.2f, 0f),
            Velocity = new Vector3(2f, 0f, 0f),
            Style = new CartoonStyle(0f, 1f, 1f, 0f, 1f, 0.01f),
        });
        double deepest = 0.0;
        int sliding = 0;
        for (int k = 0; k < 20; k++)
        {
            scene.World.Step(1f / 1000f);
            if (scene.World.GetMode(box) == BodyMode.Slide)
            {
                sliding++;
                deepest = Math.Max(deepest, -scene.Gap(box, 0));
            }
        }

        // Before, the slide's frame stayed unturned for the first 7 ms after the touch: the box kept its height while the
        // face rose under it, 0.155 mm deep at 7 ms, then the frame jumped on. Now it stays within 3e-8 m of the face.
        Assert.That(sliding, Is.GreaterThan(15), "setup: the box slides on the platform");
        Assert.That(deepest, Is.LessThan(2e-5), "deepest in the platform while sliding (m)");
    }
}
