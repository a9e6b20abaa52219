using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// A pending contact takes over when the primary collision ends only where the body still touches its collider (the
/// regression world <c>apCyYAD9ufe1</c>, planar). A ball thrown up between two boxes queues the lower box's side while it
/// squashes against the upper box's face; its collision carries it 1.9 m above the lower box, and at take-off it lay on
/// that box's queued plane (which reaches past the box), so a collision against the plane began in the air and threw the
/// ball 0.34 m into the upper box.
/// </summary>
public class PendingHandOffTests
{
    [Test]
    public void QueuedBoxSide_DoesNotTakeOver_WhenTheBallHasLeftTheBox()
    {
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), Deformation = DeformationMode.Planar });
        world.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -5f, 0f)));
        ColliderId lower = world.AddCollider(ColliderDef.Box(new Vector3(0f, -2.1253867f, 0f), new Vector3(0.42857143f, 0.47457626f, 1f)));
        ColliderId upper = world.AddCollider(ColliderDef.Box(new Vector3(1.3636364f, 0f, 0f), new Vector3(0.5555556f, 0.6486486f, 1f)));
        // The seed's ball, created overlapping the lower box's bottom corner (it is pushed out to its right).
        BodyId ball = world.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Sphere(0.3974359f),
            Position = new Vector3(0f, -2.7265964f, 0f),
            Velocity = new Vector3(0.00022930799f, 13.963774f, 0f),
            Style = new CartoonStyle(0f, 2.3927677f, 0.6451613f, 0.5303365f, 14.486561f, 1.9826996f),
        });

        float deepest = 0f;
        for (int k = 0; k < 144; k++)
        {
            world.Step(1f / 144f);
            deepest = MathF.Max(deepest, -world.SignedDistance(ball, upper, out _));
            deepest = MathF.Max(deepest, -world.SignedDistance(ball, lower, out _));
        }

        // Touching (the contact skin), never inside either box; before the fix 0.34 m into the upper box at 0.31 s.
        Assert.That(deepest, Is.LessThan(1e-3f));
    }
}
