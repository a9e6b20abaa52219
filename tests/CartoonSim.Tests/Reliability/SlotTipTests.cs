using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// The collision's turn in a slot (model.md, "Decision (the collision's turn in a slot)") is cut back to the part that
/// swings the body into no collider facing the primary. The check counted a pose only where the collider's nearest
/// feature faced the primary: a body turning up into a thin collider's tip enters it head-on, but a little way in the
/// shortest way out runs along the body's axis, through its end, or across the tip's side, and from there on no pose
/// counted. The turn was kept, and the queued plane of the tip, facing the primary head-on, could not be served (the only
/// way out of it is into the primary): the body went centimetres into the tip (soak world 42zIMv7aXQP2). A collider the
/// body enters facing the primary now counts from where it is entered, found by the time-of-impact search between the
/// check's samples.
/// </summary>
public class SlotTipTests
{
    // Worked by hand, without gravity, in a plane. A 1 x 0.1 m rectangle (Cylinder(0.05, 0.5): h = 0.5, r = 0.05), rigid
    // (s_min = s_max = 1: no squash, no stretch), moving at v = (2, -0.1) m/s with its axis along v: it leans
    // alpha = atan(0.05) = 0.0499584 rad below level, front end first. Its lowest point is the front-bottom corner C; the
    // body is placed with C at (-0.02, 0.001), so C meets the floor (y = 0) at x = 0 after 0.01 s (to the contact skin,
    // 1e-5 m: 0.2 mm short of it, which moves the numbers below by 1e-5 rad). The collision turns the axis about C from
    // along v onto -n (pi/2 - alpha, clockwise: the body stands up on C) and on onto -v_out (v_out = (2, 0.05) at
    // restitution 0.5: pi/2 - atan(0.025)), pi - alpha - atan(0.025) = 3.066639 rad in all.
    private const float Alpha = 0.0499584f;
    private const float WholeTurn = 3.066639f;

    // A thin diamond (0.06 m wide, 0.3 m tall) hangs over the body's rear end with its bottom tip T at body-local
    // (u, v) = (-0.98, 0.11) from C at impact: 2 cm in from the rear end along the axis, 1 cm above the top side
    // (v = 2r = 0.1). Turned clockwise by theta about C, T's local v is u sin(theta) + v cos(theta) (the body turns one
    // way, T the other in its frame), and the top side reaches T where -0.98 sin(theta) + 0.11 cos(theta) = 0.1:
    // R cos(theta + phi) = 0.1 with R = sqrt(0.98^2 + 0.11^2) = 0.9861542, phi = atan2(0.98, 0.11) = 1.4590193, so
    // theta* = acos(0.1 / R) - phi = 1.4692177 - 1.4590193 = 0.0101984 rad (T then 1.9 cm from the rear end: the top
    // side, not the corner, meets the tip). Facing the floor from above, the tip is a slot collider (n . m = -cos(alpha + theta)).
    private const float TipTurn = 0.0101984f;
    private static readonly Vector2 TipLocal = new(-0.98f, 0.11f);

    private static (CartoonWorld World, BodyId Body, ColliderId Tip) Scene()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        float c = MathF.Cos(Alpha), s = MathF.Sin(Alpha);
        // Body-local (x, y) about C to world, the axis leaning alpha below level: (x c + y s, -x s + y c).
        Vector2 Rotate(Vector2 p) => new(p.X * c + p.Y * s, -p.X * s + p.Y * c);
        Vector2 tip = Rotate(TipLocal);
        Vector3[] diamond =
        {
            new(0f, 0f, -0.5f), new(0f, 0f, 0.5f), new(0.03f, 0.15f, -0.5f), new(0.03f, 0.15f, 0.5f),
            new(-0.03f, 0.15f, -0.5f), new(-0.03f, 0.15f, 0.5f), new(0f, 0.3f, -0.5f), new(0f, 0.3f, 0.5f),
        };
        ColliderId tipId = world.AddCollider(ColliderDef.ConvexHull(diamond, new Vector3(tip.X, tip.Y, 0f), Quaternion.Identity));
        // The centre is C less the corner's offset (h, -r) from it, C at (-0.02, 0.001).
        Vector2 corner = Rotate(new Vector2(0.5f, -0.05f));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.05f, 0.5f),
            Position = new Vector3(-0.02f - corner.X, 0.001f - corner.Y, 0f),
            Velocity = new Vector3(2f, -0.1f, 0f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, -Alpha),
            Style = new CartoonStyle(0.5f, 1f, 1f, 0f, 1f, 0f),
        });
        return (world, body, tipId);
    }

    /// <summary>Steps the scene at 240 Hz to the impact; returns the collision's end time and its turn.</summary>
    private static (double End, float Turn) StepToImpact(CartoonWorld world, BodyId body)
    {
        for (int k = 0; k < 10; k++)
        {
            world.Step(1f / 240f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact)
                {
                    return (world.CollisionEndTime(body), world.CollisionTurnAngle(body));
                }
            }
        }

        throw new AssertionException("no impact with the floor");
    }

    [Test]
    public void Turn_IsCutToWhereTheTopSideMeetsTheTip_WhenTheTipHangsOverTheSlot()
    {
        (CartoonWorld world, BodyId body, _) = Scene();
        (_, float turn) = StepToImpact(world, body);
        // The largest part of the whole turn, bisected to 1/4096 of it, that keeps the body out of the tip: the part of
        // theta* is 0.0101984 / 3.066639 = 0.0033256, 13.62 4096ths, so 13 of them are kept, 13 x 3.066639 / 4096 =
        // 0.0097330 rad (0.62 of a 4096th, 4.6e-4 rad, below theta*: far more than the skin's 1e-5 rad moves it). Before,
        // the check counted no pose inside the tip (its nearest feature read side-on there) and kept the whole turn.
        Assert.Multiple(() =>
        {
            Assert.That(turn, Is.EqualTo(13f * WholeTurn / 4096f).Within(2e-6f), "the turn kept: 13/4096 of the whole (rad)");
            Assert.That(turn, Is.LessThan(TipTurn), "short of where the top side meets the tip (rad)");
        });
    }

    [Test]
    public void Body_StaysOutOfTheTip_ThroughTheCollision_WhenTheTipHangsOverTheSlot()
    {
        (CartoonWorld world, BodyId body, ColliderId tip) = Scene();
        (double end, _) = StepToImpact(world, body);
        float deepest = float.PositiveInfinity;
        while (world.Time < end + 1f / 240f)
        {
            world.Step(1f / 240f);
            deepest = MathF.Min(deepest, world.SignedDistance(body, tip, out _));
        }

        // The promise (NoPenetration): no deeper than 1e-4 m.
        Assert.That(deepest, Is.GreaterThanOrEqualTo(-1e-4f), "deepest into the tip over the collision (m)");
    }
}
