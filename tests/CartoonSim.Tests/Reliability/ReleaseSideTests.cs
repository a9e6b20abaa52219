using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>A body re-velocitied out of a contact and stretched into the collider it was on leaves it back the way it was on it.</summary>
public class ReleaseSideTests
{
    // Soak world cTy9prlvozf1, cut down: a planar box whose top face is at y = -0.67314766, its left face at x = 0.6098628,
    // and a thin diamond hull beside it whose right tip (0.4998792, -0.0538269) is 11 cm left of the box's face.
    private const float BoxTop = -1.3395013f + 0.66635364f;

    [Test]
    public void RestingCylinder_StaysOverItsBox_WhenSetMovingIntoIt()
    {
        var scene = new Scene(new WorldDef { Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.Box(new Vector3(0.8714839f, -1.3395013f, 0f), new Vector3(0.26162115f, 0.66635364f, 1f)));
        Vector3[] diamond =
        {
            new(0.4998792f, 0f, -1f), new(-0.4998792f, 0f, -1f), new(0f, 0.18659995f, -1f), new(0f, -0.18659995f, -1f),
            new(0.4998792f, 0f, 1f), new(-0.4998792f, 0f, 1f), new(0f, 0.18659995f, 1f), new(0f, -0.18659995f, 1f),
        };
        scene.Add(ColliderDef.ConvexHull(diamond, new Vector3(0f, -0.053826913f, 0f), Quaternion.Identity));
        var style = new CartoonStyle(0f, 2.0461538f, 0.7263158f, 0.42771077f, 14f, 0.20930232f);
        const float radius = 0.16349259f, halfLength = 0.3478261f;
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Cylinder(radius, halfLength),
            Style = style,
            Position = new Vector3(0.84674007f, BoxTop + halfLength + 1e-3f, 0f),
            Orientation = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, -MathF.PI / 2f),
        });
        for (int k = 0; k < 60 && scene.World.GetMode(body) != BodyMode.Rest; k++)
        {
            scene.World.Step(1f / 240f);
        }

        Assert.That(scene.World.GetMode(body), Is.EqualTo(BodyMode.Rest), "standing on its end on the box, 0.24 m from its left face");
        Vector3 resting = scene.World.GetPose(body).Center;

        // 8.12 m/s, 10.8 degrees left of straight down: stretched at once to s = 1.812239 along (-0.18729, -0.98230), its
        // half length 0.63034 and its radius across 0.090216; it reaches 0.63034 * 0.98230 + 0.090216 * 0.18729 = 0.636085 m
        // below its centre, 0.31 m into the box. Leaving the box back along the rest's normal (+y) puts its lowest point
        // on the top face, half the contact skin (5e-6 m) above it; the shortest way out was 0.25 m left, off the box,
        // beside the hull it does not fit by (0.18 m wide stretched, 0.33 m at rest, in an 11 cm gap).
        scene.World.SetVelocity(body, new Vector3(-1.5205468f, -7.974844f, 0f));
        BodyPose placed = scene.World.GetPose(body);
        TestContext.Out.WriteLine($"rest {resting} -> pushed to {placed.Center}, s = {placed.Stretch}; gaps {scene.Gap(body, 0):E3} (box), {scene.Gap(body, 1):E3} (hull)");
        Assert.That(placed.Stretch, Is.EqualTo(1.812239f).Within(1e-5f), "the new velocity stretches the body at once");
        Assert.That(placed.Center.X, Is.EqualTo(resting.X).Within(1e-6f), "pushed straight up out of the box, not sideways off it");
        Assert.That(placed.Center.Y, Is.EqualTo(BoxTop + 0.636085f + 5e-6f).Within(1e-5f));
        Assert.That(scene.Gap(body, 0), Is.EqualTo(5e-6).Within(2e-6), "on the top face");

        double worst = scene.StepAndWatch(body, 1f / 240f, 24);
        TestContext.Out.WriteLine($"after 0.1 s: {scene.World.GetMode(body)} at {scene.World.GetPose(body).Center}, worst gap {worst:E3}");
        Assert.That(worst, Is.GreaterThanOrEqualTo(-1e-4));
    }
}
