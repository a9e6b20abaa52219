using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Modes;

public class PlanarTests
{
    [Test]
    public void PlanarWorld_KeepsBodiesInPlane_AndAreaOne_ThroughBoxCollisions()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-5f, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(5f, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -5f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, 5f, 0f)));
        for (int k = 0; k < 9; k++)
        {
            world.AddCollider(ColliderDef.Box(new Vector3(-3f + 3f * (k % 3), -3f + 3f * (k / 3), 0f), new Vector3(0.5f, 0.25f, 0.5f), Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 0.3f * k)));
        }

        BodyId ball = world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.3f), Position = new Vector3(-1.5f, -1.5f, 0f), Velocity = new Vector3(7f, 5f, 0f), Style = CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f) });
        int impacts = 0;
        for (int frame = 0; frame < 1200; frame++)
        {
            world.Step(1f / 60f);
            foreach (CartoonEvent e in world.Events) impacts += e.Kind == CartoonEventKind.Impact ? 1 : 0;
            BodyPose pose = world.GetPose(ball);
            Assert.That(pose.Center.Z, Is.EqualTo(0f), $"frame {frame}");
            Assert.That(world.GetMotion(ball).Velocity.Z, Is.EqualTo(0f));
            Assert.That(pose.Scale.X * pose.Scale.Y, Is.EqualTo(1f).Within(1e-5f));
            Assert.That(Vector3.Transform(Vector3.UnitZ, pose.Orientation).Z, Is.EqualTo(1f).Within(1e-4f));
        }

        Assert.That(impacts, Is.GreaterThan(10));
    }
}
