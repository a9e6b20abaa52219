using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A slide that ends at rest as it starts rests touching its collider: rounding up from the squash keeps the body's
/// lowest point along the rest normal on that normal's plane, and where the normal is a vertex's (anywhere in its cone,
/// no face's) that plane touches the collider only at the vertex, so the body is lowered along the normal onto it.
/// </summary>
public class VertexRestTouchTests
{
    // Soak world 8-oK8K_d0AV1, cut down to its one failing body, 8.5 km out as it was (at the origin the bounce goes elsewhere; planar, a closed 8 m box of box walls):
    // a sphere (r 0.365 m, s_min 0.167, restitution 0) created over a small box beside a diamond hull (a box turned 58.6 degrees above them) turned 19.9 degrees
    // bounces off the box onto the diamond's top vertex, where the contact normal is (0.146, 0.989), inside the vertex's
    // cone between its faces' normals (0.444, 0.896) and (-0.915, 0.403). It squashes flat about the vertex to s = 0.27
    // and, in one 0.31 s step, its collision ends in a slide too slow to run: it rests. Rounded up with its lowest point
    // on the plane of (0.146, 0.989) through the vertex, it hung 2.38 cm above the diamond's upper-right face beside the
    // vertex (RestSupported); now it is lowered along that normal until it touches the face.
    [Test]
    public void SphereSquashedOnAHullVertex_RestsTouchingTheHull_WhenItsSlideEndsAsItStarts()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        // The soak world's offset.
        var o = new Vector3(8498.764f, -182.69394f, 0f);
        const float Wall = 4.1060605f, Thin = 0.10606061f, Long = 4.212121f;
        world.AddCollider(ColliderDef.Box(o + new Vector3(-Wall, 0f, 0f), new Vector3(Thin, Long, 1f), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(o + new Vector3(Wall, 0f, 0f), new Vector3(Thin, Long, 1f), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(o + new Vector3(0f, -Wall, 0f), new Vector3(Long, Thin, 1f), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(o + new Vector3(0f, Wall, 0f), new Vector3(Long, Thin, 1f), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(o + new Vector3(0.0952381f, 0f, 0f), new Vector3(0.047598768f, 0.11158224f, 1f), Quaternion.Identity));
        world.AddCollider(ColliderDef.Box(o + new Vector3(-0.7729992f, 0.85797906f, 0f), new Vector3(0.5812313f, 0.14500923f, 1f), new Quaternion(0f, 0f, 0.48974043f, 0.8718683f)));
        ColliderId diamond = world.AddCollider(ColliderDef.ConvexHull(
            [new(0.67945206f, 0f, 0f), new(-0.67945206f, 0f, 0f), new(0f, 0.7111111f, 0f), new(0f, -0.7111111f, 0f), new(0f, 0f, 1f), new(0f, 0f, -1f), new(0.33972603f, 0.35555556f, 0.5f)],
            o, new Quaternion(0f, 0f, 0.17309667f, 0.9849048f)));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Sphere(0.36507937f),
            Position = o + new Vector3(-0.08777778f, 0f, 0f),
            Velocity = new Vector3(-7.382256f, 0f, 0f),
            Style = new CartoonStyle(0f, 2.1538463f, 0.16666667f, 0.86697567f, 16.499678f, 0f).WithFriction(0.47729373f),
        });

        // The soak's steps: 32 of 1/240 s, then a 0.3116 s hitch (the collision ends inside it), then 1/240 s again.
        for (int k = 0; k < 40; k++)
        {
            world.Step(k == 32 ? 0.3115819f : 1f / 240f);
        }

        Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.Rest));
        Assert.That(world.SupportOf(body), Is.EqualTo(diamond));
        // Touching: within the contact slack, neither hanging (2.38 cm before) nor sunk beyond the penetration bound.
        float gap = world.SignedDistance(body, diamond, out Vector3 normal);
        Assert.That(gap, Is.InRange(-1e-4f, 1e-4f));
        // On the face beside the vertex: its normal is the diamond's (0.723, 0.690) face normal turned by 19.9 degrees.
        Assert.That(normal.X, Is.EqualTo(0.4441f).Within(1e-3f));
        Assert.That(normal.Y, Is.EqualTo(0.8960f).Within(1e-3f));
    }
}
