using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A free body's search culls the colliders out of its reach about the unlifted centre of its path; while its take-off
/// lift holds it out of a plane, its pose lies up to the lift's reach factor times its reach from that centre already
/// where the search starts, and the cull must reach that far (as the swept bounds do). Fixed defect (docs/reliability.md:
/// soak world 3J5lSfVKX9a2).
/// </summary>
public class LiftedReachTests
{
    private static Vector3[] DiamondPrism(float halfWidth, float halfHeight) => new Vector3[]
    {
        new(halfWidth, 0f, -1f), new(halfWidth, 0f, 1f), new(-halfWidth, 0f, -1f), new(-halfWidth, 0f, 1f),
        new(0f, halfHeight, -1f), new(0f, halfHeight, 1f), new(0f, -halfHeight, -1f), new(0f, -halfHeight, 1f),
    };

    /// <summary>
    /// Planar, g = 9.81, 1/60 s steps: a diamond prism A (0.36 x 0.39 m half-widths) centred at (-0.6, 0), its right
    /// vertex at x = -0.24, and a narrow one B (0.134 x 0.328) at (0.392, 0.15), its left vertex at x = 0.258. A diamond
    /// hull body (0.27 x 0.295 m, restitution 0, s_max 1, s_min 0.92, friction 0), created at the origin over A's vertex
    /// moving at under 1 mm/s, collides on A's upper-right face from t = 0, turning, queues B's lower-left face and leaves
    /// both from still at t = 0.4492 s. Its lift holds it out of that face's plane (normal (-0.950, -0.313)), which
    /// reaches past B's left vertex into the body's upper-right side: 50 mm along the normal at t = 0.483 s, toward A, its
    /// unlifted centre 0.331 m from A's bounds. The cull took the bare reach (0.295 m plus 17 mm of motion), so A was
    /// culled while the body fell onto it: 0.6 mm inside A at t = 0.5 s, 9.08 mm at 0.5167 s, and no impact on A before
    /// 0.8 s. Culled with the lifted reach (0.59 m), the body meets A at t = 0.5 s and never lies in it.
    /// </summary>
    [Test]
    public void LiftedBody_MeetsTheHullBesideIt_WhenItsLiftHoldsItTowardThatHull()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        ColliderId a = scene.Add(ColliderDef.ConvexHull(DiamondPrism(0.36f, 0.39f), new Vector3(-0.6f, 0f, 0f), Quaternion.Identity));
        scene.Add(ColliderDef.ConvexHull(DiamondPrism(0.134f, 0.328f), new Vector3(0.392f, 0.15f, 0f), Quaternion.Identity));
        Vector3[] diamond =
        {
            new(0f, 0.295f, 0f), new(0f, -0.295f, 0f), new(0.27f, 0f, 0f), new(-0.27f, 0f, 0f), new(0f, 0f, 0.23f), new(0f, 0f, -0.23f),
        };
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.ConvexHull(diamond),
            Position = Vector3.Zero,
            Velocity = new Vector3(-0.00034f, -0.00088f, 0f),
            Style = new CartoonStyle(0f, 1f, 0.92f, 0f, 9.84f, 1f).WithFriction(0f),
        });

        double takeOff = double.NaN;
        double metAgain = double.NaN;
        double deepest = double.PositiveInfinity;
        double deepestAt = double.NaN;
        for (int k = 0; k < 48; k++)
        {
            scene.World.Step(1f / 60f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                if (e.Body != body)
                {
                    continue;
                }

                if (e.Kind == CartoonEventKind.TakeOff && e.Collider == a && double.IsNaN(takeOff))
                {
                    takeOff = e.Time;
                }
                else if (e.Kind == CartoonEventKind.Impact && e.Collider == a && !double.IsNaN(takeOff) && double.IsNaN(metAgain))
                {
                    metAgain = e.Time;
                }
            }

            double gap = scene.Gap(body, 0);
            if (gap < deepest)
            {
                deepest = gap;
                deepestAt = scene.World.Time;
            }
        }

        Assert.That(takeOff, Is.EqualTo(0.4492).Within(5e-4), "the body leaves A (and B) from still");
        Assert.That(deepest, Is.GreaterThanOrEqualTo(-1e-4), $"deepest in A at t = {deepestAt:F4} s");
        Assert.That(metAgain, Is.LessThanOrEqualTo(0.5 + 1e-6), "the fall the lift carries toward A meets it");
    }
}
