using System;
using System.Numerics;
using CartoonSim.Colliders;
using NUnit.Framework;

namespace CartoonSim.Tests.Reliability;

/// <summary>Issue 9, item 18: planar bodies stay in the z = 0 plane and turn about z, even when placed inside a collider.</summary>
public class PlanarPlaneTests
{
    private static void AssertInPlane(CartoonWorld world, BodyId body, string when)
    {
        BodyPose pose = world.GetPose(body);
        Assert.That(pose.Center.Z, Is.EqualTo(0f), $"{when}: centre z");
        Vector3 axis = pose.PrincipalAxis;
        Assert.That(axis.Z, Is.EqualTo(0f).Within(1e-6f), $"{when}: principal axis out of the plane");
        Vector3 zAxis = Vector3.Transform(Vector3.UnitZ, pose.Orientation);
        Assert.That(MathF.Abs(zAxis.Z), Is.EqualTo(1f).Within(1e-6f), $"{when}: the body turned about an axis other than z");
    }

    [Test]
    public void PlanarBody_CreatedInsideBox_IsPushedOutInThePlane()
    {
        var scene = new Scene(new WorldDef { Deformation = DeformationMode.Planar });
        // A 2D level tile: thin along z (0.5 m). The ball's centre 0.3 m below its top: the way out along z (0.75 m) is
        // shorter than along y (0.8 m), and must not be taken.
        scene.Add(ColliderDef.Box(new Vector3(0f, -1f, 0f), new Vector3(3f, 1f, 0.25f)));
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0.4f, -0.3f, 0f) });
        for (int k = 0; k < 120; k++)
        {
            scene.World.Step(1f / 60f);
            AssertInPlane(scene.World, ball, $"step {k}");
        }

        TestContext.Out.WriteLine($"ball {scene.World.GetPose(ball).Center} {scene.World.GetMode(ball)}, gap {scene.MinGap(ball):E3}");
        Assert.That(scene.MinGap(ball), Is.GreaterThanOrEqualTo(-1e-4));
    }

    [Test]
    public void PlanarBody_MovedIntoBox_IsPushedOutInThePlane()
    {
        var scene = new Scene(new WorldDef { Deformation = DeformationMode.Planar });
        scene.Add(ColliderDef.Box(new Vector3(0f, -1f, 0f), new Vector3(3f, 1f, 0.25f)));
        scene.Add(ColliderDef.Box(new Vector3(3.5f, 1f, 0f), new Vector3(0.5f, 1f, 0.25f)));
        BodyId ball = scene.Body(new BodyDef { Position = new Vector3(0f, 3f, 0f), Velocity = new Vector3(1f, 0f, 0f) });
        scene.World.Step(1f / 60f);
        // Deep into the floor tile (centre 0.5 m below its top), then into the corner of the floor and wall tiles.
        scene.World.SetPosition(ball, new Vector3(0.4f, -0.5f, 0f));
        scene.World.Step(1f / 60f);
        AssertInPlane(scene.World, ball, "after the first move");
        scene.World.SetPosition(ball, new Vector3(2.8f, -0.2f, 0f));
        for (int k = 0; k < 120; k++)
        {
            scene.World.Step(1f / 60f);
            AssertInPlane(scene.World, ball, $"step {k}");
        }

        TestContext.Out.WriteLine($"ball {scene.World.GetPose(ball).Center} {scene.World.GetMode(ball)}, gap {scene.MinGap(ball):E3}");
        Assert.That(scene.MinGap(ball), Is.GreaterThanOrEqualTo(-1e-4));
    }
}
