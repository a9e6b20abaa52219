using System;
using System.Numerics;
using NUnit.Framework;

namespace CartoonSim.Tests.Driven;

/// <summary>Bad input to the driven API: an ArgumentException naming the parameter, and the world unchanged.</summary>
public class DrivenValidationTests
{
    private static (CartoonWorld World, BodyId Body) Ball()
    {
        var world = new CartoonWorld();
        BodyId body = world.CreateDrivenBody(new DrivenBodyDef { Position = new Vector3(0f, 2f, 0f) });
        world.Drive(body, new Vector3(0f, 2f, 0f), new Vector3(1f, 0f, 0f));
        world.Step(1f / 60f);
        return (world, body);
    }

    private static void AssertUnchangedAfterAStep(CartoonWorld world, BodyId body)
    {
        // Driven as before the rejected call: the pose after the next step is the one an untouched world gives.
        world.Step(1f / 60f);
        BodyPose pose = world.GetPose(body);
        Assert.That(pose.Center, Is.EqualTo(new Vector3(0f, 2f, 0f)));
        Assert.That(pose.Stretch, Is.EqualTo(1.2f / 1.1f).Within(1e-6f));
        Assert.That(world.Events.Length, Is.Zero);
    }

    [TestCase(float.NaN, "position")]
    [TestCase(float.PositiveInfinity, "position")]
    [TestCase(2e7f, "position")]
    public void Drive_RejectsPosition_NonFiniteOrOutOfRange(float x, string name)
    {
        var (world, body) = Ball();
        var e = Assert.Throws<ArgumentOutOfRangeException>(() => world.Drive(body, new Vector3(x, 0f, 0f), Vector3.Zero));
        Assert.That(e!.ParamName, Is.EqualTo(name));
        AssertUnchangedAfterAStep(world, body);
    }

    [TestCase(float.NaN)]
    [TestCase(2e5f)]
    public void Drive_RejectsVelocity_NonFiniteOrTooFast(float vx)
    {
        var (world, body) = Ball();
        var e = Assert.Throws<ArgumentOutOfRangeException>(() => world.Drive(body, Vector3.Zero, new Vector3(vx, 0f, 0f)));
        Assert.That(e!.ParamName, Is.EqualTo("velocity"));
        AssertUnchangedAfterAStep(world, body);
    }

    [Test]
    public void Drive_RejectsOrientation_NotUnit()
    {
        var (world, body) = Ball();
        var e = Assert.Throws<ArgumentOutOfRangeException>(() => world.Drive(body, Vector3.Zero, Vector3.Zero, new Quaternion(0f, 0f, 0f, 2f)));
        Assert.That(e!.ParamName, Is.EqualTo("orientation"));
        AssertUnchangedAfterAStep(world, body);
    }

    [Test]
    public void Drive_RejectsHandles_StaleForeignNullOrNotDriven()
    {
        var (world, body) = Ball();
        var other = new CartoonWorld();
        BodyId foreign = other.CreateDrivenBody(new DrivenBodyDef());
        BodyId plain = world.CreateBody(new BodyDef { Position = new Vector3(5f, 5f, 5f) });
        BodyId stale = world.CreateDrivenBody(new DrivenBodyDef());
        world.DestroyBody(stale);
        foreach (BodyId bad in new[] { default, foreign, plain, stale })
        {
            var e = Assert.Throws<ArgumentException>(() => world.Drive(bad, Vector3.Zero, Vector3.Zero), bad.ToString());
            Assert.That(e!.ParamName, Is.EqualTo("body"));
            Assert.Throws<ArgumentException>(() => world.ReportImpact(bad, Vector3.Zero, Vector3.UnitY, -Vector3.UnitY));
        }

        world.DestroyBody(plain);
        AssertUnchangedAfterAStep(world, body);
    }

    [Test]
    public void ReportImpact_RejectsNormal_NotUnit_AndQueuesNothing()
    {
        var (world, body) = Ball();
        var e = Assert.Throws<ArgumentOutOfRangeException>(() => world.ReportImpact(body, Vector3.Zero, new Vector3(0f, 2f, 0f), -Vector3.UnitY));
        Assert.That(e!.ParamName, Is.EqualTo("normal"));
        e = Assert.Throws<ArgumentOutOfRangeException>(() => world.ReportContact(body, Vector3.Zero, new Vector3(float.NaN, 1f, 0f)));
        Assert.That(e!.ParamName, Is.EqualTo("normal"));
        Assert.That(world.QueuedReportCount, Is.Zero);
        AssertUnchangedAfterAStep(world, body);
    }

    [TestCase("point")]
    [TestCase("velocityIn")]
    [TestCase("velocityOut")]
    public void ReportImpact_RejectsNonFiniteValues(string name)
    {
        var (world, body) = Ball();
        Vector3 nan = new(float.NaN, 0f, 0f);
        var e = Assert.Throws<ArgumentOutOfRangeException>(() => world.ReportImpact(
            body, name == "point" ? nan : Vector3.Zero, Vector3.UnitY, name == "velocityIn" ? nan : -Vector3.UnitY, name == "velocityOut" ? nan : Vector3.UnitY));
        Assert.That(e!.ParamName, Is.EqualTo(name));
        Assert.That(world.QueuedReportCount, Is.Zero);
        AssertUnchangedAfterAStep(world, body);
    }

    [Test]
    public void ReportImpact_IsRejected_ForABodyWhoseContactsComeFromColliders()
    {
        var world = new CartoonWorld();
        BodyId body = world.CreateDrivenBody(new DrivenBodyDef { ContactSource = ContactSource.Colliders });
        var e = Assert.Throws<ArgumentException>(() => world.ReportImpact(body, Vector3.Zero, Vector3.UnitY, -Vector3.UnitY));
        Assert.That(e!.ParamName, Is.EqualTo("body"));
        Assert.That(e.Message, Does.Contain("ContactSource.Colliders"));
    }

    [Test]
    public void MotionSetters_RejectADrivenBody_NamingIt()
    {
        var (world, body) = Ball();
        Assert.That(Assert.Throws<ArgumentException>(() => world.SetVelocity(body, Vector3.One))!.ParamName, Is.EqualTo("body"));
        Assert.That(Assert.Throws<ArgumentException>(() => world.AddVelocity(body, Vector3.One))!.ParamName, Is.EqualTo("body"));
        Assert.That(Assert.Throws<ArgumentException>(() => world.SetPosition(body, Vector3.One))!.ParamName, Is.EqualTo("body"));
        AssertUnchangedAfterAStep(world, body);
    }

    [Test]
    public void CreateDrivenBody_RejectsBadDefs_AndCreatesNothing()
    {
        var world = new CartoonWorld();
        var e = Assert.Throws<ArgumentOutOfRangeException>(() => world.CreateDrivenBody(new DrivenBodyDef { Position = new Vector3(float.NaN, 0f, 0f) }));
        Assert.That(e!.ParamName, Is.EqualTo("def.Position"));
        e = Assert.Throws<ArgumentOutOfRangeException>(() => world.CreateDrivenBody(new DrivenBodyDef { ContactSource = (ContactSource)7 }));
        Assert.That(e!.ParamName, Is.EqualTo("def.ContactSource"));
        Assert.That(Assert.Throws<ArgumentException>(() => world.CreateDrivenBody(new DrivenBodyDef { Style = default }))!.ParamName, Is.EqualTo("def.Style"));
        Assert.That(world.BodyCount, Is.Zero);
    }

    [Test]
    public void IsDriven_TellsDrivenFromPlainBodies()
    {
        var world = new CartoonWorld();
        Assert.That(world.IsDriven(world.CreateDrivenBody(new DrivenBodyDef())), Is.True);
        Assert.That(world.IsDriven(world.CreateBody(new BodyDef())), Is.False);
    }
}
