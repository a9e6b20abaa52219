using System;
using System.Numerics;
using NUnit.Framework;

namespace CartoonSim.Tests.Driven;

/// <summary>
/// HostContacts turns the contacts a host lists every tick into reports: a contact with an object not touched at the last
/// tick is an impact at the host's velocity of the last tick relative to the other object, every contact a plane.
/// </summary>
public class HostContactsTests
{
    private static readonly Vector3 Floor = Vector3.Zero;

    private static (CartoonWorld World, BodyId Ball, HostContacts Contacts) FallingBall()
    {
        var world = new CartoonWorld(new WorldDef());
        BodyId ball = world.CreateDrivenBody(new DrivenBodyDef { Position = new Vector3(0f, 1f, 0f), Velocity = new Vector3(0f, -10f, 0f) });
        var contacts = new HostContacts(world, ball);
        contacts.Drive(new Vector3(0f, 0.6f, 0f), new Vector3(0f, -10f, 0f), Quaternion.Identity);
        world.Step(1f / 60f);
        return (world, ball, contacts);
    }

    private static int Impacts(CartoonWorld world, out float speed)
    {
        int count = 0;
        speed = float.NaN;
        foreach (CartoonEvent e in world.Events)
        {
            if (e.Kind == CartoonEventKind.Impact)
            {
                count++;
                speed = e.Speed;
            }
        }

        return count;
    }

    [Test]
    public void NewContact_IsAnImpact_AtTheHostVelocityOfTheLastTick()
    {
        var (world, ball, contacts) = FallingBall();
        // The host bounced in its own step: it now rises at 5 m/s, touching the floor (object 7).
        contacts.Touch(7, Floor, Vector3.UnitY, Vector3.Zero);
        Assert.That(world.QueuedReportCount, Is.EqualTo(2), "a new contact: an impact and a plane");
        contacts.Drive(new Vector3(0f, 0.5f, 0f), new Vector3(0f, 5f, 0f), Quaternion.Identity);
        world.Step(1f / 60f);

        Assert.That(Impacts(world, out float speed), Is.EqualTo(1));
        Assert.That(speed, Is.EqualTo(10f).Within(1e-5f), "the approach is the velocity of the last tick, -10 m/s, along the normal");
        Assert.That(world.GetMode(ball), Is.EqualTo(BodyMode.Collision));
        Assert.That(contacts.TouchingCount, Is.EqualTo(1));
    }

    [Test]
    public void ContinuingContact_IsOnlyAPlane_AndALeftContactIsNewAgain()
    {
        var (world, _, contacts) = FallingBall();
        contacts.Touch(7, Floor, Vector3.UnitY, Vector3.Zero);
        contacts.Drive(new Vector3(0f, 0.5f, 0f), new Vector3(0f, 5f, 0f), Quaternion.Identity);
        world.Step(1f / 60f);

        contacts.Touch(7, Floor, Vector3.UnitY, Vector3.Zero);
        Assert.That(world.QueuedReportCount, Is.EqualTo(1), "still touching: the plane only");
        contacts.Drive(new Vector3(0f, 0.58f, 0f), new Vector3(0f, 4.8f, 0f), Quaternion.Identity);
        world.Step(1f / 60f);
        Assert.That(Impacts(world, out _), Is.Zero);

        contacts.Drive(new Vector3(0f, 0.66f, 0f), new Vector3(0f, 4.6f, 0f), Quaternion.Identity);
        Assert.That(contacts.TouchingCount, Is.Zero, "a tick without the contact ends it");
        world.Step(1f / 60f);
        contacts.Touch(7, Floor, Vector3.UnitY, Vector3.Zero);
        Assert.That(world.QueuedReportCount, Is.EqualTo(2), "touching again is a new impact");
    }

    [Test]
    public void Impact_IsRelativeToTheOtherObjectsVelocity()
    {
        var (world, _, contacts) = FallingBall();
        // A platform rising at 2 m/s meets the ball falling at 10: they approach at 12 m/s.
        contacts.Touch(3, Floor, Vector3.UnitY, new Vector3(0f, 2f, 0f));
        contacts.Drive(new Vector3(0f, 0.5f, 0f), new Vector3(0f, 6f, 0f), Quaternion.Identity);
        world.Step(1f / 60f);
        Assert.That(Impacts(world, out float speed), Is.EqualTo(1));
        Assert.That(speed, Is.EqualTo(12f).Within(1e-5f));
    }

    [Test]
    public void Constructor_RejectsBodies_ThatAreNotLiveDrivenBodies()
    {
        var world = new CartoonWorld(new WorldDef());
        BodyId plain = world.CreateBody(new BodyDef());
        BodyId stale = world.CreateDrivenBody(new DrivenBodyDef());
        world.DestroyBody(stale);
        foreach (BodyId bad in new[] { plain, stale, default })
        {
            var e = Assert.Throws<ArgumentException>(() => _ = new HostContacts(world, bad), bad.ToString());
            Assert.That(e!.ParamName, Is.EqualTo("body"));
        }

        Assert.Throws<ArgumentNullException>(() => _ = new HostContacts(null!, plain));
    }

    [Test]
    public void Touch_RejectsANormalThatIsNotUnit_AndQueuesNothing()
    {
        var (world, _, contacts) = FallingBall();
        var e = Assert.Throws<ArgumentOutOfRangeException>(() => contacts.Touch(7, Floor, new Vector3(0f, 2f, 0f), Vector3.Zero));
        Assert.That(e!.ParamName, Is.EqualTo("normal"));
        Assert.That(world.QueuedReportCount, Is.Zero);
        Assert.That(contacts.TouchingCount, Is.Zero);
    }
}
