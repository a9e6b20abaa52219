using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A take-off whose pose already lies past the plane it leaves, beside the collider (the plane of a hull's vertex, which
/// the body's collision turned it past while it was pushed out of two queued surfaces), is not lifted out of that plane:
/// held out of it, the body was thrown sideways at once, unchecked, into the colliders beside it (soak world
/// <c>ey-x_Q0Zrsi2</c>; CartoonWorld.PastPlaneTakeOff.cs).
/// </summary>
public class PastPlaneTakeOffTests
{
    /// <summary>
    /// Soak world ey-x_Q0Zrsi2 rebuilt with its one failing body: planar, a closed 11.5 m box of half-spaces, two floor
    /// wedges, a box turned 9 degrees (its underside at y = 1.29 over the origin) and two diamond hulls under it: hull A
    /// at the origin (its upper-right face, normal (0.496, 0.868), under the box), hull B to its right (its left vertex
    /// at (0.893, 0.957)). A rigid box (0.58 x 0.72 m, restitution 0.5, friction 0.5) created at the origin at 9.9 m/s
    /// is pushed out of hull A, bounces between hull A and the box, and meets hull B's vertex at t = 0.0667 s; its
    /// 0.205 s collision there, hull A and the box queued, turns it 56 degrees about the vertex while the pushes out of
    /// the queued two carry it along, and it takes off at t = 0.27142 s from (0.57969, 0.92515) at
    /// (-0.17573, -0.09238) m/s, clear of all three (touching the box and the vertex, 2.6 cm above hull A) but 0.201 m
    /// below the vertex's plane (normal (-0.881, 0.474)). The lift held it out of that plane across gravity, by
    /// 0.201 / 0.881 = 0.228 m to the left at once: 8.7 cm into hull A and 3.6 cm into the box; the collision with hull
    /// A pushed it out into the box, 10 cm deep, and it slid on inside the box and was pushed back into hull A, 5.4 cm
    /// deep at the next step end (t = 0.3358 s). Now it is not lifted and falls from where it left: after the 0.06435 s
    /// left of the long step, x = 0.57969 - 0.17573 x 0.06435 = 0.56838 and
    /// y = 0.92515 - 0.09238 x 0.06435 - 9.81 x 0.06435^2 / 2 = 0.89890.
    /// </summary>
    [Test]
    public void RigidBoxLeavingAHullsVertex_FallsFromWhereItLeft_WhenItLiesPastTheVertexsPlaneBesideTheHull()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.HalfSpace(new Vector3(1f, 0f, 0f), new Vector3(-5.7409916f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(new Vector3(-1f, 0f, 0f), new Vector3(5.7409916f, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(new Vector3(0f, 1f, 0f), new Vector3(0f, -5.7409916f, 0f)));
        scene.Add(ColliderDef.HalfSpace(new Vector3(0f, -1f, 0f), new Vector3(0f, 5.7409916f, 0f)));
        scene.Add(ColliderDef.ConvexHull(Wedge(1.7310032f, 0.519301f), new Vector3(2.0298507f, -5.7409916f, 0f), Quaternion.Identity));
        scene.Add(ColliderDef.ConvexHull(Wedge(2.8009841f, 0.84029526f), new Vector3(-1.0277706f, -5.7409916f, 0f), Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(0f, 2.1575012f, 0f), new Vector3(0.8611488f, 0.8726308f, 1f), new Quaternion(0f, 0f, 0.07827188f, 0.996932f)));
        scene.Add(ColliderDef.ConvexHull(Diamond(1.1358522f, 0.74841404f, new Vector3(0.5679261f, 0.37420702f, 0.5f)), new Vector3(-4.4194156E-30f, 0f, 0f), new Quaternion(0f, 0f, 0.03154178f, 0.9995024f)));
        ColliderId hullB = scene.Add(ColliderDef.ConvexHull(Diamond(1.0525151f, 1.0930759f, new Vector3(0.5262576f, 0.54653794f, 0.5f)), new Vector3(1.9456592f, 0.95683193f, 0f), new Quaternion(-0f, -0f, -0f, 1f)));
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.2921949f, 0.36027607f, 0.08888273f)),
            Position = new Vector3(0f, 4.5784027E-06f, 0f),
            Velocity = new Vector3(-9.929258f, 0f, 0f),
            Orientation = new Quaternion(-0f, -0f, -9.84784E-15f, 1f),
            Style = new CartoonStyle(0.5f, 1f, 1f, 0f, 1f, 0.5f),
        });

        CartoonWorld world = scene.World;
        // The soak world's steps: one 1/240 s, a hitch of 0.33160827 s, then 1/240 s again.
        float[] steps = { 1f / 240f, 0.33160827f, 1f / 240f, 1f / 240f, 1f / 240f, 1f / 240f, 1f / 240f, 1f / 240f, 1f / 240f, 1f / 240f, 1f / 240f, 1f / 240f };
        double takeOff = double.NaN;
        Vector3 atHitchEnd = default;
        bool liftedAtHitchEnd = true;
        BodyMode modeAtHitchEnd = BodyMode.Collision;
        double minGap = double.PositiveInfinity;
        int worst = -1;
        for (int k = 0; k < steps.Length; k++)
        {
            world.Step(steps[k]);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Body == body && e.Kind == CartoonEventKind.TakeOff && e.Collider == hullB && double.IsNaN(takeOff))
                {
                    takeOff = e.Time;
                }
            }

            if (k == 1)
            {
                atHitchEnd = world.GetPose(body).Center;
                liftedAtHitchEnd = world.IsLifted(body);
                modeAtHitchEnd = world.GetMode(body);
            }

            double gap = scene.MinGap(body, out int which);
            if (k >= 1 && gap < minGap)
            {
                minGap = gap;
                worst = which;
            }
        }

        TestContext.Out.WriteLine($"take-off from hull B at {takeOff:F6} s; at the hitch's end ({modeAtHitchEnd}, lifted {liftedAtHitchEnd}) {atHitchEnd}; min gap {minGap:E3} m (collider {worst})");
        Assert.That(takeOff, Is.EqualTo(0.27142).Within(1e-5), "the collision on hull B's vertex ends in a take-off");
        // Before: (0.3672, 0.8624), 0.228 m along the lift and back out of hull A and the box.
        Assert.That(atHitchEnd.X, Is.EqualTo(0.56838f).Within(1e-4f), "x at the hitch's end: ballistic from the take-off");
        Assert.That(atHitchEnd.Y, Is.EqualTo(0.89890f).Within(1e-4f), "y at the hitch's end: ballistic from the take-off");
        // Before: 5.4 cm into hull A at the hitch's end, 0.32 mm ten steps later.
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-1e-4), "deepest into any collider");
        Assert.That(modeAtHitchEnd, Is.EqualTo(BodyMode.FreeSpace), "falling at the hitch's end");
        Assert.That(liftedAtHitchEnd, Is.False, "not held out of the vertex's plane");
    }

    /// <summary>A floor wedge: a right triangle of the given half-width and height, its upright side on the left.</summary>
    private static Vector3[] Wedge(float half, float height) => new[]
    {
        new Vector3(-half, 0f, -1f), new Vector3(half, 0f, -1f), new Vector3(-half, 0f, 1f), new Vector3(half, 0f, 1f),
        new Vector3(-half, height, -1f), new Vector3(-half, height, 1f),
    };

    /// <summary>A diamond of the given half-width and half-height with apexes at z = +-1 and one more point (the generator's).</summary>
    private static Vector3[] Diamond(float halfWidth, float halfHeight, Vector3 extra) => new[]
    {
        new Vector3(halfWidth, 0f, 0f), new Vector3(-halfWidth, 0f, 0f), new Vector3(0f, halfHeight, 0f), new Vector3(0f, -halfHeight, 0f),
        new Vector3(0f, 0f, 1f), new Vector3(0f, 0f, -1f), extra,
    };
}
