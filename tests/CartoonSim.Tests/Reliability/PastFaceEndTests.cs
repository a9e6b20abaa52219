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
/// Soak world <c>9lCcwkoz3Qx1</c>, the same reach penetrated: a face plane the body is inside of while clear of its
/// collider past the face's top is replaced by the collider's own plane.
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

    // Soak world 9lCcwkoz3Qx1 (3D, 70 km out; here about the origin as well), cut down to its one failing body: a thin
    // octahedron body (0.12 x 0.25 x 0.66 m, s_max 2.76, s_min 0.665, almost frictionless), stretched 2.6 times, flies
    // at 11.6 m/s down into a 0.43 m slot between the room's -z wall and a floor wedge's -z face (n = (0, 0, -1), a
    // face 8 cm tall where the body meets it: the wedge slopes down to nothing along +x). It bounces off the wall (the
    // wedge's face queued) and at t = 0.485 s lands on the floor, the wall and the face queued again. Squashing there it
    // rises over the face's top edge: clear of the wedge (1.0 cm, its closest point on the sloping top), yet 7.7 cm
    // inside the face's plane, which faced the wall's plane (8.2 cm deep): the two shared the overlap and the body lay
    // 8.0 cm in the wall at 0.500 s. A penetrated face plane the body is clear of its collider past (its closest point
    // on another face) is now measured against the collider: the push out of the wall runs along the floor and slot.
    [TestCase(0f, 0f)]
    [TestCase(-5167.2275f, -69958.6875f)]
    public void SquashedBodyBetweenAWallAndALowWedgeFace_LeavesTheWall_WhenItRisesOverTheFacesTop(float offsetX, float offsetZ)
    {
        var offset = new Vector3(offsetX, 0f, offsetZ);
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        const float half = 2.707098f;
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, offset + new Vector3(0f, -half, 0f)));
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitZ, offset + new Vector3(0f, 0f, -half)));
        // The wedge: a 2.7 m square on the floor, its top edge 0.69 to 0.91 m high along x = -0.297, sloping to the floor
        // at x = 2.41; its -z face (z = -2.28) is 0.43 m from the wall.
        scene.Add(ColliderDef.ConvexHull(
            [new(-1.353549f, 0f, -1.353549f), new(1.353549f, 0f, -1.353549f), new(-1.353549f, 0f, 1.353549f), new(1.353549f, 0f, 1.353549f), new(-1.353549f, 0.6911987f, -1.353549f), new(-1.353549f, 0.9090179f, 1.353549f)],
            offset + new Vector3(1.0565333f, -half, -0.928148f), Quaternion.Identity));
        // The body as it flew in the soak at t = 0.3833 s, 0.01 s before it meets the wall.
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.ConvexHull([new(0f, 0f, 0.33155903f), new(0.06071721f, 0f, 0f), new(0f, 0.12643678f, 0f), new(0f, 0f, -0.33155903f), new(-0.06071721f, 0f, 0f), new(0f, -0.12643678f, 0f)]),
            Position = offset + new Vector3(1.603589f, -2.4431288f, -2.483401f),
            Velocity = new Vector3(9.778742f, -3.2613554f, -5.3753347f),
            Orientation = new Quaternion(-0.2543405f, -0.095759094f, -0.9546726f, -0.121414155f),
            Style = new CartoonStyle(0.011363637f, 2.76f, 0.6646677f, 0.9316813f, 14.676056f, 1.2943702f).WithFriction(0.0007286f),
        });

        // 0.2 s at 60 Hz: the wall's collision, the landing (about 0.10 s in) and the slide that follows.
        Span<float> gaps = stackalloc float[3];
        Span<Vector3> normals = stackalloc Vector3[3];
        double worst = double.PositiveInfinity, at = 0.0;
        int worstCollider = -1, squeezed = 0;
        bool queuedBoth = false;
        for (int k = 0; k < 12; k++)
        {
            scene.World.Step(1f / 60f);
            queuedBoth |= scene.World.GetMode(body) == BodyMode.Collision && scene.World.GetPendingContactCount(body) == 2;
            for (int c = 0; c < 3; c++)
            {
                gaps[c] = scene.World.SignedDistance(body, scene.Colliders[c].Id, out normals[c]);
            }

            // Squashing on the wall it touches the wedge's face across the slot (0.43 m) too: the harness's squeezed rule.
            if (WorldRun.Squeezed(gaps, normals))
            {
                squeezed++;
                continue;
            }

            // The world's own exact distance (the public pose's float centre is millimetres coarse 70 km out).
            for (int c = 0; c < 3; c++)
            {
                if (gaps[c] < worst)
                {
                    (worst, at, worstCollider) = (gaps[c], scene.World.Time, c);
                }
            }
        }

        Assert.That(queuedBoth, Is.True, "the wall and the wedge's face are both queued while the body squashes on the floor");
        Assert.That(worst, Is.GreaterThanOrEqualTo(-WorldRun.PenetrationTolerance), $"deepest {worst:F4} m in collider {worstCollider} at t = {at:F4} s (from t = 0 here: the soak's 0.3833 s); squeezed after {squeezed} of 12 steps");
    }
}
