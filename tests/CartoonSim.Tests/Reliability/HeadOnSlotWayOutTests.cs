using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Tests.Properties;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>4CqrmP8ugI31</c>, cut down to the two colliders the body meets: a planar cylinder thrown left at
/// 6.2 m/s meets a thin turned box's upper face, leaves it, and squashes against a diamond hull's lower-left face, which
/// faces that box face head-on (cosine -0.9993): a slot narrower than the cylinder, the box face queued. Stretching back
/// out past the box's upper end its flat end meets the box's corner; the way out of the box there, along the cylinder's
/// axis (no face of the box), read 96.7 % of the queued face plane's depth, so the plane stood, and the push out of a
/// plane facing the static primary head-on is nil: 1.49 cm in the box at t = 0.507 s, not squeezed.
/// </summary>
public class HeadOnSlotWayOutTests
{
    [Test]
    public void CylinderSquashingInAHeadOnSlot_StaysOutOfTheBox_WhenItStretchesBackOutOverTheBoxsCorner()
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        // The soak world's thin box, turned 47.3 degrees (its upper face's normal (0.678, 0.735)), and its diamond above.
        ColliderId box = scene.Add(ColliderDef.Box(new Vector3(0f, -0.6439028f, 0f), new Vector3(0.03476992f, 0.43283778f, 1f), new Quaternion(0f, 0f, 0.4014268f, 0.9158911f)));
        ColliderId hull = scene.Add(ColliderDef.ConvexHull(new[]
        {
            new Vector3(0.39828676f, 0f, 0f), new Vector3(-0.39828676f, 0f, 0f), new Vector3(0f, 0.33983526f, 0f),
            new Vector3(0f, -0.33983526f, 0f), new Vector3(0f, 0f, 1f), new Vector3(0f, 0f, -1f),
            new Vector3(0.19914338f, 0.16991763f, 0.5f),
        }, new Vector3(0f, 0.14446564f, 0f), Quaternion.Identity));
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.18533249f, 0.07317073f),
            Position = Vector3.Zero,
            Velocity = new Vector3(-6.2f, 0f, 0f),
            Orientation = new Quaternion(0f, 0f, 0.005106743f, 0.99998695f),
            Style = new CartoonStyle(0.3f, 2.5f, 0.25f, 0.2f, 0.5f, 0.8f),
        });

        float worst = float.PositiveInfinity;
        double worstAt = 0;
        int squeezed = 0, colliding = 0;
        Span<float> gaps = stackalloc float[2];
        Span<Vector3> normals = stackalloc Vector3[2];
        for (int k = 0; k < 90; k++)
        {
            scene.World.Step(1f / 144f);
            gaps[0] = scene.World.SignedDistance(body, box, out normals[0]);
            gaps[1] = scene.World.SignedDistance(body, hull, out normals[1]);
            if (scene.World.GetMode(body) != BodyMode.Collision)
            {
                continue;
            }

            colliding++;
            if (WorldRun.Squeezed(gaps, normals))
            {
                // Wider than the slot between the face and the diamond: the harness's exemption, not what is checked.
                squeezed++;
                continue;
            }

            if (gaps[0] < worst)
            {
                worst = gaps[0];
                worstAt = scene.World.Time;
            }
        }

        TestContext.Out.WriteLine($"colliding {colliding} squeezed {squeezed} deepest in the box {worst:E4} m at t = {worstAt:F4} s");
        Assert.That(colliding, Is.GreaterThanOrEqualTo(30), "the squash in the slot is what is checked");
        Assert.That(worst, Is.GreaterThan(-WorldRun.PenetrationTolerance), "depth in the box where the body fits the slot");
    }
}
