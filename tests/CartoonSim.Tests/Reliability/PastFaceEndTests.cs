using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Tests.Properties;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>6YhO9_4uihQ1</c>: a pending contact with a box or hull is kept as the plane it presented when queued, and
/// a face's plane reaches past the face's end. A frictionless diamond hull body (s_min 0.167, restitution 0) bounces off
/// the top of a 0.35 m floor wedge and lands on the floor at 3.6 m/s, sliding at 4 m/s towards the left wall; squashing
/// flat it reaches the wall (queued, normal (1, 0, 0)) and the wedge's upright left face (queued, normal (-1, 0, 0)),
/// 2.91 m apart, and grows 4.3 m wide between them (squeezed). Un-squashing, its right end rose over the wedge's top
/// corner, clear of the wedge, but the upright face's plane, clear and so a bound on the push out of the wall, still held
/// it; the two facing planes shared the overlap and kept the centre midway, 0.54 m into the wall at t = 1.167 s. A clear
/// face plane the body now meets past the face's end (the collider's closest point is not on that face) bounds the push
/// as a corner's plane does: not the first push, and the collider itself, where that push leaves the body, the second.
/// </summary>
public class PastFaceEndTests
{
    private static Scene Room(out BodyId body)
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        // A closed 9.63 m room of half-spaces, a wedge on the floor (upright face at x = -1.905, 0.35 m tall, its top
        // sloping down to the right) and a box hanging in the middle.
        const float half = 4.8163266f;
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-half, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(half, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -half, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, half, 0f)));
        scene.Add(ColliderDef.ConvexHull(new[]
        {
            new Vector3(-1.1664745f, 0f, -1f), new Vector3(1.1664745f, 0f, -1f), new Vector3(-1.1664745f, 0f, 1f),
            new Vector3(1.1664745f, 0f, 1f), new Vector3(-1.1664745f, 0.34994236f, -1f), new Vector3(-1.1664745f, 0.34994236f, 1f),
        }, new Vector3(-0.73866415f, -half, 0f), Quaternion.Identity));
        scene.Add(ColliderDef.Box(new Vector3(0f, 2.7192807f, 0f), new Vector3(0.56886315f, 0.86799735f, 1f), Quaternion.Identity));
        var style = new CartoonStyle(0f, 1f, 0.16739678f, 9.347E-42f, 2.8333333f, 1f).WithFriction(0f);
        body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.ConvexHull(new[]
            {
                new Vector3(0f, 0f, 0.4f), new Vector3(0.23680961f, 0f, 0f), new Vector3(0f, 0.35714287f, 0f),
                new Vector3(0f, 0f, -0.4f), new Vector3(-0.23680961f, 0f, 0f), new Vector3(0f, -0.35714287f, 0f),
            }),
            Position = new Vector3(-2.0082278f, 0f, 0f),
            Orientation = new Quaternion(0f, 0f, 0.0078124204f, 0.9999695f),
            Style = style,
        });
        return scene;
    }

    [Test]
    public void SquashedBodyBetweenAWallAndALowWedge_LeavesTheWall_WhenItRisesOverTheWedgesTop()
    {
        Scene scene = Room(out BodyId body);
        Span<float> gaps = stackalloc float[6];
        Span<Vector3> normals = stackalloc Vector3[6];
        double worst = double.PositiveInfinity;
        int at = -1, squeezed = 0;
        bool queuedBoth = false;
        // 1.215 s: the fall (0.94 s), the bounce off the wedge's top, the landing on the floor (1.093 s) and the squash
        // towards the wall that follows.
        for (int k = 0; k < 175; k++)
        {
            scene.World.Step(1f / 144f);
            queuedBoth |= scene.World.GetPendingContactCount(body) == 2;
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

        TestContext.Out.WriteLine($"deepest {worst:F4} m at step {at}; squeezed after {squeezed} of 175 steps");
        Assert.That(queuedBoth, Is.True, "the wall and the wedge are both queued while the body squashes on the floor");
        Assert.That(worst, Is.GreaterThanOrEqualTo(-WorldRun.PenetrationTolerance), $"deepest penetration after a step where the body is not squeezed (step {at})");
    }
}
