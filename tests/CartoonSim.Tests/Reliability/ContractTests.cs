using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 22 (core parts): small contract gaps.</summary>
public class ContractTests
{
    [Test]
    public void TimeAt_RejectsNaN_NamingAlpha()
    {
        var world = new CartoonWorld();
        world.Step(0.5f);
        var e = Assert.Throws<ArgumentOutOfRangeException>(() => world.TimeAt(float.NaN));
        Assert.That(e!.ParamName, Is.EqualTo("alpha"));
        Assert.That(world.TimeAt(-3f), Is.EqualTo(0.0), "clamped below");
        Assert.That(world.TimeAt(7f), Is.EqualTo(0.5), "clamped above");
        Assert.That(world.TimeAt(float.PositiveInfinity), Is.EqualTo(0.5));
    }

    [Test]
    public void HalfSpace_NormalisesHugeNormal_ToAUnitNormal()
    {
        ColliderDef def = ColliderDef.HalfSpace(new Vector3(0f, 1e20f, 0f), Vector3.Zero);
        Assert.That(def.Normal, Is.EqualTo(Vector3.UnitY));
        ColliderDef tilted = ColliderDef.HalfSpace(new Vector3(3e38f, 3e38f, 0f), Vector3.Zero);
        Assert.That(tilted.Normal.Length(), Is.EqualTo(1f).Within(1e-6f));
        Assert.That(tilted.Normal.X, Is.EqualTo(tilted.Normal.Y));
        ColliderDef tiny = ColliderDef.HalfSpace(new Vector3(0f, 0f, 1e-40f), Vector3.Zero);
        Assert.That(tiny.Normal, Is.EqualTo(Vector3.UnitZ));
        var e = Assert.Throws<ArgumentOutOfRangeException>(() => ColliderDef.HalfSpace(Vector3.Zero, Vector3.Zero));
        Assert.That(e!.ParamName, Is.EqualTo("normal"));
    }

    [Test]
    public void Floor_RejectsNaN_NamingHeight()
    {
        var e = Assert.Throws<ArgumentOutOfRangeException>(() => ColliderDef.Floor(float.NaN));
        Assert.That(e!.ParamName, Is.EqualTo("height"));
        Assert.Throws<ArgumentOutOfRangeException>(() => ColliderDef.Floor(float.PositiveInfinity));
    }

    [Test]
    public void BodyCapacity_AboveMaxInitialCapacity_IsRejected()
    {
        var e = Assert.Throws<ArgumentOutOfRangeException>(() => _ = new CartoonWorld(new WorldDef { BodyCapacity = 1 << 24 }));
        Assert.That(e!.ParamName, Is.EqualTo("def.BodyCapacity"));
        Assert.That(e.Message, Does.Contain(CartoonWorld.MaxInitialCapacity.ToString(System.Globalization.CultureInfo.InvariantCulture)));
        Assert.Throws<ArgumentOutOfRangeException>(() => _ = new CartoonWorld(new WorldDef { ColliderCapacity = (1 << 20) + 1 }));
        Assert.Throws<ArgumentOutOfRangeException>(() => _ = new CartoonWorld(new WorldDef { EventCapacity = int.MaxValue }));
    }
}
