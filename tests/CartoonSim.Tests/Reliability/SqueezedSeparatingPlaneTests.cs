using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Tests.Properties;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>26mddCaF6Pc2</c>, at the origin: a cylinder lying on its side (<c>s_min</c> 0.134, restitution 0) lands
/// on a floor wedge's slope (n = (0.148, 0.989)) and squashes to a plank 2.3 m long, turning about the contact point, with
/// the floor and both walls of a 4 m room queued, then a hanging diamond's bottom vertex. The collision pose is in the
/// diamond's queued plane (the vertex's, none of its faces) but clear of the diamond, so that plane is read as the
/// diamond's separating plane at the body's own pose, normal (1, 0.016), 0.53 m clear, which reaches past the diamond
/// below its vertex. The push along the slope out of the floor ran the plank's upper face under the vertex,
/// into the diamond, and that separating plane, facing the right wall, then bounded the push: the body did not fit
/// between the two, and the overlap the two shared left it 8.5 cm in the right wall (6.75 cm at t = 1.167 s) while
/// 0.21 m clear of the diamond. The diamond's way out where the push leaves the body (down the plank's axis) bounds
/// the push instead: it squeezes the body against nothing.
/// </summary>
public class SqueezedSeparatingPlaneTests
{
    [Test]
    public void SquashedPlankOnASlope_StaysOutOfTheWall_WhenItsPushRunsUnderAHangingVertex()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        ColliderId left = scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-2f, 0f, 0f)));
        ColliderId right = scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(2f, 0f, 0f)));
        ColliderId floor = scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -2f, 0f)));
        // The wedge: 1.35 m long, its upright face 0.20 m tall at x = -0.325, sloping down to the right.
        ColliderId slope = scene.Add(ColliderDef.ConvexHull(new[]
        {
            new Vector3(-0.6727582f, 0f, -1f), new Vector3(0.6727582f, 0f, -1f), new Vector3(-0.6727582f, 0f, 1f),
            new Vector3(0.6727582f, 0f, 1f), new Vector3(-0.6727582f, 0.20182748f, -1f), new Vector3(-0.6727582f, 0.20182748f, 1f),
        }, new Vector3(0.34776306f, -2f, 0f), Quaternion.Identity));
        // The diamond, 0.38 x 0.33 m, its bottom vertex at (0, -1.015).
        ColliderId diamond = scene.Add(ColliderDef.ConvexHull(new[]
        {
            new Vector3(0.18873982f, 0f, 0f), new Vector3(-0.18873982f, 0f, 0f), new Vector3(0f, 0.16410257f, 0f),
            new Vector3(0f, -0.16410257f, 0f), new Vector3(0f, 0f, 1f), new Vector3(0f, 0f, -1f), new Vector3(0.09436991f, 0.082051285f, 0.5f),
        }, new Vector3(0f, -0.85054415f, 0f), Quaternion.Identity));
        ColliderId[] colliders = { left, right, floor, slope, diamond };
        // The soak world's body as it woke lying on its side, set 1.92 m above the floor over the slope.
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.27586207f, 0.3888889f),
            Position = new Vector3(0.8335521f, 0f, 0f),
            Velocity = new Vector3(0f, 0.024360916f, 0f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f),
            Style = new CartoonStyle(9.295E-25f, 1f, 0.13402061f, 1.83E-13f, 1f, 0.6f),
        });

        float worst = float.PositiveInfinity;
        double worstAt = 0;
        int colliding = 0, queued = 0;
        // 1.33 s: the landing (0.56 s), the floor, both walls and the diamond queued (0.64, 0.73 and 0.97 s), the push
        // under the vertex (1.16 s), and the plank standing up against the right wall.
        for (int k = 0; k < 80; k++)
        {
            scene.World.Step(1f / 60f);
            if (scene.World.GetMode(body) != BodyMode.Collision)
            {
                continue;
            }

            colliding++;
            queued = Math.Max(queued, scene.World.GetPendingContactCount(body));
            foreach (ColliderId c in colliders)
            {
                float d = scene.World.SignedDistance(body, c, out _);
                if (d < worst)
                {
                    worst = d;
                    worstAt = scene.World.Time;
                }
            }
        }

        Assert.That(colliding, Is.EqualTo(47), "the long collision on the slope is what is checked");
        Assert.That(queued, Is.EqualTo(4), "the floor, both walls and the diamond are queued");
        // Before: 6.75 cm in the right wall at t = 1.167 s (the push at its end 8.5 cm), 2.6 cm at 1.183 s.
        Assert.That(worst, Is.GreaterThan(-WorldRun.PenetrationTolerance), $"deepest in any collider (at t = {worstAt:F4} s)");
    }
}
