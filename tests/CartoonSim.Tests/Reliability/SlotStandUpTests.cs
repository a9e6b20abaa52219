using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CartoonSim.Tests.Properties;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// The collision's turn in a slot (model.md, "Decision (the collision's turn in a slot)") was cut back only to the
/// depth the squash alone reaches into the facing collider. A body squashed across an axis tilted off the normal widens
/// along the normal, so that allowance is real while the squash lasts; but the collision hands on the turned pose with
/// the squash spent, and a long box met the floor tilted, was turned through lying and stood up on the other side, past
/// the height of the slot (0.692 m tall in 0.669 m), and was handed between the two faces centimetres inside one (soak
/// world coPx4AuTjNS1). The collision's end pose may now be no closer to a collider facing the primary head-on than the
/// unturned collision's end pose, where the turn would end inside it.
/// </summary>
public class SlotStandUpTests
{
    // Worked by hand, in a plane, g = (0, -9.81), from the soak world's numbers. A floor box with its top at
    // y = 0.31542546 and a box above with its bottom at 2.0027804 - 1.0192592 = 0.9835212: a slot 0.6680957 m high. The
    // body is a box 0.30436 x 0.78788 m (half extents a = 0.15218003, b = 0.3939394), restitution 0, squash to s_min 0.778
    // (squash rate 20), stretch to 1.222 (stretch rate 0: it does not stretch in flight). Its long axis (local y) is
    // turned theta = 1.0506444 rad (60.197 degrees) from the vertical, so it stands 2 (b cos(theta) + a sin(theta)) =
    // 2 (0.1957926 + 0.1320533) = 0.6556917 m tall across the slot: it fits, 12.404 mm short of the box above. Its centre
    // is placed half that height plus 1 mm above the floor, so its lowest corner (-a, -b) meets the floor within 0.13 ms
    // at 7.76 m/s. Stood up to 124 degrees on the other side of lying, it would be 2 (0.2202900 + 0.1261625) = 0.6929 m tall.
    private const float A = 0.15218003f, B = 0.3939394f;
    private const float Floor = 0.31542546f, Gap = 2.0027804f - 1.0192592f - Floor;
    private const float Theta = 1.0506444f;

    /// <summary>The box's height across the slot with its long axis at <paramref name="angle"/> from the vertical.</summary>
    private static float Height(float angle) => 2f * ((B * MathF.Abs(MathF.Cos(angle))) + (A * MathF.Sin(angle)));

    private static (CartoonWorld World, BodyId Body, ColliderId Floor, ColliderId Ceiling) Scene()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        ColliderId floor = world.AddCollider(ColliderDef.Box(new Vector3(0f, 0f, 0f), new Vector3(1.3706275f, Floor, 1f)));
        ColliderId ceiling = world.AddCollider(ColliderDef.Box(new Vector3(-0.23888889f, 2.0027804f, 0f), new Vector3(1.2070175f, 1.0192592f, 1f)));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(A, B, 0.3529412f)),
            Position = new Vector3(0f, Floor + (0.5f * Height(Theta)) + 0.001f, 0f),
            Velocity = new Vector3(-4.44451f, -7.7595024f, 0f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, Theta),
            Style = new CartoonStyle(0f, 1.2222222f, 0.7777778f, 0f, 20f, 0f),
        });
        return (world, body, floor, ceiling);
    }

    [Test]
    public void CollisionTurn_LeavesTheBodyNoTallerThanItCame_WhenStandingItUpWouldNotFitTheSlot()
    {
        Assert.That(Height(Theta), Is.EqualTo(0.655692f).Within(1e-6f));
        Assert.That(Gap - Height(Theta), Is.EqualTo(0.012404f).Within(1e-6f));
        (CartoonWorld world, BodyId body, ColliderId floor, ColliderId ceiling) = Scene();
        float endHeight = float.NaN;
        float deepest = float.PositiveInfinity;
        // 0.25 s: the floor collision (about 0.05 s) and the slide under the ceiling (its end is 1.2 m on at about 4 m/s).
        for (int k = 0; k < 15; k++)
        {
            world.Step(1f / 60f);
            if (float.IsNaN(endHeight))
            {
                foreach (CartoonEvent e in world.Events)
                {
                    if (e.Body == body && e.Kind is CartoonEventKind.SlideStarted or CartoonEventKind.TakeOff or CartoonEventKind.CameToRest)
                    {
                        // The floor collision's end: the pose it hands on.
                        Vector3 axis = Vector3.Transform(Vector3.UnitY, world.GetPose(body, e.Time).Orientation);
                        endHeight = Height(MathF.Acos(Math.Clamp(axis.Y, -1f, 1f)));
                        break;
                    }
                }
            }
            else
            {
                deepest = MathF.Min(deepest, MathF.Min(world.SignedDistance(body, floor, out _), world.SignedDistance(body, ceiling, out _)));
            }
        }

        // Before: the turn ended 121 degrees from the vertical, 0.666 m tall, and the slide turned it on to 124 degrees;
        // handed between the ceiling's collision and the floor's slide at zero speed, it stayed 2.6 cm inside the floor.
        Assert.That(endHeight, Is.Not.NaN, "the floor collision did not end");
        Assert.That(endHeight, Is.LessThanOrEqualTo(Height(Theta) + 1e-4f), "the collision's end pose stands the box up past the height it met the floor with");
        Assert.That(deepest, Is.GreaterThanOrEqualTo(-WorldRun.PenetrationTolerance), "the box penetrates the floor or the ceiling after the collision");
        Assert.That(world.IsLagging(body), Is.False);
    }
}
