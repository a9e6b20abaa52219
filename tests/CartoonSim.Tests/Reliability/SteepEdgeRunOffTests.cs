using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>
/// Soak world <c>3HFRtswnzXi1</c>: a rigid diamond hull sliding at 0.59 m/s along a diamond hull's top face, 1.6 degrees
/// off level, ran off the face's end on a steep path at its apex. The start turn stands such a body upright, kept out
/// of colliders; the face it was leaving cut that turn to about half, and the half-turned pose, held, put another corner
/// on the face while gravity pulled it down: the flight met the face at once at zero speed, the slide that followed ran
/// off the same end, and so on every 1.6 ns, for ever (CatchesUp). A steep start turn cut short now keeps the ordinary
/// start turn, held, and stands the body upright once it clears.
/// </summary>
public class SteepEdgeRunOffTests
{
    private static readonly Vector3 Normal = Vector3.Normalize(new Vector3(-0.028371038f, 0.9995975f, 0f));
    private static readonly Vector3 Start = new(-0.13f, 0.0902f, 0f);

    [TestCase(1.6f)]
    [TestCase(1.8f)]
    [TestCase(2.0f)]
    public void RigidHull_FliesOffTheFaceEnd_WhenItsUprightStartTurnIsCutShort(float speed)
    {
        // The soak world's two hulls (planar, g = 9.81 m/s² down): the collider a 0.22 x 0.36 m diamond turned 60.6
        // degrees, its top face (normal (-0.02837, 0.99960)) 0.21 m long from (-0.159, 0.089) up to (0.054, 0.095); the
        // body a 0.069 x 0.047 m diamond set on that face at x = -0.13, its long axis along the face, sliding up it at
        // `speed` (over SteepSpeed, 9.81 / 2 pi = 1.56 m/s, so it starts along its velocity). Friction (0.5) slows it
        // to 0.83-1.4 m/s at the face's end: under SteepSpeed, and 1.6 degrees up it leaves within a quarter of its
        // window (at 0.83 m/s, W = sqrt(0.83 · 9.81 / 2 pi) = 1.14 m/s; 0.83 · 0.0284 = 0.024 m/s up) of its apex.
        (Scene scene, BodyId body) = Build(speed);
        int slideEnds = 0;
        double deepest = double.PositiveInfinity;
        for (int k = 0; k < 240; k++)
        {
            scene.World.Step(1f / 240f);
            slideEnds += scene.Count(body, CartoonEventKind.SlideEnded);
            deepest = Math.Min(deepest, scene.MinGap(body));
            Assert.That(scene.World.IsLagging(body), Is.False, $"lagging after step {k} (t = {scene.World.Time:R}, {scene.World.Events.Length} events)");
        }

        BodyMotion m = scene.World.GetMotion(body);
        TestContext.Out.WriteLine($"slide ends {slideEnds}, centre {m.Center}, velocity {m.Velocity}, mode {scene.World.GetMode(body)}");
        // Before the fix it met the face again at zero speed and ran off its end again every 1.6 ns from the first end
        // of the slide on (96 events a step, lagging from then on).
        Assert.That(slideEnds, Is.EqualTo(1), "slides ended");
        Assert.That(scene.World.GetMode(body), Is.EqualTo(BodyMode.FreeSpace));
        Assert.That(m.Center.Y, Is.LessThan(-3f), "fallen past the ledge after 1 s");
        Assert.That(deepest, Is.GreaterThan(-1e-4), "the deepest it went into the ledge");
    }

    /// <summary>The soak world's ledge and the diamond set sliding along its top face at <paramref name="speed"/>.</summary>
    internal static (Scene Scene, BodyId Body) Build(float speed)
    {
        var scene = new Scene(new WorldDef { Deformation = DeformationMode.Planar });
        Vector3[] ledge =
        [
            new(0f, 0.182178885f, 0f), new(0.109465376f, 0f, 0f), new(0f, 0f, -1f), new(0f, 0f, 1f),
            new(-0.109465376f, 0f, 0f), new(0f, -0.182178885f, 0f), new(0.0547326878f, 0.0910894424f, 0.5f),
        ];
        scene.Add(ColliderDef.ConvexHull(ledge, Vector3.Zero, new Quaternion(0f, 0f, 0.504719496f, 0.863283396f)));
        Vector3[] diamond =
        [
            new(0f, 0f, -0.041858092f), new(0f, 0.0233599879f, 0f), new(0.0345680527f, 0f, 0f), new(0f, 0f, 0.041858092f),
            new(0f, -0.0233599879f, 0f), new(-0.0345680527f, 0f, 0f), new(-0.0158175118f, 0.0106047038f, 0.0143810445f),
        ];
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.ConvexHull(diamond),
            Position = Start + (0.0233599879f + 1e-5f) * Normal,
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, -MathF.Atan2(Normal.X, Normal.Y)),
            Velocity = speed * new Vector3(Normal.Y, -Normal.X, 0f),
            Style = CartoonStyle.Rigid,
        });
        return (scene, body);
    }
}
