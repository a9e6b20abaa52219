using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.World;

/// <summary>The stepper's time of impact against closed forms.</summary>
public class TimeOfImpactTests
{
    /// <summary>
    /// A sphere of radius R falling from centre height h0 with vertical speed v0 touches the floor when its stretched
    /// tip reaches it: h0 + v0 t - g t^2/2 - R s(|v0 - g t|) = 0 (the axis is vertical). Solved here in double by bisection.
    /// </summary>
    private static double ClosedFormImpact(double h0, double v0, double g, double radius, double sMax, double kStr)
    {
        double F(double t)
        {
            double speed = Math.Abs(v0 - g * t);
            double s = (kStr * speed * sMax + 1) / (kStr * speed + 1);
            return h0 + v0 * t - 0.5 * g * t * t - radius * s;
        }

        double lo = Math.Max(0, v0 / g), hi = lo + 100;
        for (int k = 0; k < 200; k++)
        {
            double mid = 0.5 * (lo + hi);
            if (F(mid) > 0) lo = mid; else hi = mid;
        }

        return lo;
    }

    [TestCase(1.0f, 0.1f, 10f, 0f)]
    [TestCase(2.0f, 0.1f, 10f, 0f)]
    [TestCase(3.0f, 0.5f, 3f, -20f)]
    [TestCase(1.5f, 0.05f, 1f, 8f)]
    [TestCase(2.5f, 1.0f, 40f, -120f)]
    public void FirstImpact_MatchesClosedForm_ForStretchedSphereOnFloor(float sMax, float kStr, float height, float v0)
    {
        const float Radius = 0.5f;
        var style = new CartoonStyle(0.5f, sMax, 0.5f, kStr, 1f, 0.5f);
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());
        world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(Radius), Position = new Vector3(0f, height, 0f), Velocity = new Vector3(0f, v0, 0f), Style = style });
        double expected = ClosedFormImpact(height, v0, 9.81f, Radius, sMax, kStr);
        double? hit = null;
        for (int k = 0; k < 6000 && hit is null; k++)
        {
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact)
                {
                    hit = e.Time;
                }
            }
        }

        Assert.That(hit, Is.Not.Null);
        // Stated tolerance: the hit is reported inside a 1e-5 m skin, i.e. 1e-5 m / |v| s early at most (plus float clock error).
        double speed = Math.Abs(v0 - 9.81 * expected);
        Assert.That(hit!.Value, Is.EqualTo(expected).Within(1e-5 / speed + 2e-6));
    }

    [Test]
    public void Impact_IsFoundInsideOneLongStep_AtTheClosedFormTime()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero });
        world.AddCollider(ColliderDef.Box(new Vector3(100f, 0f, 0f), new Vector3(0.005f, 2f, 2f)));
        world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.25f), Velocity = new Vector3(30f, 0f, 0f), Style = CartoonStyle.Rigid });
        world.Step(10f);
        double hit = double.NaN;
        foreach (CartoonEvent e in world.Events)
        {
            if (e.Kind == CartoonEventKind.Impact && double.IsNaN(hit)) hit = e.Time;
        }

        // Rigid style: s = 1; the sphere touches the wall face at x = 99.995 when its centre is at 99.745: t = 3.32483 s.
        Assert.That(hit, Is.EqualTo(99.745 / 30.0).Within(1e-5));
    }
}
