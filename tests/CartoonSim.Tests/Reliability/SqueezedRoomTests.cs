using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Issue 9 (soak world <c>2oj7jDO2dx-1</c>): a body squashed wider than the room it is in (a 0.76 m box at s = 0.1 is
/// 7.8 m wide; the room is 3.8 m) cannot be pushed out of both walls. The pending-contact push served the walls one after
/// the other, the last one served won, and the centre was carried past the other wall's plane: out of the room. The two
/// facing walls now share the overlap equally, so the centre stays midway between them (docs/model.md, "Pending
/// contacts").
/// </summary>
public class SqueezedRoomTests
{
    [Test]
    public void BodyWiderThanTheRoom_KeepsItsCentreMidwayBetweenTheWalls_AtMaximumSquash()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-0.5f, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(0.5f, 0f, 0f)));
        // A box 0.2 m tall (its principal axis, local x, upright) and 0.6 m wide, 0.1 m right of the room's middle, dropped
        // straight onto the floor: rigid in flight (s_max 1), it squashes to s_min = 0.2 and widens to 0.6 / 0.2 = 3 m.
        BodyId box = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.1f, 0.3f, 0.25f)),
            Position = new Vector3(0.1f, 0.11f, 0f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f),
            Velocity = new Vector3(0f, -3f, 0f),
            Style = new CartoonStyle(0.5f, 1f, 0.2f, 0f, 1f, 0.5f),
        });

        double maxSquashTime = FirstEvent.StepUntil(world, box, CartoonEventKind.MaxSquash, 1f / 240f, 240);

        Assert.That(maxSquashTime, Is.Not.NaN, "the box reaches its maximum squash within 1 s");
        BodyPose mid = world.GetPose(box, maxSquashTime);
        Assert.That(mid.Stretch, Is.EqualTo(0.2f).Within(1e-4f));
        // 3 m wide in the 1 m room: 1 m into each wall, the centre in the middle (before, the wall served last was only
        // touched, 2 m into the other: the centre at x = +1.0 or -1.0, 0.5 m past a wall's plane).
        Assert.That(mid.Center.X, Is.EqualTo(0f).Within(1e-3f));
        // The bounce is vertical: no turn, the box lies flat on the floor, half its squashed height (0.1 s) above it.
        Assert.That(mid.Center.Y, Is.EqualTo(0.1f * 0.2f).Within(1e-4f));
    }
}
