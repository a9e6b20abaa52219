using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A collision on a hull's ridge (docs/reliability.md, `62_ELNsX_7z2`): its contact plane passes through a point of the
/// ridge with a normal between the two faces' normals, so the hull lies wholly under it and a body held on that plane
/// touches the hull without entering either face. The distance that measures it must read that touch as a touch: a
/// cylinder's rim along the ridge makes the Minkowski difference an edge, and the expanding polytope's float face
/// normal on that sliver read the touching pose 0.1 mm deep.
/// </summary>
public class RidgeContactTests
{
    private const float L = 1.8384615f;

    // The soak world's floor wedge (brought to the origin): a 3.68 m square base, and two top points over its x = -L side
    // at different heights, so the top is two faces meeting in the ridge from A = (-L, 2.382, -L) to C = (L, 0, L).
    private static readonly Vector3[] Wedge =
    {
        new(-L, 0f, -L), new(L, 0f, -L), new(-L, 0f, L), new(L, 0f, L), new(-L, 2.3824623f, -L), new(-L, 0.4934139f, L),
    };

    [Test]
    public void CylinderInASlowCollisionOnAHullsRidge_TouchesWithoutEnteringEitherFace()
    {
        // Soak world 62_ELNsX_7z2 cut down to its failing body and the wedge under it (3D, brought to the origin, taken
        // 0.25 s in, 6 mm above the ridge): a cylinder (r = 0.297 m, half length 0.171 m, s_min 1) meets the ridge at
        // 8 cm/s and turns about the contact point for 1.1 s, then meets it again at 3.5 mm/s. Before, it read up to
        // 0.12 mm inside the wedge at single 60 Hz samples (the soak world's 0.096 mm at 0.333 s, 0.119 mm at 0.400 s,
        // 0.131 mm at 1.475 s).
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f) });
        ColliderId wedge = world.AddCollider(ColliderDef.ConvexHull(Wedge, new Vector3(0f, -3.676923f, 0f), Quaternion.Identity));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.2965216f, 0.17142858f),
            Position = new Vector3(0.09160654f, -2.2231965f, 0.14096679f),
            Velocity = new Vector3(0.43540934f, -0.14705062f, 0.30384666f),
            Orientation = new Quaternion(-0.22654112f, -0.20709793f, 0.7039598f, 0.64049214f),
            Style = new CartoonStyle(1f, 1.560606f, 1f, 0.27632928f, 18f, 0.29069766f).WithFriction(0.05263158f),
        });

        // By hand: the faces beside the ridge. Face 1 holds D = (L, 0, -L), C and A, so it holds the z axis and
        // A - D = (-2L, 2.3825, 0): n1 = (2.3825, 2L, 0) / 4.3813 = (0.54378, 0.83923, 0). Face 2 holds A,
        // B = (-L, 0.4934, L) and C: (B - A) x (C - A) = (0, -1.8890, 2L) x (2L, -2.3825, 2L) = (2L * 0.4934, 4L^2,
        // 2L * 1.8890) = (1.8143, 13.5198, 6.9459), / 15.3076: n2 = (0.11852, 0.88321, 0.45376), 36.3 degrees from n1.
        // The ridge runs from A along C - A = (2L, -2.3825, 2L).
        var n1 = new Vector3(0.5437784f, 0.8392289f, 0f);
        var n2 = new Vector3(0.1185197f, 0.8832093f, 0.4537558f);
        var ridgeA = new Vector3(-L, 2.3824623f - 3.676923f, -L);
        var ridge = Vector3.Normalize(new Vector3(2f * L, -2.3824623f, 2f * L));

        int impacts = 0, samples = 0;
        float deepest = 0f, deepestOnPlane = 0f;
        Vector3 normal = Vector3.Zero, point = Vector3.Zero;
        for (int k = 0; k < 120; k++)
        {
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact && e.Collider == wedge)
                {
                    impacts++;
                    normal = e.Normal;
                    point = e.Point;
                    // The contact is on the ridge (its offset from A lies along the ridge) and its normal between the
                    // faces' normals (n = a n1 + b n2 with a, b > 0 and nothing along the ridge): the wedge lies under
                    // the plane through it.
                    Vector3 off = point - ridgeA;
                    Assert.That((off - Vector3.Dot(off, ridge) * ridge).Length(), Is.LessThan(1e-5f), $"the impact at {e.Time} is on the ridge");
                    Assert.That(Vector3.Dot(normal, ridge), Is.EqualTo(0f).Within(1e-5f), $"the normal at {e.Time} is across the ridge");
                    Vector3 across = Vector3.Cross(ridge, n1);
                    float b = Vector3.Dot(normal, across) / Vector3.Dot(n2, across);
                    float a = Vector3.Dot(normal - b * n2, n1);
                    Assert.That(a > 0.1f && b > 0.1f, Is.True, $"the normal at {e.Time} lies between the faces' (a = {a}, b = {b})");
                }
            }

            if (world.GetMode(body) != BodyMode.Collision)
            {
                continue;
            }

            samples++;
            deepest = MathF.Min(deepest, world.SignedDistance(body, wedge, out _));
            // The body's lowest point along the contact normal, measured from the contact point: the collision pose holds
            // it on that plane.
            deepestOnPlane = MathF.Min(deepestOnPlane, LowestAlong(world, body, normal) - Vector3.Dot(point, normal));
        }

        Assert.That(impacts, Is.GreaterThanOrEqualTo(2), "it meets the ridge twice, as in the soak world");
        Assert.That(samples, Is.GreaterThan(60), "samples in collision on the ridge");
        Assert.Multiple(() =>
        {
            Assert.That(deepestOnPlane, Is.GreaterThan(-1e-5f), "the pose's depth in its own contact plane (m)");
            // Before: -1.3e-4 m (the expanding polytope's sliver normal).
            Assert.That(deepest, Is.GreaterThan(-1e-6f), "the deepest the wedge reads the body (m)");
        });
    }

    private static float LowestAlong(CartoonWorld world, BodyId body, Vector3 n)
    {
        // The cylinder's exact support: its centre, less the half length times |axis . n| along its axis, less the
        // radius across it (the axis is local x, stretched by s; the radius by 1/sqrt(s) in volume mode).
        BodyPose pose = world.GetPose(body);
        float s = pose.Stretch;
        Vector3 axis = Vector3.Transform(Vector3.UnitX, pose.Orientation);
        float h = 0.17142858f * s, r = 0.2965216f / MathF.Sqrt(s);
        float along = Vector3.Dot(axis, n);
        float across = MathF.Sqrt(MathF.Max(0f, 1f - along * along));
        return Vector3.Dot(pose.Center, n) - h * MathF.Abs(along) - r * across;
    }
}
