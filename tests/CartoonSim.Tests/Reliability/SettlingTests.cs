using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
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
        // The un-squash is timed at no less than the just-visible bounce speed, whatever the slide speed; a sliding ball
        // also turns its axis about the contact point from its incoming line (atan(vx / 0.3) off the vertical) onto the
        // floor (pi/2), its centre moving no faster than that speed: r (atan(vx / 0.3) + pi/2) / v_vis.
        double visibleSpeed = Math.Sqrt(2.0 * 9.81 * Math.Max(CartoonWorld.MinVisibleBounceHeight, CartoonWorld.VisibleBounceFraction * 1.0));
        double turn = 0.5 * (Math.Atan(sideways / 0.3) + Math.PI / 2) / visibleSpeed;
        Assert.That(sliding, Is.LessThanOrEqualTo(Math.Max(still, turn) * 1.05), "the slow sideways speed must not slow the un-squash down");
    }

    [TestCase(0.05f)]
    [TestCase(0.15f)]
    public void SlideEndingInRest_RestsOnTheSlope_WithoutPenetrating(float tilt)
    {
        // A 0.3 m soft-and-heavy ball lands on a gentle slope (friction holds it), slides, and comes to rest: as it rounds
        // up from its slide stretch it must stay out of the slope, and stay there at rest.
        var scene = new Scene();
        Vector3 n = Vector3.Transform(Vector3.UnitY, Quaternion.CreateFromAxisAngle(Vector3.UnitZ, tilt));
        scene.Add(ColliderDef.HalfSpace(n, Vector3.Zero));
        BodyId ball = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(0.3f), Position = n * 0.31f, Velocity = new Vector3(4f, -1f, 1.2f), Style = CartoonStyle.SoftAndHeavy });
        double minGap = double.PositiveInfinity;
        BodyMode deepest = BodyMode.FreeSpace;
        for (int k = 0; k < 600; k++)
        {
            scene.World.Step(1f / 60f);
            double gap = scene.MinGap(ball);
            if (gap < minGap)
            {
                minGap = gap;
                deepest = scene.World.GetMode(ball);
            }
        }

        TestContext.Out.WriteLine($"slope {tilt} rad: min gap {minGap:E3} m (in {deepest}), final mode {scene.World.GetMode(ball)}, gap at the end {scene.MinGap(ball):E3} m");
        Assert.That(scene.World.GetMode(ball), Is.EqualTo(BodyMode.Rest));
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-1e-4));
    }
}
