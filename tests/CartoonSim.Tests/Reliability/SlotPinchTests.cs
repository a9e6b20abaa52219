using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A body that fills a slot between two facing walls, taking off from one at the bounce floor while it touches the
/// other, queued, leaves along the two instead of being handed to the other at once (model.md, "Decision (a pinch across
/// a slot)"). Soak world bMi88srw-Jb2: a hull body (0.623 m wide lying level, restitution 0.116) landed upright on the
/// floor between the left wall and a floor hull's upright face 0.580 m from it, and its collision laid it level, across
/// the slot (squeezed). It bounced between the two, slower each time, until each take-off left one at the bounce floor
/// and closed on the other at the bounce floor: handed over at once, about 1 ms a collision, gravity never acting; 322
/// events every 1/30 s step, over its budget, its clock further behind world time every step, for good (CatchesUp).
/// </summary>
public class SlotPinchTests
{
    [Test]
    public void BallFillingASlot_FallsBetweenItsWalls_WhenItLeavesOneAtTheBounceFloor()
    {
        // Two half-space walls 0.6 m apart (no floor), gravity down along them; a ball exactly 0.6 m wide (rigid in flight,
        // s_max = 1, so it does not narrow as it falls), created touching both, sent into the left one at 1 cm/s.
        // Restitution 0.1: its collision (8 ms, the right wall queued as the ball rounds up) leaves the left wall at the
        // bounce floor (1 mm/s), which closes on the right wall at the same 1 mm/s.
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-0.3f, 0f, 0f)));
        world.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(0.3f, 0f, 0f)));
        BodyId body = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Sphere(0.3f),
            Position = Vector3.Zero,
            Velocity = new Vector3(-0.01f, 0f, 0f),
            Style = new CartoonStyle(0.1f, 1f, 0.7f, 0.5f, 6f, 0.02f),
        });

        const float dt = 1f / 30f;
        (double leftAt, int takeOffs, int most, int lagged) = TakeOffCount.Step(world, body, dt, 12);

        Vector3 v = world.GetMotion(body).Velocity;
        Vector3 c = world.GetPose(body).Center;
        TestContext.Out.WriteLine($"left at {leftAt} ({takeOffs} take-offs); at most {most} events a step, lagging after {lagged}; {world.GetMode(body)} at {c}, v {v}, t = {world.Time}");
        Assert.Multiple(() =>
        {
            // Before, it was handed between the two walls from its first take-off on, 0.8 ms a collision: 490 take-offs,
            // up to 168 events a step, in a collision at x = -0.25 mm, y = 0 at the end (never falling).
            Assert.That(takeOffs, Is.EqualTo(1), "take-offs");
            Assert.That(most, Is.LessThanOrEqualTo(4), "events in one step (impact, maximum squash, queued, take-off)");
            Assert.That(lagged, Is.EqualTo(0), "steps that ended with the body behind world time");
            Assert.That(world.GetMode(body), Is.EqualTo(BodyMode.FreeSpace));
            // Left along the walls only: no speed across the slot; then it falls freely, v = g (t - t_off), from still.
            Assert.That(v.X, Is.EqualTo(0f), "no speed across the slot");
            Assert.That(v.Y, Is.EqualTo(-9.81 * (world.Time - leftAt)).Within(1e-5), "falling freely since it left");
            Assert.That(c.Y, Is.EqualTo(-0.5 * 9.81 * (world.Time - leftAt) * (world.Time - leftAt)).Within(1e-4), "fallen from where it left");
        });
    }
}
