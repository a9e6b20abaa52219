using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>
/// A free body whose axis is held, when a pair contact changes its speed: its stretch along the held axis relaxes to
/// the free stretch of the new speed instead of jumping to it about the same centre, so the search meets what it reaches.
/// </summary>
public sealed class HeldStretchTests
{
    private const float Dt = 1f / 600f;

    /// <summary>
    /// Planar, Figure1 (s_max 2, k_st 0.1): a 0.6 x 0.2 m box flying up and right at (0.1, 0.1) m/s along its axis, 45
    /// degrees from level, its axis held (as the pair contact holds a free turn it would outrun), its lowest corner 0.47 mm
    /// above the floor; a ball is created 1 mm into its left corner at 4 m/s. The pair contact sends the box off at 2.25
    /// m/s. By hand, the lowest corner lies 0.7071 (0.3 s + 0.1 / s) below the centre: 0.28483 m at s = 1.01394 (0.1414
    /// m/s), 0.31087 m at s = 1.18389 (2.2532 m/s), 2.6 cm lower about the same centre. Jumping to that stretch, the box
    /// stood 2.54 cm in the floor after the step and flew on inside it; relaxing, it keeps out of it and meets it.
    /// </summary>
    [Test]
    public void HeldTiltedBox_StaysOutOfTheFloor_WhenAPairContactChangesItsSpeed()
    {
        var w = new CartoonWorld(new WorldDef { Deformation = DeformationMode.Planar, BodyContacts = true, BodyCapacity = 8, EventCapacity = 1024 });
        ColliderId floor = w.AddCollider(ColliderDef.Floor());
        Quaternion tilt = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 4f);
        BodyId box = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.3f, 0.1f, 0.1f)), Position = new Vector3(0f, 0.2853f, 0f), Orientation = tilt, Velocity = new Vector3(0.1f, 0.1f, 0f), Style = CartoonStyle.Figure1, Density = 0.3f });
        Assert.That(w.SignedDistance(box, floor, out _), Is.InRange(4e-4f, 5e-4f), "the box's lowest corner above the floor");
        Assert.That(w.HoldTurnNow(box), Is.True, "the box's axis held");
        BodyId ball = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.1f), Position = new Vector3(-0.2848f - 0.1286f + 0.001f, 0.2853f - 0.1453f, 0f), Velocity = new Vector3(4f, 0f, 0f), Style = CartoonStyle.Figure1 });
        bool pushed = false, met = false;
        for (int k = 0; k < 40; k++)
        {
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                pushed |= e.Kind == CartoonEventKind.Impact && e.Body == box && e.OtherBody == ball;
                met |= pushed && e.Kind == CartoonEventKind.Impact && e.Body == box && e.OtherBody == default;
            }

            if (k == 0)
            {
                Assert.That(pushed, Is.True, "the pair contact in the first step");
                Assert.That(w.HoldsAxis(box), Is.True, "the box's axis still held after it");
                Assert.That(w.GetMotion(box).Velocity.Length(), Is.GreaterThan(2f), "the box's new speed");
            }

            Assert.That(w.SignedDistance(box, floor, out _), Is.GreaterThan(-1e-4f), $"the box in the floor after step {k}");
        }

        Assert.That(met, Is.True, "the box meets the floor as its stretch grows");
    }
}
