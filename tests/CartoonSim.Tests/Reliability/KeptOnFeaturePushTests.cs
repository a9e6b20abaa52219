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
        // To t = 1.267 s: at 1.300 s the plank is squeezed between the slope's face and the turned diamond (an open
        // defect, below).
        for (int k = 0; k < 38; k++)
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

    [Test, Explicit("open defect: squeezed past the colliders' ends between the slope's face and the turned diamond")]
    public void SquashedBallTurningAboutAVertex_StaysOutOfEveryCollider_OverItsCollision()
    {
        // At 1.300 s the plank lies 0.133 m in the slope's diamond, not squeezed by the harness's count: wider than the
        // room between that face's plane and the turned diamond's (normals 174 degrees apart), but pushed 0.132 m clear
        // of the turned diamond itself (docs/reliability.md, "Open defects").
        Scene scene = SoakWorld(out BodyId body, out ColliderId[] colliders);
        float worst = float.PositiveInfinity;
        Span<float> gaps = stackalloc float[4];
        Span<Vector3> normals = stackalloc Vector3[4];
        for (int k = 0; k < 47; k++)
        {
            scene.World.Step(1f / 30f);
            for (int c = 0; c < colliders.Length; c++)
            {
                gaps[c] = scene.World.SignedDistance(body, colliders[c], out normals[c]);
            }

            if (scene.World.GetMode(body) == BodyMode.Collision && WorldRun.Squeezed(gaps, normals))
            {
                continue;
            }

            for (int c = 0; c < colliders.Length; c++)
            {
                worst = MathF.Min(worst, gaps[c]);
            }
        }

        Assert.That(worst, Is.GreaterThan(-1e-4f), "depth in any collider where the body is not squeezed");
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
