using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Modes;

/// <summary>
/// The collision pass reads a colliding body's queue of pending contacts only in a world where some body has queued one
/// since it was created or restored (<c>ContactsQueued</c>): in any other every queue is empty. The flag must turn on at
/// the first queued contact, including in a world of one collider (where the pass runs), and a restore must set it from
/// the queues it restores.
/// </summary>
public class QueuedContactsFlagTests
{
    private const float Dt = 1f / 60f;

    [Test]
    public void ContactsQueued_StaysOff_WhileNoBodyQueuesAContact()
    {
        var world = new CartoonWorld();
        world.AddCollider(ColliderDef.Floor());
        for (int k = 0; k < 40; k++)
        {
            world.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.4f), Position = new Vector3(1.5f * k, 1f + (0.1f * k), 0f), Style = CartoonStyle.Soft.WithRestitution(1f) });
        }

        for (int step = 0; step < 240; step++)
        {
            world.Step(Dt);
            foreach (CartoonEvent e in world.Events)
            {
                Assert.That(e.Kind, Is.Not.EqualTo(CartoonEventKind.ContactQueued), $"step {step}");
            }
        }

        Assert.That(world.ContactsQueued, Is.False);
        Assert.That(world.LanePoseCount, Is.GreaterThan(40 * 20), "straight collisions posed in the lanes without reading the queues");
    }

    [Test]
    public void ContactsQueued_TurnsOn_AtTheFirstQueuedContact_AndARestoreSetsItFromTheQueues()
    {
        // WallSquashTests' pair of balls meeting 4 cm before the wall, the world's one collider: A, squashing against B,
        // queues the wall.
        CartoonWorld w = WallPair(out BodyId a);
        byte[] start = new byte[w.GetSnapshotSize()];
        w.WriteSnapshot(start);
        bool queuedOne = false;
        for (int step = 0; step < 90 && !queuedOne; step++)
        {
            Assert.That(w.ContactsQueued, Is.False, $"before any contact is queued (step {step})");
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                queuedOne |= e.Kind == CartoonEventKind.ContactQueued;
            }
        }

        Assert.That(queuedOne, Is.True, "A queued the wall");
        Assert.That(w.ContactsQueued, Is.True);

        // A world restored while a contact is queued (the pair's is served within its step): a soft ball squashing on a
        // floor 2 cm from a wall widens into it and keeps the wall queued through its squash.
        w = SquashBesideAWall(out a);
        start = new byte[w.GetSnapshotSize()];
        w.WriteSnapshot(start);
        for (int step = 0; step < 120 && w.GetPendingContactCount(a) == 0; step++)
        {
            w.Step(Dt);
        }

        Assert.That(w.GetPendingContactCount(a), Is.GreaterThan(0), "a contact held at a step's end");
        byte[] queued = new byte[w.GetSnapshotSize()];
        w.WriteSnapshot(queued);
        CartoonWorld restored = CartoonWorld.FromSnapshot(queued);
        Assert.That(restored.GetPendingContactCount(a), Is.GreaterThan(0));
        Assert.That(restored.ContactsQueued, Is.True, "a world restored with a contact queued");

        restored.Restore(start);
        Assert.That(restored.ContactsQueued, Is.False, "restored to the start, where no queue holds anything");
        restored.Restore(queued);
        Assert.That(restored.ContactsQueued, Is.True, "and back");
    }

    private static CartoonWorld SquashBesideAWall(out BodyId ball)
    {
        var w = new CartoonWorld();
        w.AddCollider(ColliderDef.Floor());
        w.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(0.52f, 0f, 0f)));
        ball = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.5f), Position = new Vector3(0f, 2f, 0f), Style = CartoonStyle.Soft });
        return w;
    }

    private static CartoonWorld WallPair(out BodyId a)
    {
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, Deformation = DeformationMode.Planar, BodyContacts = true, EventCapacity = 1024 });
        w.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(1f, 0f, 0f)));
        a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.45f), Position = new Vector3(-0.45f, 0f, 0f), Velocity = new Vector3(1.9824558f, 0.26432745f, 0f), Style = CartoonStyle.Rigid, Density = 2.0196078f });
        w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.3f), Position = new Vector3(-6.6772835f, -0.12875801f, 0f), Velocity = new Vector3(12.989612f, 0.51958452f, 0f), Style = CartoonStyle.Stiff, Density = 4f });
        return w;
    }
}
