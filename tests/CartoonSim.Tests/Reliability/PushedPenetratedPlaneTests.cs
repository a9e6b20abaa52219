using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Tests.Properties;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>42TFCrakHf41</c>: a disc-like 11-sided cylinder (a 0.51 x 0.08 m plank in the plane) dropped between a
/// box's right face and a diamond hung over a tilted box floor, in a closed room of box walls, is in one long collision
/// with the box's face as primary, standing on the floor, the floor pending and then the diamond's bottom vertex queued.
/// The collision pose keeps the centre at its impact height, 0.2155 m in the floor, so each pose is pushed 0.2155 m up;
/// the diamond was measured at that unpushed pose, 0.2 m below where the push leaves the body, where its closest feature
/// flips with the turn between its lower right face and its bottom vertex. The vertex plane faced the floor's and the
/// push served the floor alone, straight up 9.6 cm into the diamond's lower right face (t = 1.582 s). Measured again
/// where that push leaves the body, the diamond bounds the push by that face: 0.10 m right and 0.216 m up clears both.
/// </summary>
public class PushedPenetratedPlaneTests
{
    [TestCase(0f)]
    [TestCase(515.1515f)]
    public void PlankStandingUnderADiamond_StaysOutOfIt_WhenItsPushOutOfTheFloorIsLong(float up)
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        Vector3 o = new(0f, up, 0f);
        var walls = new Vector3(0.16666667f, 2.6045473f, 1f);
        var floors = new Vector3(2.6045473f, 0.16666667f, 1f);
        scene.Add(ColliderDef.Box(new Vector3(-2.4378808f, 0f, 0f) + o, walls, Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(2.4378808f, 0f, 0f) + o, walls, Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(0f, -2.4378808f, 0f) + o, floors, Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(0f, 2.4378808f, 0f) + o, floors, Quaternion.Identity));
        // The box: its right face at x = -0.1514, 0.66 m tall.
        ColliderId box = scene.Add(ColliderDef.Box(new Vector3(-0.28390175f, 0.15115772f, 0f) + o, new Vector3(0.13248748f, 0.3322667f, 1f), Quaternion.Identity));
        // The diamond, 0.30 x 0.78 m, its bottom vertex at (0, 0.2916); its lower faces' normals (+-0.933, -0.360).
        ColliderId diamond = scene.Add(ColliderDef.ConvexHull(new[]
        {
            new Vector3(0.15141428f, 0f, 0f), new Vector3(-0.15141428f, 0f, 0f), new Vector3(0f, 0.39238784f, 0f),
            new Vector3(0f, -0.39238784f, 0f), new Vector3(0f, 0f, 1f), new Vector3(0f, 0f, -1f), new Vector3(0.07570714f, 0.19619392f, 0.5f),
        }, new Vector3(9.5322854E-11f, 0.6839588f, 0f) + o, Quaternion.Identity));
        // The floor: a box turned 89.54 degrees, its top at y = 0.016.
        ColliderId floor = scene.Add(ColliderDef.Box(new Vector3(0f, -0.41930106f, 0f) + o, new Vector3(0.4355583f, 0.43557528f, 1f), new Quaternion(0f, 0f, -0.7042377f, 0.7099643f)));
        ColliderId[] near = { box, diamond, floor };
        // Created across the floor's top and the box's face, thrown down at 6.6 m/s.
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.25367084f, 0.03877158f, 11),
            Position = new Vector3(-0.012994102f, 0f, 0f) + o,
            Velocity = new Vector3(0f, -6.6286464f, 0f),
            Style = new CartoonStyle(0.8f, 1.2f, 0.85f, 0.05f, 3f, 0.3f),
        });

        float worst = float.PositiveInfinity;
        double worstAt = 0;
        int colliding = 0;
        // The soak world's steps: 1/60 s, the 26th 0.4657 s; 68 steps reach t = 1.582 s.
        for (int k = 0; k < 68; k++)
        {
            scene.World.Step(k == 25 ? 0.46571255f : 1f / 60f);
            if (scene.World.GetMode(body) != BodyMode.Collision || scene.World.Time < 1.5)
            {
                continue;
            }

            colliding++;
            foreach (ColliderId c in near)
            {
                float d = scene.World.SignedDistance(body, c, out _);
                if (d < worst)
                {
                    worst = d;
                    worstAt = scene.World.Time;
                }
            }
        }

        Assert.That(colliding, Is.EqualTo(5), "the long collision under the diamond is what is checked");
        // Before: 9.6 cm in the diamond at t = 1.582 s.
        Assert.That(worst, Is.GreaterThan(-WorldRun.PenetrationTolerance), $"deepest in any collider (at t = {worstAt:F4} s)");
    }
}
