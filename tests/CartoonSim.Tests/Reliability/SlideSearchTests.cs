using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A slide searches every collider but its support (and crease): it stopped its search when the world had one collider,
/// as if that collider were always its support (the bug already fixed for a collision's second surface). Here the
/// support is a collider and the wall the only other one: the search skips the support alone. (The case the bug was
/// found in, a slide on a removed collider's plane with the wall the world's only collider, no longer arises: nothing
/// slides on a removed collider, model.md "Decision (removed collider)".)
/// </summary>
public class SlideSearchTests
{
    [Test]
    public void Slide_StopsAtAWall_WhenTheWallIsTheOnlyColliderBesideItsSupport()
    {
        // A clay ball (restitution 0, r = 0.2 m) lands on a slab at 5 m/s across and 1 m/s down and slides (friction 0.5:
        // it would slide 5² / (2 · 0.5 · 9.81) = 2.55 m) with the wall at x = 1.5 the only collider but its support: it
        // must hit the wall, and its centre come no nearer the wall than its radius squashed to s_min,
        // 0.2 · 0.7 = 0.14 m: x ≤ 1.36.
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.Box(new Vector3(0f, -0.5f, 0f), new Vector3(5f, 0.5f, 1f), Quaternion.Identity));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(1.5f, 0f, 0f)));
        BodyId ball = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Sphere(0.2f),
            Position = new Vector3(0f, 0.25f, 0f),
            Velocity = new Vector3(5f, -1f, 0f),
            Style = new CartoonStyle(0f, 1.5f, 0.7f, 0.1f, 1f, 0.5f),
        });

        bool slid = false, hitWall = false;
        double farthest = double.NegativeInfinity, deepest = double.PositiveInfinity;
        for (int k = 0; k < 480; k++)
        {
            scene.World.Step(1f / 240f);
            foreach (CartoonEvent e in scene.World.Events)
            {
                slid |= e.Kind == CartoonEventKind.SlideStarted && e.Collider == scene.Colliders[0].Id;
                hitWall |= e.Kind == CartoonEventKind.Impact && e.Collider == scene.Colliders[1].Id && slid;
            }

            farthest = Math.Max(farthest, scene.World.GetPose(ball).Center.X);
            deepest = Math.Min(deepest, scene.World.SignedDistance(ball, scene.Colliders[1].Id, out _));
        }

        Assert.That(slid, Is.True, "the ball slid on the slab");
        Assert.That(hitWall, Is.True, "the slide hit the wall");
        Assert.That(farthest, Is.LessThanOrEqualTo(1.36 + 1e-4), "the centre's farthest x");
        Assert.That(deepest, Is.GreaterThan(-1e-4), "penetration of the wall");
    }
}
