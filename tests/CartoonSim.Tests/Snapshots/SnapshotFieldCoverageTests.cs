using System.Numerics;
using System.Reflection;
using CartoonSim.Colliders;
using CartoonSim.World;
using NUnit.Framework;

namespace CartoonSim.Tests.Snapshots;

/// <summary>
/// State fields added by later changes are carried by a snapshot and counted by the state hash: a world that differs
/// from another only in such a field hashes apart from it, and a world restored from its snapshot holds the field.
/// </summary>
public class SnapshotFieldCoverageTests
{
    private static CollisionState[] Collisions(CartoonWorld world) =>
        (CollisionState[])typeof(CartoonWorld).GetField("_collision", BindingFlags.Instance | BindingFlags.NonPublic)!.GetValue(world)!;

    private static SlideState[] Slides(CartoonWorld world) =>
        (SlideState[])typeof(CartoonWorld).GetField("_slide", BindingFlags.Instance | BindingFlags.NonPublic)!.GetValue(world)!;

    private static RelaxState[] Relaxes(CartoonWorld world) =>
        (RelaxState[])typeof(CartoonWorld).GetField("_relax", BindingFlags.Instance | BindingFlags.NonPublic)!.GetValue(world)!;

    private static byte[] Snapshot(CartoonWorld world)
    {
        byte[] bytes = new byte[world.GetSnapshotSize()];
        world.WriteSnapshot(bytes);
        return bytes;
    }

    /// <summary>A default ball dropped 1 m onto a floor, stepped until its first collision is running.</summary>
    private static (CartoonWorld World, BodyId Ball) BallInItsFirstCollision()
    {
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());
        BodyId ball = world.CreateBody(new BodyDef { Position = new Vector3(0f, 1f, 0f) });
        int steps = 0;
        while (world.GetMode(ball) != BodyMode.Collision && steps++ < 120)
        {
            world.Step(1f / 60f);
        }

        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.Collision));
        return (world, ball);
    }

    [Test]
    public void SnapshotAndStateHash_CarryLevelOnSlope_OfABodyInACollision()
    {
        (CartoonWorld world, BodyId ball) = BallInItsFirstCollision();
        bool level = Collisions(world)[ball.Index].LevelOnSlope;
        CartoonWorld flipped = CartoonWorld.FromSnapshot(Snapshot(world));
        Assert.That(flipped.ComputeStateHash(), Is.EqualTo(world.ComputeStateHash()));
        Collisions(flipped)[ball.Index].LevelOnSlope = !level;

        CartoonWorld restored = CartoonWorld.FromSnapshot(Snapshot(flipped));

        Assert.That(flipped.ComputeStateHash(), Is.Not.EqualTo(world.ComputeStateHash()), "the hash counts the field");
        Assert.That(Collisions(restored)[ball.Index].LevelOnSlope, Is.EqualTo(!level), "the snapshot carries it");
        Assert.That(restored.ComputeStateHash(), Is.EqualTo(flipped.ComputeStateHash()));
    }

    [Test]
    public void SnapshotAndStateHash_CarryTurningAtImpact_OfABodyInACollision()
    {
        (CartoonWorld world, BodyId ball) = BallInItsFirstCollision();
        Assert.That(Collisions(world)[ball.Index].TurningAtImpact, Is.False, "a static floor does not turn");
        CartoonWorld flipped = CartoonWorld.FromSnapshot(Snapshot(world));
        Assert.That(flipped.ComputeStateHash(), Is.EqualTo(world.ComputeStateHash()));
        Collisions(flipped)[ball.Index].TurningAtImpact = true;

        CartoonWorld restored = CartoonWorld.FromSnapshot(Snapshot(flipped));

        Assert.That(flipped.ComputeStateHash(), Is.Not.EqualTo(world.ComputeStateHash()), "the hash counts the field");
        Assert.That(Collisions(restored)[ball.Index].TurningAtImpact, Is.True, "the snapshot carries it");
        Assert.That(restored.ComputeStateHash(), Is.EqualTo(flipped.ComputeStateHash()));
    }

    [Test]
    public void SnapshotAndStateHash_CarryGravityAtImpact_OfABodyInACollision()
    {
        (CartoonWorld world, BodyId ball) = BallInItsFirstCollision();
        Assert.That(Collisions(world)[ball.Index].GravityAtImpact, Is.EqualTo(new Vector3(0f, -9.81f, 0f)), "the gravity at impact");
        CartoonWorld turned = CartoonWorld.FromSnapshot(Snapshot(world));
        Assert.That(turned.ComputeStateHash(), Is.EqualTo(world.ComputeStateHash()));
        Collisions(turned)[ball.Index].GravityAtImpact = new Vector3(9.81f, 0f, 0f);

        CartoonWorld restored = CartoonWorld.FromSnapshot(Snapshot(turned));

        Assert.That(turned.ComputeStateHash(), Is.Not.EqualTo(world.ComputeStateHash()), "the hash counts the field");
        Assert.That(Collisions(restored)[ball.Index].GravityAtImpact, Is.EqualTo(new Vector3(9.81f, 0f, 0f)), "the snapshot carries it");
        Assert.That(restored.ComputeStateHash(), Is.EqualTo(turned.ComputeStateHash()));
    }

    [Test]
    public void SnapshotAndStateHash_CarryHoldsUnderReach_OfABodyInACollision()
    {
        (CartoonWorld world, BodyId ball) = BallInItsFirstCollision();
        Assert.That(Collisions(world)[ball.Index].HoldsUnderReach, Is.False, "a floor is no ceiling");
        CartoonWorld flipped = CartoonWorld.FromSnapshot(Snapshot(world));
        Assert.That(flipped.ComputeStateHash(), Is.EqualTo(world.ComputeStateHash()));
        Collisions(flipped)[ball.Index].HoldsUnderReach = true;

        CartoonWorld restored = CartoonWorld.FromSnapshot(Snapshot(flipped));

        Assert.That(flipped.ComputeStateHash(), Is.Not.EqualTo(world.ComputeStateHash()), "the hash counts the field");
        Assert.That(Collisions(restored)[ball.Index].HoldsUnderReach, Is.True, "the snapshot carries it");
        Assert.That(restored.ComputeStateHash(), Is.EqualTo(flipped.ComputeStateHash()));
    }

    [Test]
    public void SnapshotAndStateHash_CarryPickedUp_OfASlidingBody()
    {
        // A ball set down 1 mm above the floor moving along it at 3 m/s lands grazing and slides at once.
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());
        BodyId ball = world.CreateBody(new BodyDef { Position = new Vector3(0f, 0.501f, 0f), Velocity = new Vector3(3f, 0f, 0f) });
        int steps = 0;
        while (world.GetMode(ball) != BodyMode.Slide && steps++ < 120)
        {
            world.Step(1f / 60f);
        }

        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.Slide));
        bool pickedUp = Slides(world)[ball.Index].PickedUp;
        CartoonWorld flipped = CartoonWorld.FromSnapshot(Snapshot(world));
        Assert.That(flipped.ComputeStateHash(), Is.EqualTo(world.ComputeStateHash()));
        Slides(flipped)[ball.Index].PickedUp = !pickedUp;

        CartoonWorld restored = CartoonWorld.FromSnapshot(Snapshot(flipped));

        Assert.That(flipped.ComputeStateHash(), Is.Not.EqualTo(world.ComputeStateHash()), "the hash counts the field");
        Assert.That(Slides(restored)[ball.Index].PickedUp, Is.EqualTo(!pickedUp), "the snapshot carries it");
        Assert.That(restored.ComputeStateHash(), Is.EqualTo(flipped.ComputeStateHash()));
    }

    [Test]
    public void SnapshotAndStateHash_CarryTheRelax_OfAFreedSquash()
    {
        // Two balls landing side by side touch as they squash and their pair contact frees both (Bodies/FreedSquashTests):
        // each then relaxes from its squash.
        var world = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), BodyContacts = true, EventCapacity = 4096 });
        world.AddCollider(ColliderDef.Floor());
        BodyId ball = world.CreateBody(new BodyDef { Shape = CartoonSim.Shapes.ShapeDef.Sphere(0.12f), Position = new Vector3(-0.138f, 0.3f, 0f), Velocity = new Vector3(0f, -3f, 0f) });
        world.CreateBody(new BodyDef { Shape = CartoonSim.Shapes.ShapeDef.Sphere(0.12f), Position = new Vector3(0.138f, 0.3f, 0f), Velocity = new Vector3(0f, -3f, 0f) });
        int steps = 0;
        while (!world.IsRelaxing(ball) && steps++ < 120)
        {
            world.Step(1f / 600f);
        }

        Assert.That(world.IsRelaxing(ball), Is.True);
        RelaxState relax = Relaxes(world)[ball.Index];
        CartoonWorld flipped = CartoonWorld.FromSnapshot(Snapshot(world));
        Assert.That(flipped.ComputeStateHash(), Is.EqualTo(world.ComputeStateHash()));
        Relaxes(flipped)[ball.Index].From = relax.From + 0.01f;
        Relaxes(flipped)[ball.Index].Duration = relax.Duration * 2f;
        Relaxes(flipped)[ball.Index].Start = relax.Start - 1e-3;

        CartoonWorld restored = CartoonWorld.FromSnapshot(Snapshot(flipped));

        Assert.That(flipped.ComputeStateHash(), Is.Not.EqualTo(world.ComputeStateHash()), "the hash counts the fields");
        RelaxState carried = Relaxes(restored)[ball.Index];
        Assert.That((carried.Active, carried.From, carried.Duration, carried.Start), Is.EqualTo((true, relax.From + 0.01f, relax.Duration * 2f, relax.Start - 1e-3)), "the snapshot carries them");
        Assert.That(restored.ComputeStateHash(), Is.EqualTo(flipped.ComputeStateHash()));
    }
}
