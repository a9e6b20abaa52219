using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Tests.Modes;
using NUnit.Framework;

namespace CartoonSim.Tests.World;

public class TunnellingTests
{
    private static readonly CartoonStyle Bouncy = CartoonStyle.Figure1.WithRestitution(1f).WithRestSpeed(0f);

    [TestCase(1f / 60f)]
    [TestCase(1f)]
    [TestCase(10f)]
    public void ThinWall_StopsBody_At1000MetresPerSecond(float dt)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero });
        // A 1 cm thick wall whose face is at x = 5.
        ColliderId wall = world.AddCollider(ColliderDef.Box(new Vector3(5.005f, 0f, 0f), new Vector3(0.005f, 5f, 5f)));
        BodyId ball = world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.1f), Velocity = new Vector3(1000f, 0f, 0f), Style = Bouncy });
        world.Step(dt);
        CartoonEvent? hit = null;
        foreach (CartoonEvent e in world.Events)
        {
            if (e.Kind == CartoonEventKind.Impact && hit is null)
            {
                hit = e;
            }
        }

        Assert.That(hit, Is.Not.Null, "no tunnelling");
        Assert.That(hit!.Value.Collider, Is.EqualTo(wall));
        // The stretched ball's tip (0.1 s_in) reaches x = 5: t = (5 - 0.1 s(1000)) / 1000.
        float sIn = CartoonSim.Model.Stretch.FreeSpace(1000f, Bouncy);
        Assert.That(hit.Value.Time, Is.EqualTo((5.0 - 0.1 * sIn) / 1000.0).Within(1e-5));
        Assert.That(hit.Value.Normal.X, Is.EqualTo(-1f).Within(1e-4f));
        Assert.That(world.GetPose(ball).Center.X, Is.LessThan(5f));
    }

    [Test]
    public void BallOnBox_Bounces_AndNeverPenetrates()
    {
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Box(new Vector3(0f, -0.5f, 0f), new Vector3(8f, 0.5f, 8f), Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 0.2f)));
        BodyId ball = world.CreateBody(new BodyDef { Position = new Vector3(0f, 4f, 0f), Style = CartoonStyle.Figure1 });
        int impacts = 0;
        for (int k = 0; k < 240 * 3; k++)
        {
            world.Step(1f / 240f);
            foreach (CartoonEvent e in world.Events) impacts += e.Kind == CartoonEventKind.Impact ? 1 : 0;
            Vector3 n = Vector3.Transform(Vector3.UnitY, Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 0.2f));
            Vector3 top = new Vector3(0f, -0.5f, 0f) + n * 0.5f;
            if (world.GetPose(ball).Center.Y > -0.5f && MathF.Abs(world.GetPose(ball).Center.X) < 7f)
            {
                Assert.That(Probe.PlaneGap(world, ball, n, top), Is.GreaterThan(-2e-4f), $"frame {k}");
            }
        }

        Assert.That(impacts, Is.GreaterThanOrEqualTo(2));
    }
}
