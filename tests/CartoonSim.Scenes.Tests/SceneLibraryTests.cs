using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Scenes;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Scenes.Tests;

[TestFixture]
public sealed class SceneLibraryTests
{
    private const float Dt = 1f / 60f;

    private static List<CartoonEvent> Run(SceneInstance instance, float seconds)
    {
        var events = new List<CartoonEvent>();
        for (int frame = 0; frame < (int)MathF.Round(seconds / Dt); frame++)
        {
            instance.World.Step(Dt);
            events.AddRange(instance.World.Events.ToArray());
        }

        return events;
    }

    [Test]
    public void Figure1_DropsBallFromTenMetres_WhenBuilt()
    {
        SceneDef scene = SceneLibrary.Figure1();

        SceneBody ball = scene.Bodies[0];
        Assert.That(ball.Shape, Is.EqualTo(SceneShape.Sphere(0.5f)));
        Assert.That(ball.Position.Y - ball.Shape.Radius, Is.EqualTo(10f));
        Assert.That(ball.Style, Is.EqualTo(CartoonStyle.Figure1));
        Assert.That(scene.Gravity, Is.EqualTo(new Vector3(0f, -9.81f, 0f)));
        Assert.That(scene.Colliders, Has.Count.EqualTo(1));
        Assert.That(scene.Colliders[0].Kind, Is.EqualTo(ColliderKind.HalfSpace));
    }

    [Test]
    public void Figure1_ImpactsFloorAtFreeFallTime_WhenStepped()
    {
        SceneInstance instance = SceneLibrary.Figure1().CreateWorld();

        List<CartoonEvent> events = Run(instance, 2f);

        CartoonEvent impact = events.Find(e => e.Kind == CartoonEventKind.Impact);
        Assert.That(impact.Collider, Is.EqualTo(instance.Colliders[0]));

        // The ball is stretched along its travel at impact, so it touches a little before the 10 m free-fall time.
        double freeFall = Math.Sqrt(2.0 * 10.0 / 9.81);
        Assert.That(impact.Time, Is.LessThan(freeFall).And.GreaterThan(freeFall - 0.1));
    }

    [TestCase(2, 0.4f, 0.6f)]
    [TestCase(3, 0.4f, 0.6f)]
    public void FigureCylinders_UseStylesOfThePaper_WhenBuilt(int figure, float radius, float halfLength)
    {
        SceneDef scene = figure == 2 ? SceneLibrary.Figure2() : SceneLibrary.Figure3();

        SceneBody body = scene.Bodies[0];
        Assert.That(body.Shape, Is.EqualTo(SceneShape.Cylinder(radius, halfLength)));
        Assert.That(body.Style, Is.EqualTo(figure == 2 ? CartoonStyle.Stiff : CartoonStyle.Soft));
        Assert.That(body.Position.Y - halfLength, Is.EqualTo(10f).Within(1e-5f));
        Assert.That(Vector3.Transform(Vector3.UnitX, body.Orientation).Y, Is.EqualTo(1f).Within(1e-6f), "axis starts vertical");
    }

    [Test]
    public void Figure5_HitsFloorAtAnAngle_WhenStepped()
    {
        SceneInstance instance = SceneLibrary.Figure5().CreateWorld();

        CartoonEvent impact = Run(instance, 2f).Find(e => e.Kind == CartoonEventKind.Impact);

        Assert.That(impact.Time, Is.GreaterThan(0.0));
        Assert.That(impact.Normal, Is.EqualTo(Vector3.UnitY));
        BodyPose pose = instance.World.GetPose(instance.Bodies[0]);
        Assert.That(pose.Center.X, Is.GreaterThan(-4f));
    }

    [Test]
    public void Figure7_TouchesWallDuringFloorCollision_WhenStepped()
    {
        SceneInstance instance = SceneLibrary.Figure7().CreateWorld();
        ColliderId floor = instance.Colliders[0];
        ColliderId wall = instance.Colliders[1];

        List<CartoonEvent> events = Run(instance, 3f);

        int firstImpact = events.FindIndex(e => e.Kind == CartoonEventKind.Impact);
        int queued = events.FindIndex(e => e.Kind == CartoonEventKind.ContactQueued);
        int firstTakeOff = events.FindIndex(e => e.Kind == CartoonEventKind.TakeOff);
        Assert.That(firstImpact, Is.GreaterThanOrEqualTo(0));
        Assert.That(events[firstImpact].Collider, Is.EqualTo(floor), "the floor is hit first");
        Assert.That(queued, Is.GreaterThan(firstImpact), "the wall is touched during the floor collision");
        Assert.That(events[queued].Collider, Is.EqualTo(wall));
        Assert.That(firstTakeOff < 0 || queued < firstTakeOff, Is.True, "the wall contact is queued before the floor collision ends");
    }

    [Test]
    public void BallInBox_KeepsEveryBallInside_WhenStepped()
    {
        SceneInstance instance = SceneLibrary.BallInBox(50, 11).CreateWorld();

        Run(instance, 5f);

        foreach (BodyId id in instance.Bodies)
        {
            Vector3 c = instance.World.GetPose(id).Center;
            Assert.That(MathF.Max(MathF.Abs(c.X), MathF.Max(MathF.Abs(c.Y), MathF.Abs(c.Z))), Is.LessThan(10f), $"{id} escaped the box");
        }
    }

    [Test]
    public void BallInBox_HasSixInwardWalls_WhenBuilt()
    {
        SceneDef scene = SceneLibrary.BallInBox(3, 1, 0.25f);

        Assert.That(scene.Colliders, Has.Count.EqualTo(6));
        foreach (SceneCollider wall in scene.Colliders)
        {
            Assert.That(Vector3.Dot(wall.Normal, -wall.Position), Is.EqualTo(10f), "normal points into the box");
        }

        Assert.That(scene.Bodies, Has.All.Matches<SceneBody>(b => b!.Style.Restitution == 0.25f));
    }

    [Test]
    public void Builders_AreDeterministic_WhenGivenSameSeed()
    {
        SceneDef flight = SceneLibrary.FreeFlight(10, 42);
        SceneDef drop = SceneLibrary.FloorDrop(10, 1);

        Assert.That(SceneLibrary.FreeFlight(10, 42), Is.EqualTo(flight));
        Assert.That(SceneLibrary.FreeFlight(10, 43), Is.Not.EqualTo(flight));
        Assert.That(SceneLibrary.FloorDrop(10, 1), Is.EqualTo(drop));
    }

    [Test]
    public void FreeFlight_ProducesNoEvents_WhenStepped()
    {
        SceneInstance instance = SceneLibrary.FreeFlight(100, 2).CreateWorld();

        Assert.That(instance.Scene.Colliders, Is.Empty);
        Assert.That(Run(instance, 1f), Is.Empty);
    }

    [Test]
    public void FloorDrop_LandsEveryBody_WhenStepped()
    {
        SceneInstance instance = SceneLibrary.FloorDrop(36, 3).CreateWorld();

        List<CartoonEvent> events = Run(instance, 3f);

        var hit = new HashSet<BodyId>();
        foreach (CartoonEvent e in events)
        {
            if (e.Kind == CartoonEventKind.Impact)
            {
                hit.Add(e.Body);
            }
        }

        Assert.That(hit, Has.Count.EqualTo(36));
        foreach (BodyId id in instance.Bodies)
        {
            Assert.That(instance.World.GetPose(id).Center.Y, Is.GreaterThan(0f));
        }
    }

    [TestCase(1, 0)]
    [TestCase(5, 300)]
    [TestCase(20, 2000)]
    public void BreakoutField_HasRequestedBlocksInsideWalls_WhenBuilt(int balls, int blocks)
    {
        SceneDef scene = SceneLibrary.BreakoutField(balls, blocks, 9);

        Assert.That(scene.Bodies, Has.Count.EqualTo(balls));
        Assert.That(scene.Colliders, Has.Count.EqualTo(blocks + 4));
        Assert.That(scene.Gravity, Is.EqualTo(Vector3.Zero));
        Assert.That(scene.Deformation, Is.EqualTo(DeformationMode.Planar));
        float right = scene.Colliders[1].Position.X;
        float top = scene.Colliders[2].Position.Y;
        SceneCollider paddle = scene.Colliders[3];
        Assert.That(paddle.IsKinematic, Is.True);
        Assert.That(paddle.UserTag, Is.EqualTo(SceneLibrary.PaddleTag));
        for (int i = 0; i < blocks; i++)
        {
            SceneCollider block = scene.Colliders[4 + i];
            Assert.That(block.Kind, Is.EqualTo(ColliderKind.Box));
            Assert.That(block.UserTag, Is.EqualTo(SceneLibrary.BlockTagBase + i));
            Assert.That(MathF.Abs(block.Position.X) + block.HalfExtents.X, Is.LessThan(right));
            Assert.That(block.Position.Y + block.HalfExtents.Y, Is.LessThan(top));
            Assert.That(block.Position.Y - block.HalfExtents.Y, Is.GreaterThan(paddle.Position.Y + 5f));
        }

        foreach (SceneBody ball in scene.Bodies)
        {
            Assert.That(ball.Velocity.Length(), Is.EqualTo(10f).Within(1e-4f));
            Assert.That(ball.Velocity.Z, Is.Zero);
            Assert.That(MathF.Abs(ball.Position.X) + ball.Shape.Radius, Is.LessThan(right));
            Assert.That(ball.Position.Y, Is.GreaterThan(paddle.Position.Y + 1f));
            Assert.That(ball.Position.Y, Is.LessThan(scene.Colliders.Count > 4 ? scene.Colliders[^1].Position.Y - 1f : top));
        }

        // Box colliders need the GJK narrow phase to step; building the world must already work.
        SceneInstance instance = scene.CreateWorld();
        Assert.That(instance.World.ColliderCount, Is.EqualTo(blocks + 4));
    }

    [Test]
    public void CreateWorld_ReturnsIdsInSceneOrder_WhenBuilt()
    {
        SceneDef scene = SceneLibrary.FloorDrop(7, 1);

        SceneInstance instance = scene.CreateWorld();

        Assert.That(instance.Bodies, Has.Count.EqualTo(7));
        for (int i = 0; i < 7; i++)
        {
            Assert.That(instance.World.GetUserTag(instance.Bodies[i]), Is.EqualTo(scene.Bodies[i].UserTag));
            Assert.That(instance.World.GetShape(instance.Bodies[i]).Kind, Is.EqualTo(scene.Bodies[i].Shape.Kind));
            Assert.That(instance.World.GetPose(instance.Bodies[i]).Center, Is.EqualTo(scene.Bodies[i].Position));
        }
    }

    [Test]
    public void Builders_Throw_WhenCountIsNegative()
    {
        Assert.That(() => SceneLibrary.BallInBox(-1, 0), Throws.TypeOf<ArgumentOutOfRangeException>());
        Assert.That(() => SceneLibrary.BreakoutField(1, -1, 0), Throws.TypeOf<ArgumentOutOfRangeException>());
        Assert.That(() => SceneLibrary.BallInBox(1, 0, restitution: 2f), Throws.InstanceOf<ArgumentException>());
    }

    [Test]
    public void SceneDef_Throws_WhenPlanarBodyIsTilted()
    {
        var tilted = new SceneBody(SceneShape.Sphere(1f), Vector3.Zero, Vector3.Zero, Quaternion.CreateFromAxisAngle(Vector3.UnitX, 0.5f), CartoonStyle.Figure1);

        var ex = Assert.Throws<ArgumentOutOfRangeException>(() => new SceneDef("t", Vector3.Zero, DeformationMode.Planar, [tilted], []))!;

        Assert.That(ex.ParamName, Is.EqualTo("bodies[0].orientation"));
    }

    [Test]
    public void SceneShape_KeepsHullPoints_WhenCreated()
    {
        Vector3[] points = [new(0, 0, 0), new(1, 0, 0), new(0, 1, 0), new(0, 0, 1)];

        SceneShape shape = SceneShape.Hull(points);
        points[0] = new Vector3(9, 9, 9);

        Assert.That(shape.Kind, Is.EqualTo(ShapeKind.Hull));
        Assert.That(shape.Points[0], Is.EqualTo(Vector3.Zero), "the shape copies its input");
    }
}
