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

    [Test]
    public void Body_KeepsUpWithTheWorld_WhenGravitySquaredUnderflowsInFloat()
    {
        // Found by the soak (seed aGKWbi8Ole91): gravity set to (1.5e-30, 5.4e-30, 0) in a planar world whose bodies stood
        // still beside a box. |g|² underflows to 0 in float, so the free motion bound computed its jump time as 0 / 0 (NaN)
        // and divided gravity by a zero length: every search stalled at once and the bodies lagged, frozen, for ever.
        var scene = new Scene(new WorldDef { Gravity = Vector3.Zero, Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.Box(new Vector3(-0.5f, 0f, 0f), new Vector3(0.75f, 0.8f, 1f)));
        BodyId ball = scene.Body(new BodyDef { Shape = Shapes.ShapeDef.Sphere(0.025f), Position = new Vector3(0.25f + 0.025f + 5e-6f, 0f, 0f) });
        scene.World.Step(1f / 240f);
        scene.World.Gravity = new Vector3(1.4596859e-30f, 5.425507e-30f, 0f);
        for (int k = 0; k < 24; k++)
        {
            scene.World.Step(1f / 240f);
            Assert.That(scene.World.IsLagging(ball), Is.False, $"step {k}: the ball lags at {scene.World.BodyClock(ball)} s, world at {scene.World.Time} s");
        }

        Assert.That(scene.World.GetPose(ball).Center.X, Is.EqualTo(0.275005f).Within(1e-6f), "it stays where it stood");
    }
}
