using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>A gravity component too small to matter must not hide a straight-line approach from the clearance test.</summary>
public class TinyGravityTests
{
    [Test]
    public void Body_HitsCeiling_WhenGravityAlongTheNormalIsTiny()
    {
        // Found by the random worlds (seed 0000c3-Xy093): a body rising at 7 m/s under gravity (0, 3e-37, -9.81) was
        // judged clear of a ceiling for a quarter second (the textbook quadratic gave 0 / 3e-37 for its linear root) and
        // flew through it. The ceiling is 2.2 m above: the stretched ball reaches it in about 0.2 s, inside the quarter second.
        var scene = new Scene(new WorldDef { Gravity = new Vector3(0f, 3e-37f, -9.81f) });
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, 2.2f, 0f)));
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0f, 0f, 0f), Velocity = new Vector3(0f, 7f, 0f), Style = CartoonStyle.Figure1 });
        int impacts = 0;
        double minGap = scene.StepAndWatch(ball, 1f / 144f, 144, _ => impacts += scene.Count(ball, CartoonEventKind.Impact));
        Assert.That(minGap, Is.GreaterThanOrEqualTo(-1e-4), "never through the ceiling");
        Assert.That(impacts, Is.EqualTo(1), "it hit the ceiling once");
    }
}
