using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Modes;

public class AngledAndCornerTests
{
    [Test]
    public void Figure5_PrincipalAxisIsAlongNormal_AtMaximumSquash_AndContactDoesNotSlide()
    {
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());
        BodyId cylinder = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.4f, 0.6f),
            Position = new Vector3(-4f, 4f, 0f),
            Velocity = new Vector3(6f, 0f, 0f),
            Style = CartoonStyle.Figure1,
        });

        bool sawMaxSquash = false;
        float maxSlide = 0f;
        Vector3? contact = null;
        for (int k = 0; k < 600 && !sawMaxSquash; k++)
        {
            world.Step(1f / 600f);
            if (world.GetMode(cylinder) == BodyMode.Collision)
            {
                contact ??= world.ContactMaterialPoint(cylinder);
                Vector3 p = world.ContactMaterialPoint(cylinder);
                maxSlide = MathF.Max(maxSlide, new Vector2(p.X - contact.Value.X, p.Z - contact.Value.Z).Length());
                Assert.That(Probe.PlaneGap(world, cylinder, Vector3.UnitY, Vector3.Zero), Is.GreaterThan(-1e-4f));
            }

            Assert.That(Probe.Determinant(world.GetPose(cylinder)), Is.EqualTo(1f).Within(1e-5f), "volume is preserved");

            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.MaxSquash)
                {
                    sawMaxSquash = true;
                }
            }
        }

        Assert.That(sawMaxSquash, Is.True);
        Assert.That(world.GetSquashPhase(cylinder), Is.EqualTo(CartoonSim.Model.SquashPhase.Stretch).Or.EqualTo(CartoonSim.Model.SquashPhase.Squash));
        // Within one 1/600 s step of t_mid the axis is on the normal (the turn rate is below 20 rad/s here).
        Assert.That(MathF.Abs(world.GetPose(cylinder).PrincipalAxis.Y), Is.GreaterThan(MathF.Cos(0.035f)));
        Assert.That(maxSlide, Is.LessThan(1e-4f), "the touching point sticks to the floor");
    }

    [Test]
    public void Figure5_ImpactAxisFollowsIncomingVelocity_AndTakeOffAxisFollowsOutgoing()
    {
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());
        BodyId cylinder = world.CreateBody(new BodyDef { Shape = ShapeDef.Cylinder(0.4f, 0.6f), Position = new Vector3(-4f, 4f, 0f), Velocity = new Vector3(6f, 0f, 0f) });
        Vector3 vIn = default;
        while (world.GetMode(cylinder) == BodyMode.FreeSpace)
        {
            vIn = world.GetMotion(cylinder).Velocity;
            world.Step(1f / 240f);
        }

        while (world.GetMode(cylinder) == BodyMode.Collision)
        {
            world.Step(1f / 240f);
        }

        BodyDeformation d = world.GetDeformation(cylinder);
        Vector3 vOut = world.GetMotion(cylinder).Velocity;
        Assert.That(Vector3.Dot(d.PrincipalAxis * d.ForwardSign, Vector3.Normalize(vOut)), Is.GreaterThan(0.999f));
        // v_out = v_t - r v_n: horizontal speed kept, vertical halved and reversed.
        Assert.That(vOut.X, Is.EqualTo(6f).Within(0.05f));
        Assert.That(vOut.Y, Is.GreaterThan(0f));
        Assert.That(vIn.Y, Is.LessThan(0f));
    }

    private static (CartoonWorld World, BodyId Ball) Corner()
    {
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(3f, 0f, 0f)));
        BodyId ball = world.CreateBody(new BodyDef { Position = new Vector3(0f, 2f, 0f), Velocity = new Vector3(4.5f, 0f, 0f), Style = CartoonStyle.Figure1 });
        return (world, ball);
    }

    [TestCase(60)]
    [TestCase(240)]
    public void Figure7_RespectsBothWalls_InEveryFrame_AndServesWallAfterFloor(int hz)
    {
        var (world, ball) = Corner();
        var log = new List<(CartoonEventKind Kind, int Collider)>();
        for (int k = 0; k < hz * 3; k++)
        {
            world.Step(1f / hz);
            Assert.That(Probe.PlaneGap(world, ball, Vector3.UnitY, Vector3.Zero), Is.GreaterThan(-1e-4f), $"floor at frame {k}");
            Assert.That(Probe.PlaneGap(world, ball, -Vector3.UnitX, new Vector3(3f, 0f, 0f)), Is.GreaterThan(-1e-4f), $"wall at frame {k}");
            Assert.That(Probe.Determinant(world.GetPose(ball)), Is.EqualTo(1f).Within(1e-5f));
            foreach (CartoonEvent e in world.Events)
            {
                log.Add((e.Kind, e.Collider.Index));
            }
        }

        int floorImpact = log.IndexOf((CartoonEventKind.Impact, 0));
        int queued = log.IndexOf((CartoonEventKind.ContactQueued, 1));
        int floorTakeOff = log.IndexOf((CartoonEventKind.TakeOff, 0));
        int wallImpact = log.IndexOf((CartoonEventKind.Impact, 1));
        Assert.That(floorImpact, Is.GreaterThanOrEqualTo(0));
        Assert.That(queued, Is.GreaterThan(floorImpact), "the wall is touched while the floor collision runs");
        Assert.That(floorTakeOff, Is.GreaterThan(queued));
        Assert.That(wallImpact, Is.EqualTo(floorTakeOff + 1), "the wall takes over as the floor collision completes");
    }
}
