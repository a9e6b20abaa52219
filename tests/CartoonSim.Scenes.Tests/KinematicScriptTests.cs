using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Scenes;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Scenes.Tests;

[TestFixture]
public sealed class KinematicScriptTests
{
    private const float Dt = 1f / 60f;

    private static readonly Quaternion QuarterTurnZ = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);

    private static SceneCollider KinematicBox(Vector3 center) => SceneCollider.Box(center, new Vector3(1f, 0.2f, 0.5f), isKinematic: true);

    private static SceneDef OneCollider(SceneCollider collider, DeformationMode deformation = DeformationMode.Volume) =>
        new("script", Vector3.Zero, deformation, [], [collider]);

    [Test]
    public void Path_Throws_WhenTimesDoNotIncrease()
    {
        var ex = Assert.Throws<ArgumentOutOfRangeException>(() => KinematicMotion.Path([new(1.0, Vector3.Zero), new(1.0, Vector3.One)]))!;

        Assert.That(ex.ParamName, Is.EqualTo("waypoints[1].time"));
        Assert.That(ex.Message, Does.Contain("greater than the previous waypoint's (1)"));
    }

    [TestCase(0.0)]
    [TestCase(-1.0)]
    [TestCase(double.NaN)]
    public void Path_Throws_WhenFirstTimeIsNotPositive(double time)
    {
        var ex = Assert.Throws<ArgumentOutOfRangeException>(() => KinematicMotion.Path([new(time, Vector3.Zero)]))!;

        Assert.That(ex.ParamName, Is.EqualTo("waypoints[0].time"));
        Assert.That(ex.Message, Does.Contain("time 0 is the collider's own pose"));
    }

    [Test]
    public void Path_Throws_WhenEmptyOrPositionOutOfRange()
    {
        Assert.That(() => KinematicMotion.Path([]), Throws.ArgumentException.With.Property("ParamName").EqualTo("waypoints"));
        Assert.That(() => KinematicMotion.Path([new(1.0, new Vector3(0f, 2e7f, 0f))]),
            Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("waypoints[0].position"));
        Assert.That(() => KinematicMotion.Path([new(1.0, Vector3.Zero, new Quaternion(0f, 0f, 0f, 2f))]),
            Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("waypoints[0].orientation"));
    }

    [Test]
    public void Velocity_Throws_WhenOverTheWorldLimits()
    {
        Assert.That(() => KinematicMotion.Velocity(new Vector3(2e5f, 0f, 0f), Vector3.Zero),
            Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("linear"));
        Assert.That(() => KinematicMotion.Velocity(Vector3.Zero, new Vector3(0f, 0f, 2e4f)),
            Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("angular").And.Message.Contains("10000 rad/s"));
    }

    [Test]
    public void WithMotion_Throws_WhenColliderIsStatic()
    {
        SceneCollider wall = SceneCollider.Box(Vector3.Zero, Vector3.One);

        var ex = Assert.Throws<ArgumentException>(() => wall.WithMotion(KinematicMotion.Velocity(Vector3.UnitX, Vector3.Zero)))!;

        Assert.That(ex.ParamName, Is.EqualTo("motion"));
        Assert.That(ex.Message, Does.Contain("kinematic: true"));
    }

    [Test]
    public void WithMotion_Throws_WhenHalfSpaceWouldTurn()
    {
        SceneCollider floor = SceneCollider.HalfSpace(Vector3.UnitY, Vector3.Zero, isKinematic: true);

        Assert.That(() => floor.WithMotion(KinematicMotion.Velocity(Vector3.Zero, Vector3.UnitY)),
            Throws.ArgumentException.With.Property("ParamName").EqualTo("motion.angular"));
        Assert.That(() => floor.WithMotion(KinematicMotion.Path([new(1.0, Vector3.UnitY), new(2.0, Vector3.Zero, Quaternion.Identity)])),
            Throws.ArgumentException.With.Property("ParamName").EqualTo("motion.waypoints[1].orientation"));
        Assert.That(floor.WithMotion(KinematicMotion.Path([new(1.0, Vector3.UnitY)])).Motion!.Waypoints, Has.Count.EqualTo(1), "a half-space may move");
    }

    [Test]
    public void WithMotion_Throws_WhenALegIsFasterThanTheWorldAllows()
    {
        SceneCollider box = KinematicBox(Vector3.Zero);

        // 1 m in 1 s, then 1 km in 1 ms (1e6 m/s).
        var ex = Assert.Throws<ArgumentOutOfRangeException>(() => box.WithMotion(KinematicMotion.Path([new(1.0, Vector3.UnitX), new(1.001, new Vector3(1001f, 0f, 0f))])))!;

        Assert.That(ex.ParamName, Is.EqualTo("motion.waypoints[1]"));
        Assert.That(ex.Message, Does.Contain("100000 m/s"));
        Assert.That(() => box.WithMotion(KinematicMotion.Path([new(1e-5, Vector3.Zero, QuarterTurnZ)])),
            Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("motion.waypoints[0]"), "a quarter turn in 10 us is 1.6e5 rad/s");
    }

    [Test]
    public void PoseAt_FollowsLegsAndHoldsTheLast_WhenColliderHasAPath()
    {
        SceneCollider box = KinematicBox(new Vector3(0f, 1f, 0f)).WithMotion(KinematicMotion.Path(
        [
            new(1.0, new Vector3(2f, 1f, 0f)),
            new(3.0, new Vector3(2f, 5f, 0f), QuarterTurnZ),
            new(4.0, new Vector3(0f, 5f, 0f)),
        ]));

        Assert.That(box.PoseAt(-1.0).Position, Is.EqualTo(new Vector3(0f, 1f, 0f)));
        Assert.That(box.PoseAt(0.0).Position, Is.EqualTo(new Vector3(0f, 1f, 0f)));
        Assert.That(box.PoseAt(0.25).Position, Is.EqualTo(new Vector3(0.5f, 1f, 0f)));
        Assert.That(box.PoseAt(1.0).Position, Is.EqualTo(new Vector3(2f, 1f, 0f)));
        Assert.That(box.PoseAt(2.0).Position, Is.EqualTo(new Vector3(2f, 3f, 0f)));
        AssertRotationAboutZ(box.PoseAt(2.0).Orientation, MathF.PI / 4f, "half of the quarter turn half-way");
        AssertRotationAboutZ(box.PoseAt(3.5).Orientation, MathF.PI / 2f, "an omitted orientation keeps the previous one");
        Assert.That(box.PoseAt(3.5).Position, Is.EqualTo(new Vector3(1f, 5f, 0f)));
        Assert.That(box.PoseAt(4.0).Position, Is.EqualTo(new Vector3(0f, 5f, 0f)));
        Assert.That(box.PoseAt(100.0).Position, Is.EqualTo(new Vector3(0f, 5f, 0f)), "holds the last waypoint");
    }

    [Test]
    public void PoseAt_MovesAndTurnsAtConstantRate_WhenColliderHasAVelocity()
    {
        SceneCollider box = KinematicBox(new Vector3(1f, 2f, 3f)).WithMotion(KinematicMotion.Velocity(new Vector3(0.5f, 0f, -1f), new Vector3(0f, 0f, 0.5f)));

        ColliderPose pose = box.PoseAt(2.0);

        Assert.That(pose.Position, Is.EqualTo(new Vector3(2f, 2f, 1f)));
        AssertRotationAboutZ(pose.Orientation, 1f, "0.5 rad/s for 2 s");
    }

    [Test]
    public void SceneDef_Throws_WhenPlanarScriptLeavesThePlane()
    {
        SceneCollider box = KinematicBox(new Vector3(0f, 1f, 0f));

        Assert.That(() => OneCollider(box.WithMotion(KinematicMotion.Path([new(1.0, new Vector3(1f, 1f, 0.5f))])), DeformationMode.Planar),
            Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("colliders[0].motion.waypoints[0].position"));
        Assert.That(() => OneCollider(box.WithMotion(KinematicMotion.Path([new(1.0, Vector3.UnitY, Quaternion.CreateFromAxisAngle(Vector3.UnitX, 0.3f))])), DeformationMode.Planar),
            Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("colliders[0].motion.waypoints[0].orientation"));
        Assert.That(() => OneCollider(box.WithMotion(KinematicMotion.Velocity(new Vector3(0f, 0f, 1f), Vector3.Zero)), DeformationMode.Planar),
            Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("colliders[0].motion.linear"));
        Assert.That(() => OneCollider(box.WithMotion(KinematicMotion.Velocity(Vector3.Zero, new Vector3(0f, 1f, 0f))), DeformationMode.Planar),
            Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("colliders[0].motion.angular"));
        Assert.That(OneCollider(box.WithMotion(KinematicMotion.Path([new(1.0, new Vector3(3f, 1f, 0f), QuarterTurnZ)])), DeformationMode.Planar).Colliders,
            Has.Count.EqualTo(1), "moving in XY and turning about z is planar");
    }

    [Test]
    public void Step_PutsPathColliderOnItsScriptedPose_AfterEveryStep()
    {
        SceneCollider box = KinematicBox(new Vector3(0f, 1f, 0f)).WithMotion(KinematicMotion.Path(
        [
            new(0.5, new Vector3(2f, 1f, 0f)),
            new(1.0, new Vector3(2f, 2f, 0f), QuarterTurnZ),
        ]));
        SceneInstance instance = OneCollider(box).CreateWorld();
        ColliderId id = instance.Colliders[0];

        Assert.That(instance.HasPaths, Is.True);
        for (int frame = 0; frame < 90; frame++)
        {
            instance.Step(Dt);
            ColliderPose expected = box.PoseAt(instance.World.Time);
            ColliderPose actual = instance.World.GetColliderPose(id);
            Assert.That(actual.Position, Is.EqualTo(expected.Position), $"frame {frame}");
            Assert.That(AngleBetween(actual.Orientation, expected.Orientation), Is.LessThan(1e-6f), $"frame {frame}");
        }

        Assert.That(instance.World.GetColliderPose(id).Position, Is.EqualTo(new Vector3(2f, 2f, 0f)));
    }

    [Test]
    public void Step_SendsColliderStraightToTheStepEndPose_WhenAStepSpansSeveralWaypoints()
    {
        SceneCollider box = KinematicBox(Vector3.Zero).WithMotion(KinematicMotion.Path(
        [
            new(0.1, new Vector3(1f, 0f, 0f)),
            new(0.2, new Vector3(1f, 1f, 0f)),
            new(0.4, new Vector3(3f, 1f, 0f)),
        ]));
        SceneInstance instance = OneCollider(box).CreateWorld();

        instance.Step(0.3f);

        Vector3 expected = box.PoseAt(instance.World.Time).Position;
        Assert.That(expected.X, Is.EqualTo(2f).Within(1e-5f));
        Assert.That(instance.World.GetColliderPose(instance.Colliders[0]).Position, Is.EqualTo(expected));
        Assert.That(instance.World.GetColliderVelocity(instance.Colliders[0]).X, Is.EqualTo(2f / 0.3f).Within(1e-3f), "one straight move over the step");
    }

    [Test]
    public void CreateWorld_SetsVelocityScriptOnce_SoSteppingTheWorldDirectlyMovesIt()
    {
        var spin = new Vector3(0f, 0f, 1.5f);
        SceneCollider box = KinematicBox(new Vector3(0f, 2f, 0f)).WithMotion(KinematicMotion.Velocity(new Vector3(1f, 0f, 0f), spin));
        SceneInstance instance = OneCollider(box).CreateWorld();
        ColliderId id = instance.Colliders[0];

        Assert.That(instance.HasPaths, Is.False);
        for (int frame = 0; frame < 60; frame++)
        {
            instance.World.Step(Dt);
        }

        ColliderPose pose = instance.World.GetColliderPose(id);
        ColliderPose expected = box.PoseAt(instance.World.Time);
        Assert.That(Vector3.Distance(pose.Position, expected.Position), Is.LessThan(1e-5f));
        Assert.That(AngleBetween(pose.Orientation, expected.Orientation), Is.LessThan(1e-5f), "60 steps of the same turn compose to the closed form");
        Assert.That(instance.World.GetColliderAngularVelocity(id), Is.EqualTo(spin));
    }

    [Test]
    public void Attach_PlaysPathBeforeEveryStepperStep_WhenAdvanced()
    {
        SceneCollider box = KinematicBox(Vector3.Zero).WithMotion(KinematicMotion.Path([new(1.0, new Vector3(0f, 3f, 0f))]));
        SceneInstance instance = OneCollider(box).CreateWorld();
        var stepper = new FixedStepper(instance.World, 0.01f);
        instance.Attach(stepper);

        int steps = stepper.Advance(0.5);

        Assert.That(steps, Is.EqualTo(8), "the stepper caps one advance at 8 steps");
        Assert.That(instance.World.GetColliderPose(instance.Colliders[0]).Position, Is.EqualTo(box.PoseAt(instance.World.Time).Position));
        Assert.That(instance.World.GetColliderPose(instance.Colliders[0]).Position.Y, Is.EqualTo(0.24f).Within(1e-5f));
    }

    [Test]
    public void Attach_Throws_WhenStepperStepsAnotherWorld()
    {
        SceneInstance instance = OneCollider(KinematicBox(Vector3.Zero)).CreateWorld();

        Assert.That(() => instance.Attach(new FixedStepper(new CartoonWorld())), Throws.ArgumentException.With.Property("ParamName").EqualTo("stepper"));
    }

    [TestCase(0f)]
    [TestCase(-0.1f)]
    [TestCase(float.NaN)]
    [TestCase(3601f)]
    public void BeforeStep_Throws_WhenDtIsOutOfRange(float dt)
    {
        SceneInstance instance = OneCollider(KinematicBox(Vector3.Zero).WithMotion(KinematicMotion.Path([new(1.0, Vector3.One)]))).CreateWorld();

        Assert.That(() => instance.BeforeStep(dt), Throws.InstanceOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("dt"));
    }

    [Test]
    public void Step_SkipsScriptedCollider_WhenTheGameRemovedIt()
    {
        SceneInstance instance = OneCollider(KinematicBox(Vector3.Zero).WithMotion(KinematicMotion.Path([new(1.0, Vector3.One)]))).CreateWorld();
        instance.World.RemoveCollider(instance.Colliders[0]);

        instance.Step(Dt);

        Assert.That(instance.World.StepCount, Is.EqualTo(1));
        Assert.That(instance.World.ColliderCount, Is.Zero);
    }

    [Test]
    public void SweepingPaddle_CatchesTheBallOnThePaddle_WhileItHolds()
    {
        SceneDef scene = SceneLibrary.SweepingPaddle();
        SceneInstance instance = scene.CreateWorld();
        var impacts = new List<CartoonEvent>();
        for (int frame = 0; frame < 90; frame++)
        {
            instance.Step(Dt);
            foreach (CartoonEvent e in instance.World.Events)
            {
                if (e.Kind == CartoonEventKind.Impact)
                {
                    impacts.Add(e);
                }
            }
        }

        Assert.That(scene.Colliders[1].Motion!.Kind, Is.EqualTo(KinematicMotionKind.Path));
        Assert.That(impacts, Is.Not.Empty);
        CartoonEvent first = impacts[0];
        Assert.That(first.Collider, Is.EqualTo(instance.Colliders[1]), "the paddle, not the floor");
        Assert.That(first.Time, Is.InRange(0.8, 1.2), "while the paddle holds under the ball");
        Assert.That(first.Point.Y, Is.EqualTo(1f + SceneLibrary.PaddleHalfExtents.Y).Within(1e-4f), "on the paddle's top face");
    }

    [Test]
    public void Windmill_TurnsTheBarAtItsSpin_WhenStepped()
    {
        SceneInstance instance = SceneLibrary.Windmill().CreateWorld();

        for (int frame = 0; frame < 60; frame++)
        {
            instance.Step(Dt);
        }

        ColliderPose bar = instance.World.GetColliderPose(instance.Colliders[1]);
        AssertRotationAboutZ(bar.Orientation, SceneLibrary.WindmillSpin.Z * (float)instance.World.Time, "the velocity script");
        Assert.That(bar.Position, Is.EqualTo(new Vector3(0f, 3f, 0f)));
    }

    [Test]
    public void Windmill_ImpactsOnTheBar_AreOnItsSurface_DuringTheFirstBats()
    {
        Assert.That(BarImpactDistances(seconds: 1.5f), Has.Count.GreaterThanOrEqualTo(2).And.All.LessThan(0.01f));
    }

    [Test]
    public void Windmill_ImpactsOnTheBar_AreOnItsSurface_ForFiveSeconds()
    {
        Assert.That(BarImpactDistances(seconds: 5f), Has.All.LessThan(0.01f));
    }

    /// <summary>Distance (m) from each bar impact point to the bar box, at the impact time.</summary>
    private static List<float> BarImpactDistances(float seconds)
    {
        SceneDef scene = SceneLibrary.Windmill();
        SceneInstance instance = scene.CreateWorld();
        ColliderId bar = instance.Colliders[1];
        Vector3 half = scene.Colliders[1].HalfExtents;
        var distances = new List<float>();
        for (int frame = 0; frame < (int)MathF.Round(seconds / Dt); frame++)
        {
            instance.Step(Dt);
            foreach (CartoonEvent e in instance.World.Events)
            {
                if (e.Kind == CartoonEventKind.Impact && e.Collider == bar)
                {
                    ColliderPose pose = instance.World.GetColliderPose(bar, e.Time);
                    Vector3 local = Vector3.Transform(e.Point - pose.Position, Quaternion.Conjugate(pose.Orientation));
                    Vector3 outside = Vector3.Max(Vector3.Abs(local) - half, Vector3.Zero);
                    distances.Add(outside.Length());
                }
            }
        }

        return distances;
    }

    private static void AssertRotationAboutZ(Quaternion q, float angle, string because) =>
        Assert.That(AngleBetween(q, Quaternion.CreateFromAxisAngle(Vector3.UnitZ, angle)), Is.LessThan(1e-6f), because);

    /// <summary>The angle (rad) of the rotation taking <paramref name="b"/> to <paramref name="a"/> (well conditioned near 0, unlike acos of the dot).</summary>
    private static float AngleBetween(Quaternion a, Quaternion b)
    {
        Quaternion d = Quaternion.Normalize(a) * Quaternion.Conjugate(Quaternion.Normalize(b));
        return 2f * MathF.Atan2(new Vector3(d.X, d.Y, d.Z).Length(), MathF.Abs(d.W));
    }
}
