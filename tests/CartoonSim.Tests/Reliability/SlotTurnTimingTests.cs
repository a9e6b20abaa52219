using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// The collision's turn in a slot (model.md, "Decision (the collision's turn in a slot)") is cut back to the part that
/// swings the body into no collider facing the primary. The collision kept the duration timed for the whole turn: a turn
/// cut to a few degrees crept through them over the time the whole turn would have taken, and a turn cut to nothing held
/// the body at the contact for that time. The collision is now timed for the turn and squash as cut.
/// </summary>
public class SlotTurnTimingTests
{
    // A 1 m cylinder, 0.1 m thick (planar: a 1 x 0.1 m rectangle), its axis along its velocity (2, -1) m/s, without
    // gravity, meets a floor with a ceiling h above it. Style: restitution 0.5, no stretch (s_max 1, so s_in = s_out = 1),
    // s_min 0.9, k_sq 1.
    private static (double Duration, float Turn) FirstCollision(float ceiling)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, ceiling, 0f)));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.05f, 0.5f),
            Position = new Vector3(0f, 0.28f, 0f),
            Velocity = new Vector3(2f, -1f, 0f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.Atan2(-1f, 2f)),
            Style = new CartoonStyle(0.5f, 1f, 0.9f, 0f, 1f, 0f),
        });

        for (int k = 0; k < 6; k++)
        {
            world.Step(1f / 240f);
            foreach (CartoonEvent e in world.Events)
            {
                if (e.Kind == CartoonEventKind.Impact)
                {
                    return (world.CollisionEndTime(body) - e.Time, world.CollisionTurnAngle(body));
                }
            }
        }

        throw new AssertionException("no impact with the floor");
    }

    // Worked by hand. The contact is the cylinder's lower front corner, arm = |centre - contact| = sqrt(0.5^2 + 0.05^2)
    // = 0.50249 m. v_in = (2, -1), |v_in| = 2.23607 m/s; v_out = (2, 0.5), |v_out| = 2.06155 m/s. The axis turns from
    // along v_in onto -n (atan(2/1) = 1.10715 rad), then onto -v_out (atan(2/0.5) = 1.32582 rad): 2.43297 rad in all.
    // The turn takes arm * angle / max(|v_in|, |v_out|) = 0.54675 s; the squash halves (paper timing, l = 1 m,
    // s_in - s_mid = s_out - s_mid = 0.1) take pi l 0.1 / 2 (1 / |v_in| + 1 / |v_out|) = 0.14644 s: the turn sets the time.
    private const float Arm = 0.502494f;
    private const float SpeedIn = 2.236068f;

    [Test]
    public void CollisionUnderNoCeiling_LastsItsWholeTurnsTime_WhenNothingCutsIt()
    {
        (double duration, float turn) = FirstCollision(5f);
        Assert.Multiple(() =>
        {
            Assert.That(turn, Is.EqualTo(2.432966f).Within(1e-5f), "the whole turn (rad)");
            Assert.That(duration, Is.EqualTo(0.54675).Within(2e-5), "arm x angle / speed (s)");
        });
    }

    [Test]
    public void CollisionUnderALowCeiling_LastsOnlyItsCutTurnsTime_WhenTheSlotCutsItsTurn()
    {
        // The ceiling 0.6 m up: standing up about its corner (towards vertical, 1 m tall) the cylinder would swing into
        // it, so the turn is cut (to 3 % of it, 4.4 degrees). Timed for that turn and the squash cut with it (to 3 % of
        // its depth, so its halves take 3 % of 0.146 s), the collision lasts arm * turn / |v_in| = 17 ms. Before, it kept
        // the 0.54675 s of the whole turn.
        (double duration, float turn) = FirstCollision(0.6f);
        Assert.Multiple(() =>
        {
            Assert.That(turn, Is.LessThan(0.1f * 2.432966f), "the slot cut the turn");
            Assert.That(turn, Is.GreaterThan(0f), "some turn is kept (the case checked)");
            Assert.That(duration, Is.EqualTo(Arm * turn / SpeedIn).Within(2e-5), "arm x cut angle / speed (s)");
        });
    }
}
