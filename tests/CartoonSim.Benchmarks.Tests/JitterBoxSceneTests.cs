using System;
using System.Numerics;
using CartoonSim.Benchmarks.Baselines;
using CartoonSim.Benchmarks.Infrastructure;
using CartoonSim.Benchmarks.Scenes;
using CartoonSim.Scenes;
using Jitter2.Dynamics;
using NUnit.Framework;

namespace CartoonSim.Benchmarks.Tests;

[TestFixture]
public sealed class JitterBoxSceneTests
{
    [Test]
    public void Create_PutsWallInnerFacesOnTheScenePlanes_WhenBoxIsScaled()
    {
        SceneDef scene = BenchScenes.BallInBox(10, seed: 2, restitution: 1f, halfSize: 21.5f);
        using Jitter2.World world = JitterBoxScene.Create(scene);

        int walls = 0;
        foreach (RigidBody body in world.RigidBodies)
        {
            if (body.MotionType != MotionType.Static || body == world.NullBody)
            {
                continue;
            }

            walls++;
            var p = new Vector3(body.Position.X, body.Position.Y, body.Position.Z);
            float offset = MathF.Max(MathF.Abs(p.X), MathF.Max(MathF.Abs(p.Y), MathF.Abs(p.Z)));
            Assert.That(offset - (0.5f * JitterBoxScene.WallThickness), Is.EqualTo(21.5f).Within(1e-5f));
        }

        Assert.That(walls, Is.EqualTo(6));
    }

    [Test]
    public void Create_KeepsSphereSpherePairsOutOfTheTree_WhenBodyBodyContactsAreOff()
    {
        SceneDef scene = BenchScenes.BodyBodyBox(1_000, seed: 5);
        using Jitter2.World walled = JitterBoxScene.Create(scene);
        using Jitter2.World full = JitterBoxScene.Create(scene, bodyBodyContacts: true);

        for (int k = 0; k < 60; k++)
        {
            walled.Step(BenchSizes.Dt, multiThread: false);
            full.Step(BenchSizes.Dt, multiThread: false);
        }

        // At most one pair per sphere and wall, plus the 15 wall-wall pairs; with the tree filter off there are more.
        int bound = (6 * scene.Bodies.Count) + 15;
        Assert.That(walled.DynamicTree.HashSetInfo.Count, Is.LessThanOrEqualTo(bound));
        Assert.That(walled.DynamicTree.HashSetInfo.Count, Is.LessThan(full.DynamicTree.HashSetInfo.Count));
        Assert.That(DynamicDynamicContacts(walled), Is.Zero);
        Assert.That(DynamicDynamicContacts(full), Is.GreaterThan(0), "the same scene with contacts on has sphere-sphere arbiters");
    }

    [Test]
    public void WallContactsOnly_RejectsTwoShapesOfOneBody_LikeJitterDefault()
    {
        using var world = new Jitter2.World();
        RigidBody body = world.CreateRigidBody();
        var a = new Jitter2.Collision.Shapes.SphereShape(0.5f);
        var b = new Jitter2.Collision.Shapes.SphereShape(0.5f);
        body.AddShape(a);
        body.AddShape(b);
        RigidBody other = world.CreateRigidBody();
        var c = new Jitter2.Collision.Shapes.SphereShape(0.5f);
        other.AddShape(c);
        RigidBody wall = world.CreateRigidBody();
        var d = new Jitter2.Collision.Shapes.BoxShape(1f);
        wall.AddShape(d);
        wall.MotionType = MotionType.Static;

        Assert.That(JitterBoxScene.WallContactsOnly(a, b), Is.False, "same body");
        Assert.That(JitterBoxScene.WallContactsOnly(a, c), Is.False, "two dynamic bodies");
        Assert.That(JitterBoxScene.WallContactsOnly(c, d), Is.True, "dynamic against static");
    }

    [Test]
    public void Create_Throws_WhenSceneHasANonHalfSpaceCollider()
    {
        SceneDef scene = SceneLibrary.BreakoutField(1, 3, seed: 1);

        Assert.That(() => JitterBoxScene.Create(scene), Throws.ArgumentException.With.Property("ParamName").EqualTo("scene"));
    }

    private static int DynamicDynamicContacts(Jitter2.World world)
    {
        int count = 0;
        foreach (RigidBody body in world.RigidBodies)
        {
            foreach (Arbiter arbiter in body.Contacts)
            {
                if (arbiter.Body1.MotionType == MotionType.Dynamic && arbiter.Body2.MotionType == MotionType.Dynamic)
                {
                    count++;
                }
            }
        }

        return count;
    }
}
