using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.World;

public class ValidationTests
{
    [TestCase(0f)]
    [TestCase(-0.016f)]
    [TestCase(float.NaN)]
    [TestCase(float.PositiveInfinity)]
    [TestCase(4000f)]
    public void Step_Throws_WhenDtIsNotPositiveFinite(float dt)
    {
        var world = new CartoonWorld();
        BodyId body = world.CreateBody(new BodyDef { Velocity = new Vector3(1f, 2f, 3f) });
        var ex = Assert.Throws<ArgumentOutOfRangeException>(() => world.Step(dt));
        Assert.That(ex!.ParamName, Is.EqualTo("dt"));
        Assert.That(ex.Message, Does.Contain("(0, 3600]"));
        Assert.That(world.Time, Is.EqualTo(0.0));
        Assert.That(world.GetMotion(body).Center, Is.EqualTo(Vector3.Zero));
    }

    [TestCase(-0.1f, "restitution")]
    [TestCase(1.5f, "restitution")]
    [TestCase(float.NaN, "restitution")]
    public void Style_Throws_WhenRestitutionOutOfRange(float r, string name)
    {
        var ex = Assert.Throws<ArgumentOutOfRangeException>(() => _ = new CartoonStyle(r, 2f, 0.5f, 0.1f, 1f, 0.5f));
        Assert.That(ex!.ParamName, Is.EqualTo(name));
        Assert.That(ex.Message, Does.Contain("[0, 1]"));
    }

    [Test]
    public void Style_Throws_ForEachOutOfRangeParameter()
    {
        Assert.That(() => new CartoonStyle(0.5f, 0.9f, 0.5f, 0.1f, 1f, 0.5f), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("maxStretch"));
        Assert.That(() => new CartoonStyle(0.5f, 2f, 0f, 0.1f, 1f, 0.5f), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("minSquash"));
        Assert.That(() => new CartoonStyle(0.5f, 2f, 1.2f, 0.1f, 1f, 0.5f), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("minSquash"));
        Assert.That(() => new CartoonStyle(0.5f, 2f, 0.5f, -1f, 1f, 0.5f), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("stretchRate"));
        Assert.That(() => new CartoonStyle(0.5f, 2f, 0.5f, 0.1f, 0f, 0.5f), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("squashRate"));
        Assert.That(() => new CartoonStyle(0.5f, 2f, 0.5f, 0.1f, 1f, float.PositiveInfinity), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("restSpeed"));
    }

    [Test]
    public void CreateBody_Throws_AndCreatesNothing_WhenDefIsInvalid()
    {
        var world = new CartoonWorld();
        Assert.That(() => world.CreateBody(new BodyDef { Position = new Vector3(float.NaN, 0f, 0f) }), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("def.Position"));
        Assert.That(() => world.CreateBody(new BodyDef { Velocity = new Vector3(0f, float.PositiveInfinity, 0f) }), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("def.Velocity"));
        Assert.That(() => world.CreateBody(new BodyDef { Orientation = new Quaternion(0f, 0f, 0f, 2f) }), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("def.Orientation"));
        Assert.That(() => world.CreateBody(new BodyDef { Style = default }), Throws.ArgumentException.With.Property("ParamName").EqualTo("def.Style"));
        Assert.That(() => world.CreateBody(new BodyDef { Shape = default }), Throws.ArgumentException.With.Property("ParamName").EqualTo("def.Shape"));
        Assert.That(world.BodyCount, Is.EqualTo(0));
    }

    [Test]
    public void Shapes_Throw_WhenDimensionsInvalid()
    {
        Assert.That(() => ShapeDef.Sphere(0f), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("radius"));
        Assert.That(() => ShapeDef.Sphere(float.NaN), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("radius"));
        Assert.That(() => ShapeDef.Box(new Vector3(1f, -1f, 1f)), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("halfExtents"));
        Assert.That(() => ShapeDef.Cylinder(1f, 1f, 2), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("sides"));
        Assert.That(() => ShapeDef.Cylinder(1f, float.PositiveInfinity), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("halfLength"));
    }

    [Test]
    public void WorldDef_Throws_WhenGravityNotFinite()
    {
        Assert.That(() => new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, float.NaN, 0f) }), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("def.Gravity"));
        Assert.That(() => new CartoonWorld(new WorldDef { BodyCapacity = -1 }), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("def.BodyCapacity"));
        Assert.That(() => new CartoonWorld(new WorldDef { Deformation = DeformationMode.Planar, Gravity = new Vector3(0f, -9.81f, 1f) }), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("def.Gravity"));
    }

    [Test]
    public void SetVelocity_Throws_AndKeepsState_WhenNotFinite()
    {
        var world = new CartoonWorld();
        BodyId body = world.CreateBody(new BodyDef { Velocity = new Vector3(1f, 0f, 0f) });
        Assert.That(() => world.SetVelocity(body, new Vector3(float.NaN, 0f, 0f)), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("velocity"));
        Assert.That(world.GetMotion(body).Velocity, Is.EqualTo(new Vector3(1f, 0f, 0f)));
    }

    [Test]
    public void Planar_Throws_WhenVelocityLeavesPlane()
    {
        var world = new CartoonWorld(new WorldDef { Deformation = DeformationMode.Planar });
        Assert.That(() => world.CreateBody(new BodyDef { Velocity = new Vector3(1f, 0f, 1f) }), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("def.Velocity"));
    }

    [Test]
    public void Gravity_Throws_WhenSetToNaN_AndKeepsOldValue()
    {
        var world = new CartoonWorld();
        Assert.That(() => world.Gravity = new Vector3(float.NaN, 0f, 0f), Throws.InstanceOf<ArgumentOutOfRangeException>());
        Assert.That(world.Gravity, Is.EqualTo(new Vector3(0f, -9.81f, 0f)));
    }

    [Test]
    public void ColliderDef_Throws_WhenNormalIsZero() =>
        Assert.That(() => ColliderDef.HalfSpace(Vector3.Zero, Vector3.Zero), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("normal"));

    [Test]
    public void AddCollider_Throws_WhenDefIsDefault()
    {
        var world = new CartoonWorld();
        Assert.That(() => world.AddCollider(default), Throws.InstanceOf<ArgumentException>());
        Assert.That(world.ColliderCount, Is.EqualTo(0));
    }
}
