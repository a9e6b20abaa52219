using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>A body created inside colliders whose separating pushes cancel is placed clear of all of them.</summary>
public class PlacementTests
{
    [Test]
    public void CreatedBody_IsPushedClearAlongOneDirection_WhenTheSeparatingPushesCancel()
    {
        // Planar, no gravity. Slab A: x in ±0.5, y in ±0.32; box B: x in [0.4, 1.2], y in ±0.35 (they overlap). A rigid
        // 0.2 m ball at (0.3, 0): A's shortest way out is +x (0.4, to x = 0.7, inside B); B's is then -x (0.5, back to
        // x = 0.2, inside A), whose shortest way out is +x again, for ever. The shortest push along one direction that
        // clears both: +-y, 0.32 + 0.2 = 0.52 out of A, then 0.35 - 0.32 = 0.03 more past B's corner (at y = 0.52 the
        // ball's centre is sqrt(0.1² + 0.17²) = 0.197 m from B's corner (0.4, 0.35), under its radius): 0.55 m in all.
        // (Up and to the left costs more: at 5 degrees off +y, 0.588 m.)
        var scene = new Scene(new WorldDef { Gravity = Vector3.Zero, Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.Box(Vector3.Zero, new Vector3(0.5f, 0.32f, 1f)));
        scene.Add(ColliderDef.Box(new Vector3(0.8f, 0f, 0f), new Vector3(0.4f, 0.35f, 1f)));
        BodyId ball = scene.Body(new BodyDef { Shape = ShapeDef.Sphere(0.2f), Style = CartoonStyle.Rigid, Position = new Vector3(0.3f, 0f, 0f) });
        scene.World.Step(1f / 60f);
        BodyPose pose = scene.World.GetPose(ball);
        TestContext.Out.WriteLine($"placed at {pose.Center}; gaps {scene.Gap(ball, 0):E3}, {scene.Gap(ball, 1):E3}");
        Assert.That(pose.Center.X, Is.EqualTo(0.3f).Within(1e-4f));
        Assert.That(MathF.Abs(pose.Center.Y), Is.EqualTo(0.55f).Within(1e-3f));
        Assert.That(scene.Gap(ball, 0), Is.GreaterThanOrEqualTo(-1e-4));
        Assert.That(scene.Gap(ball, 1), Is.GreaterThanOrEqualTo(-1e-4));
    }

    [Test]
    public void CreatedCylinder_NeverCollidesInsideTheBoxes_WhenCreatedInASlabThatOverlapsAnother()
    {
        // Soak world 6VnZvnZ6_Nq2, cut down: an eight-sided cylinder created inside a thin slab (thinner than the body) that overlaps a
        // second box, thrown up at 19 m/s. Its push out of the slab (+x, the stretched body is longer than wide) landed in
        // the second box and back: it collided inside both, up to 0.49 m deep for 0.1 s.
        var scene = new Scene(new WorldDef { Deformation = DeformationMode.Planar });
        const float Half = 2.1908658f;
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-Half, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(Half, 0f, 0f)));
        scene.Add(ColliderDef.HalfSpace(Vector3.UnitY, new Vector3(0f, -Half, 0f)));
        scene.Add(ColliderDef.HalfSpace(-Vector3.UnitY, new Vector3(0f, Half, 0f)));
        scene.Add(ColliderDef.Box(new Vector3(-1.2728505E-37f, 0f, 0f), new Vector3(0.5055844f, 0.077222094f, 1f)));
        scene.Add(ColliderDef.Box(new Vector3(0.80150455f, 0f, 0f), new Vector3(0.40710923f, 0.079651356f, 1f)));
        var style = new CartoonStyle(0.9777778f, 3f, 1f, 0.6713569f, 8f, 0.25f);
        BodyId body = scene.Body(new BodyDef { Shape = ShapeDef.Cylinder(0.22580644f, 0.21598506f, 8), Style = style, Position = new Vector3(-3.161583E-39f, 0f, 0f), Velocity = new Vector3(0f, 19.153027f, 0f) });
        double worst = double.PositiveInfinity;
        for (int k = 0; k < 144; k++)
        {
            scene.World.Step(1f / 144f);
            worst = Math.Min(worst, scene.MinGap(body, out _));
        }

        TestContext.Out.WriteLine($"smallest gap over 1 s: {worst:E3} m");
        Assert.That(worst, Is.GreaterThanOrEqualTo(-1e-4));
    }
}
