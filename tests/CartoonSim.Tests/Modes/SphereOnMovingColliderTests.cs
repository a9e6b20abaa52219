using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Modes;

/// <summary>
/// A sphere's collision with a moving (kinematic) collider: its turn about the contact point shows only in its stretch,
/// and the collider carries it, so along the surface its centre keeps its place in the collider's frame (docs/model.md,
/// "Decision (a sphere on a moving collider)"). Before, the turn carried the centre along the surface whichever way the
/// axis, on the line the ball flew along in the world, leaned: ahead of the platform where the ball moved behind it.
/// </summary>
[TestFixture]
public sealed class SphereOnMovingColliderTests
{
    /// <summary>
    /// A ball (r = 0.18 m) set 5 mm above a platform moving at 1.43 m/s, thrown at (0.389, -0.5) m/s: it meets the
    /// platform in its first step and squashes on it for about 0.32 s. In every step of that collision its centre moves
    /// exactly as the platform does, 1.43 / 60 m along x (to 1e-5 m). Before, it moved 2.585 m/s in the first whole step
    /// (1.15 m/s ahead of the platform, though it moves 1.04 m/s behind it relative to it), 1.3-2.5 m/s after.
    /// </summary>
    [Test]
    public void Sphere_MovesWithThePlatform_WhileItCollidesWithAMovingPlatform()
    {
        const float Dt = 1f / 60f, Speed = 1.43f;
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        var platformDef = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(6f, 0.25f, 3f));
        platformDef.IsKinematic = true;
        ColliderId platform = w.AddCollider(platformDef);
        BodyId ball = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.18f), Position = new Vector3(0f, 0.185f, 0f), Velocity = new Vector3(0.389f, -0.5f, 0f), Style = CartoonStyle.Figure1 });
        w.MoveKinematic(platform, new Vector3(Speed * Dt, -0.25f, 0f));
        w.Step(Dt);
        Assert.That(w.GetMode(ball), Is.EqualTo(BodyMode.Collision), "colliding after the first step");
        for (int k = 2; k <= 18; k++)
        {
            float before = w.GetPose(ball).Center.X;
            w.MoveKinematic(platform, new Vector3(Speed * k * Dt, -0.25f, 0f));
            w.Step(Dt);
            Assert.That(w.GetMode(ball), Is.EqualTo(BodyMode.Collision), $"still colliding in step {k}");
            Assert.That(w.GetPose(ball).Center.X - before, Is.EqualTo(Speed * Dt).Within(1e-5f), $"step {k}");
        }
    }
}
