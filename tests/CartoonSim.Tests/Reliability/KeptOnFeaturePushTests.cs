using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Tests.Properties;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>aDVulqt4Htd2</c>, at the origin: a sphere (<c>s_min</c> 0.18, squash rate 17.5, restitution 0) slides
/// down a diamond's 39.5 degree face into another diamond's vertex and squashes on it to a plank 3 m long, turning
/// about the vertex, with the floor and a third, turned diamond queued. The push out of the floor left the body 5.9 cm
/// clear of the turned diamond (its plane left out of the pushes), and the push kept on the vertex, turned about it,
/// carried it 0.19 m into that diamond at t = 1.133 s, 0.29 m at 1.167 s: that push was never measured against it.
/// At t = 1.300 s the push kept on the vertex turned it clear of the turned diamond but left it in that diamond's vertex
/// plane, squeezed against the slope's face, and the overlap the two shared held it 0.133 m in the slope.
/// </summary>
public class KeptOnFeaturePushTests
{
    [Test]
    public void SquashedBallTurningAboutAVertex_StaysOutOfTheTurnedDiamond_WhenThePushKeptOnTheVertexWouldCarryItIn()
    {
        Scene scene = SoakWorld(out BodyId body, out ColliderId[] colliders);
        float worst = float.PositiveInfinity;
        double worstAt = 0;
        int colliding = 0, queued = 0, squeezed = 0;
        Span<float> gaps = stackalloc float[4];
        Span<Vector3> normals = stackalloc Vector3[4];
        // To rest on the slope (t = 1.490 s).
        for (int k = 0; k < 47; k++)
        {
            scene.World.Step(1f / 30f);
            if (scene.World.GetMode(body) != BodyMode.Collision)
            {
                continue;
            }

            colliding++;
            queued = Math.Max(queued, scene.World.GetPendingContactCount(body));
            for (int c = 0; c < colliders.Length; c++)
            {
                gaps[c] = scene.World.SignedDistance(body, colliders[c], out normals[c]);
            }

            if (WorldRun.Squeezed(gaps, normals))
            {
                // Wider than the room between two facing surfaces: the harness's exemption, not what is checked.
                squeezed++;
                continue;
            }

            float d = gaps[3];
            if (d < worst)
            {
                worst = d;
                worstAt = scene.World.Time;
            }
        }

        TestContext.Out.WriteLine($"colliding {colliding} queued {queued} squeezed {squeezed} deepest in the turned diamond {worst:E4} m at t = {worstAt:F4} s");
        Assert.That(colliding, Is.GreaterThanOrEqualTo(15), "the squash on the vertex is what is checked");
        Assert.That(queued, Is.EqualTo(3), "the slope, the floor and the turned diamond are queued");
        Assert.That(worst, Is.GreaterThan(-1e-4f), "depth in the turned diamond");
    }

    [Test]
    public void SquashedBallTurningAboutAVertex_StaysOutOfEveryCollider_OverItsCollision()
    {
        // To rest on the slope (t = 1.490 s), every step, squeezed or not: the plank touches the slope and the turned
        // diamond at once on three steps but lies in neither. At 1.300 s the push kept on the vertex turned it 0.132 m
        // clear of the turned diamond, still inside that diamond's vertex plane, squeezed against the slope's face 174
        // degrees from it: the overlap the two shared left it 0.133 m in the slope's diamond (docs/reliability.md).
        Scene scene = SoakWorld(out BodyId body, out ColliderId[] colliders);
        float worst = float.PositiveInfinity;
        double worstAt = 0;
        for (int k = 0; k < 47; k++)
        {
            scene.World.Step(1f / 30f);
            for (int c = 0; c < colliders.Length; c++)
            {
                float gap = scene.World.SignedDistance(body, colliders[c], out _);
                if (gap < worst)
                {
                    worst = gap;
                    worstAt = scene.World.Time;
                }
            }
        }

        TestContext.Out.WriteLine($"deepest {worst:E4} m at t = {worstAt:F4} s, {scene.World.GetMode(body)}");
        Assert.That(scene.World.GetMode(body), Is.EqualTo(BodyMode.Rest), "the collision runs to its end");
        Assert.That(worst, Is.GreaterThan(-1e-4f), "depth in any collider");
    }

    [Test]
    public void SquashedBallTurningAboutAVertex_StaysOnTheVertexOutOfTheSlope_WhenThePushKeptOnItTurnsItClearOfTheTurnedDiamond()
    {
        // t = 1.300 s (the 39th step): unpushed, the plank lies 0.294 m in the slope's face plane and 0.066 m in the
        // turned diamond's vertex plane, normals 174 degrees apart. The pushes shared that overlap, and the push kept on
        // the top diamond's vertex turned the plank 0.132 m clear of the turned diamond, 0.133 m in the slope. Found again
        // with the turned diamond's separating plane there, the pushes clear the slope and keep the plank on the vertex.
        Scene scene = SoakWorld(out BodyId body, out ColliderId[] colliders);
        for (int k = 0; k < 39; k++)
        {
            scene.World.Step(1f / 30f);
        }

        Assert.That(scene.World.Time, Is.EqualTo(1.3).Within(1e-6));
        Assert.That(scene.World.GetMode(body), Is.EqualTo(BodyMode.Collision));
        Assert.That(scene.World.GetPendingContactCount(body), Is.EqualTo(3), "the slope, the floor and the turned diamond are queued");
        float vertex = scene.World.SignedDistance(body, colliders[1], out _);
        float slope = scene.World.SignedDistance(body, colliders[2], out _);
        float turned = scene.World.SignedDistance(body, colliders[3], out _);
        TestContext.Out.WriteLine($"vertex {vertex:E4} slope {slope:E4} turned diamond {turned:E4} m");
        Assert.That(vertex, Is.InRange(-1e-4f, 1e-4f), "on the top diamond's vertex");
        Assert.That(slope, Is.GreaterThan(0f), "out of the slope's diamond");
        Assert.That(turned, Is.InRange(-1e-4f, 1e-4f), "touching the turned diamond");
    }

    private static Scene SoakWorld(out BodyId body, out ColliderId[] colliders)
    {
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        colliders = new[]
        {
            scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -2.0019503f, 0f))),
            scene.Add(Diamond(0.4804681f, 0.41602057f, new Vector3(0f, 0.45380694f, 0f), Quaternion.Identity)),
            scene.Add(Diamond(0.3893495f, 0.32031205f, new Vector3(1.0973856f, 0f, 0f), Quaternion.Identity)),
            // Turned 47 degrees clockwise.
            scene.Add(Diamond(0.4649691f, 0.28414777f, Vector3.Zero, new Quaternion(0f, 0f, -0.39924812f, 0.91684294f))),
        };
        body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Sphere(0.26923078f),
            Position = new Vector3(0.65065014f, 1.1655699f, 0f),
            Velocity = new Vector3(0f, 2.9484152e-5f, 0f),
            Style = new CartoonStyle(3.788e-23f, 1f, 0.17948718f, 0f, 17.5f, 3.2390002e-24f).WithFriction(0.2f),
        });
        return scene;
    }

    /// <summary>The soak generator's diamond: half widths <paramref name="a"/> across and <paramref name="b"/> up, 2 m deep.</summary>
    private static ColliderDef Diamond(float a, float b, Vector3 position, Quaternion orientation) => ColliderDef.ConvexHull(new[]
    {
        new Vector3(a, 0f, 0f), new Vector3(-a, 0f, 0f), new Vector3(0f, b, 0f), new Vector3(0f, -b, 0f),
        new Vector3(0f, 0f, 1f), new Vector3(0f, 0f, -1f), new Vector3(0.5f * a, 0.5f * b, 0.5f),
    }, position, orientation);
}
