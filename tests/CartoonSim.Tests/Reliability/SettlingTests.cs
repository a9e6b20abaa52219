using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Issue 9, items 5 and 6 (the settling rule): a settling contact is timed no slower than a just-visible bounce, so a
/// slow sideways speed kept into the slide must not stretch the collision out.
/// </summary>
public class SettlingTests
{
    private static double SettleDuration(float sideways)
    {
        // A 0.5 m ball touching the floor at 0.3 m/s (under the 0.5 m/s rest speed): it settles, resting or sliding.
        var scene = new Scene();
        scene.Add(ColliderDef.Floor());
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0f, 0.51f, 0f), Velocity = new Vector3(sideways, -0.3f, 0f) });
        double impact = double.NaN;
        for (int k = 0; k < 60 * 40; k++)
        {
            scene.World.Step(1f / 60f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                if (e.Kind == CartoonEventKind.Impact && double.IsNaN(impact))
                {
                    impact = e.Time;
                }

                if (e.Kind is CartoonEventKind.SlideStarted or CartoonEventKind.CameToRest)
                {
                    return e.Time - impact;
                }
            }
        }

        return double.PositiveInfinity;
    }

    [TestCase(0.02f)]
    [TestCase(0.05f)]
    [TestCase(0.2f)]
    public void SettlingBall_EndsItsCollisionAsSoonAsWhenStill_WhenItKeepsASlowSidewaysSpeed(float sideways)
    {
        double still = SettleDuration(0f);
        double sliding = SettleDuration(sideways);
        TestContext.Out.WriteLine($"collision from impact to settling: still {still:F3} s, with {sideways} m/s sideways {sliding:F3} s");
        Assert.That(still, Is.LessThan(3.0));
        Assert.That(sliding, Is.LessThanOrEqualTo(still * 1.05), "the slow sideways speed must not slow the un-squash down");
    }
}
