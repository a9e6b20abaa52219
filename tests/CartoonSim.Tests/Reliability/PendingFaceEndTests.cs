using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Tests.Properties;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>8rSkpuhGvHB2</c>: a pending contact with a box or hull is kept as the plane it presented when queued,
/// and a face's plane reaches past the face's end. A diamond hull body (s_min 0.072) thrown at 13 m/s into a 0.41 m slot
/// between two boxes hits the lower box's corner at 9.4 m/s with the upper box's bottom face queued; squashing to
/// s = 0.2 it is five times as tall and pokes up through the upper box's end, and the push out of that face's plane (y
/// below 0.289 m) ran 1.9 m along its primary where 0.19 m sideways cleared the box: 0.21 m into the floor, its centre
/// 1.4 m from the contact. A penetrated plane facing the primary is now measured against its collider: where the body
/// is clear of it, or has a way out of it under 90 % of the plane's depth (not back through its far side), the
/// collider's own plane replaces it. (Later in this world, squashing against the upper box, the body was also held 0.16 m inside the lower
/// one by that box's top-face plane, facing the primary head-on, where a slant past its corner was the shorter way out.)
/// </summary>
public class PendingFaceEndTests
{
    private static Scene Slot(out BodyId body)
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        // A closed 4.68 m room of 0.29 m thick boxes, and the two boxes of the slot: the upper one spans
        // x in [-0.353, 0.301], y in [0.289, 0.562]; the lower one x in [-0.795, 0.158], y in [-1.198, -0.118].
        var wall = new Vector3(0.14597929f, 2.633422f, 1f);
        var floor = new Vector3(2.633422f, 0.14597929f, 1f);
        scene.Add(ColliderDef.Box(new Vector3(-2.4874425f, 0f, 0f), wall, Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(2.4874425f, 0f, 0f), wall, Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(0f, -2.4874425f, 0f), floor, Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(0f, 2.4874425f, 0f), floor, Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(-0.02601626f, 0.42548445f, 0f), new Vector3(0.32720542f, 0.13655427f, 1f), Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(-0.31865877f, -0.658015f, 0f), new Vector3(0.4764593f, 0.5400234f, 1f), Quaternion.Identity));
        // A diamond 0.31 m wide and 0.61 m tall created across the lower box's top (placement pushes it out to the right),
        // thrown left into the slot.
        var style = new CartoonStyle(0.2173913f, 1.4655173f, 0.072463766f, 0.36321664f, 3.7349398f, 0.033707865f).WithFriction(0f);
        body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.ConvexHull(new[]
            {
                new Vector3(0f, 0.30449936f, 0f), new Vector3(0f, 0f, 0.071428575f), new Vector3(0.15498458f, 0f, 0f),
                new Vector3(0f, -0.30449936f, 0f), new Vector3(0f, 0f, -0.071428575f), new Vector3(-0.15498458f, 0f, 0f),
            }),
            Position = new Vector3(0f, -0.10415743f, 0f),
            Velocity = new Vector3(-13.080564f, 0f, 0f),
            Style = style,
        });
        return scene;
    }

    [Test]
    public void HullBodyInASlot_StaysOutOfEveryBox_WhenItsSquashWidensItPastAQueuedFacesEnd()
    {
        Scene scene = Slot(out BodyId body);
        Span<float> gaps = stackalloc float[6];
        Span<Vector3> normals = stackalloc Vector3[6];
        double worst = double.PositiveInfinity;
        int at = -1, squeezed = 0;
        // 0.3 s: the corner hit (0.004-0.034 s) and the squash against the upper box that follows (0.19-0.33 s).
        for (int k = 0; k < 43; k++)
        {
            scene.World.Step(1f / 144f);
            for (int c = 0; c < 6; c++)
            {
                gaps[c] = scene.World.SignedDistance(body, scene.Colliders[c].Id, out normals[c]);
            }

            // Between two facing surfaces closer than its squashed width the body does not fit: the harness's rule.
            if (WorldRun.Squeezed(gaps, normals))
            {
                squeezed++;
                continue;
            }

            double gap = scene.MinGap(body);
            if (gap < worst)
            {
                (worst, at) = (gap, k);
            }
        }

        TestContext.Out.WriteLine($"deepest {worst:F4} m at step {at}; squeezed after {squeezed} of 43 steps");
        Assert.That(worst, Is.GreaterThanOrEqualTo(-WorldRun.PenetrationTolerance), $"deepest penetration after a step where the body is not squeezed (step {at})");
    }
}
