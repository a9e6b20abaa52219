using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>A body created deep inside a collider, at its centre, is pushed out of it before it moves.</summary>
public class CentredPlacementTests
{
    [Test]
    public void CreatedCylinder_IsPushedOutOfTheBox_WhenCentredInIt()
    {
        // Soak world 9Hq4zYiB6gR1, cut down to the box and the body: a planar cylinder (r = 0.0253 m, half-length
        // 0.357 m) created at the centre of a 1.36 x 0.88 m box, nearly still (8e-8 m/s), so it starts upright. The
        // expanding polytope read its depth in the box as 0, so placement left it there and it fell through the box's
        // inside, 0.70 m deep, for 0.3 s. The shortest in-plane way out is sideways: the box's half-width 0.68 m plus
        // the body's 0.0253180 m reach across (its axis 4.25 urad off vertical), 0.7053180 m, against 0.7956 m up or down.
        // The push clears it by half the contact tolerance (5e-6 m); EPA's depth is good to 1.5e-5 m.
        var scene = new Scene(new WorldDef { Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.Box(Vector3.Zero, new Vector3(0.68f, 0.43846896f, 1f)));
        BodyId body = scene.Body(new BodyDef
        {
            Shape = ShapeDef.Cylinder(0.025316456f, 0.35714287f),
            Style = new CartoonStyle(0.3f, 2.5f, 0.25f, 0.2f, 0.5f, 0.8f),
            Position = new Vector3(-3.202935E-09f, -2.0069851E-28f, 0f),
            Velocity = new Vector3(8.3517925E-08f, 4.474175E-09f, 0f),
        });
        Assert.That(scene.Gap(body, 0), Is.EqualTo(-0.7053180).Within(1e-5), "created at the box's centre");

        scene.World.Step(1f / 60f);

        BodyPose pose = scene.World.GetPose(body);
        Assert.That(MathF.Abs(pose.Center.X), Is.EqualTo(0.7053180f + 5e-6f).Within(2e-5f), "pushed out sideways, the shortest way");
        Assert.That(scene.Gap(body, 0), Is.GreaterThanOrEqualTo(-1e-4));
    }
}
