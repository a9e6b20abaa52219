using System;
using System.Linq;
using System.Numerics;
using CartoonSim.Benchmarks.Infrastructure;
using CartoonSim.Benchmarks.Scenes;
using CartoonSim.Colliders;
using CartoonSim.Scenes;
using NUnit.Framework;

namespace CartoonSim.Benchmarks.Tests;

[TestFixture]
public sealed class BenchScenesTests
{
    [Test]
    public void BallInBox_PutsWallsAndBallsInsideHalfSize_WhenHalfSizeIsGiven()
    {
        SceneDef scene = SceneLibrary.BallInBox(500, seed: 2, halfSize: 21.5f);

        Assert.That(BenchScenes.BoxHalfSizeOf(scene), Is.EqualTo(21.5f));
        Assert.That(scene.Colliders, Has.Count.EqualTo(6));
        foreach (SceneCollider wall in scene.Colliders)
        {
            Assert.That(Vector3.Dot(wall.Normal, wall.Position), Is.EqualTo(-21.5f), "every wall's plane is 21.5 m from the centre, its normal inwards");
        }

        float reach = scene.Bodies.Max(b => MathF.Max(MathF.Abs(b.Position.X), MathF.Max(MathF.Abs(b.Position.Y), MathF.Abs(b.Position.Z))));
        Assert.That(reach, Is.LessThanOrEqualTo(19.5f).And.GreaterThan(19f), "balls spread up to 2 m inside the walls");
    }

    [Test]
    public void BallInBox_KeepsTheTwentyMetreBox_WhenHalfSizeIsOmitted()
    {
        Assert.That(SceneLibrary.BallInBox(50, seed: 7), Is.EqualTo(SceneLibrary.BallInBox(50, seed: 7, halfSize: 10f)));
        Assert.That(BenchScenes.BoxHalfSizeOf(SceneLibrary.BallInBox(50, seed: 7)), Is.EqualTo(SceneLibrary.BoxHalfSize));
    }

    [TestCase(2.5f)]
    [TestCase(-1f)]
    [TestCase(float.NaN)]
    [TestCase(float.PositiveInfinity)]
    public void BallInBox_Throws_WhenHalfSizeIsOutOfRange(float halfSize)
    {
        Assert.That(() => SceneLibrary.BallInBox(10, seed: 1, halfSize: halfSize),
            Throws.TypeOf<ArgumentOutOfRangeException>().With.Property("ParamName").EqualTo("halfSize"));
    }

    [TestCase(1_000, 10f)]
    [TestCase(10_000, 21.5443469f)]
    [TestCase(100, 4.64158883f)]
    public void FairBoxHalfSize_KeepsTheDensityOfThousandBallsInTwentyMetres(int count, float expected)
    {
        float half = BenchScenes.FairBoxHalfSize(count);

        Assert.That(half, Is.EqualTo(expected).Within(1e-5f));
        double density = count / Math.Pow(2.0 * half, 3.0);
        Assert.That(density, Is.EqualTo(1000.0 / 8000.0).Within(1e-6));
    }

    [TestCase(100)]
    [TestCase(1_000)]
    [TestCase(10_000)]
    public void BodyBodyBox_FillsSixPercentWithoutOverlaps(int count)
    {
        SceneDef scene = BenchScenes.BodyBodyBox(count, seed: 5);
        float half = BenchScenes.BoxHalfSizeOf(scene);

        double ballVolume = 4.0 / 3.0 * Math.PI * 0.125;
        Assert.That(count * ballVolume / Math.Pow(2.0 * half, 3.0), Is.EqualTo(0.06).Within(1e-6));
        Assert.That(half, Is.EqualTo(BenchScenes.BodyBodyBoxHalfSize(count)));
        Assert.That(scene.Bodies, Has.Count.EqualTo(count));
        Assert.That(scene.Bodies.All(b => b.Shape.Radius == BenchScenes.BallRadius && b.Style == BenchScenes.Elastic));
        float inside = scene.Bodies.Max(b => MathF.Max(MathF.Abs(b.Position.X), MathF.Max(MathF.Abs(b.Position.Y), MathF.Abs(b.Position.Z))));
        Assert.That(inside, Is.LessThan(half - BenchScenes.BallRadius), "every ball starts clear of the walls");
        Assert.That(ClosestPair(scene), Is.GreaterThan(2f * BenchScenes.BallRadius), "no two balls start overlapping");
    }

    [Test]
    public void BodyBodyBox_IsDeterministicFromItsSeed()
    {
        SceneDef first = BenchScenes.BodyBodyBox(300, seed: 5);
        SceneDef again = BenchScenes.BodyBodyBox(300, seed: 5);
        SceneDef other = BenchScenes.BodyBodyBox(300, seed: 6);

        Assert.That(again.Bodies, Is.EqualTo(first.Bodies));
        Assert.That(other.Bodies, Is.Not.EqualTo(first.Bodies));
    }

    [Test]
    public void BodyBodyBox_CollidesBallsWithEachOther_WhenStepped()
    {
        SceneDef scene = BenchScenes.BodyBodyBox(100, seed: 5);
        SceneInstance instance = scene.CreateWorld();
        CartoonWorld world = instance.World;
        Assert.That(scene.BodyContacts, Is.True, "the scene switches the core's opt-in body contacts on");
        Assert.That(world.BodyContacts, Is.True);
        Assert.That(world.IsCollisionEnabled(instance.Bodies[0], instance.Bodies[99]), Is.True);

        long bodyBody = 0;
        for (int k = 0; k < 30 && bodyBody == 0; k++)
        {
            world.Step(BenchSizes.Dt);
            bodyBody += SteadyState.BodyBodyImpacts(world);
        }

        Assert.That(bodyBody, Is.GreaterThan(0), "balls meet balls within half a second at 6 % of the volume");
    }

    [Test]
    public void WallOnlyScenes_NeverCollideTwoBodies_ButStillHitTheWalls()
    {
        SceneInstance box = BenchScenes.BallInBox(100, seed: 2, restitution: 1f).CreateWorld();
        SceneDef[] others = [BenchScenes.FreeFlight(10, seed: 1), BenchScenes.FloorDrop(10, seed: 4), BenchScenes.BreakoutField(10, 20, seed: 3)];
        foreach (SceneDef scene in others)
        {
            Assert.That(scene.Bodies.All(b => b.Filter == BenchScenes.WallsOnly), Is.True, scene.Name);
            Assert.That(scene.BodyContacts, Is.False, scene.Name);
        }

        Assert.That(BenchScenes.Apart(BenchScenes.BodyBodyBox(10, seed: 1)).BodyContacts, Is.True, "Apart keeps the scene's setting");

        Assert.That(box.World.IsCollisionEnabled(box.Bodies[0], box.Bodies[1]), Is.False);
        long bodyBody = 0, walls = 0;
        for (int k = 0; k < 120; k++)
        {
            box.World.Step(BenchSizes.Dt);
            bodyBody += SteadyState.BodyBodyImpacts(box.World);
            foreach (CartoonEvent e in box.World.Events)
            {
                walls += e.Kind == CartoonEventKind.Impact && e.OtherBody.IsNull ? 1 : 0;
            }
        }

        Assert.That(bodyBody, Is.Zero);
        Assert.That(walls, Is.GreaterThan(50), "the balls bounce off the walls as before");
    }

    [Test]
    public void BoxHalfSizeOf_Throws_WhenSceneHasNoHalfSpace()
    {
        Assert.That(() => BenchScenes.BoxHalfSizeOf(SceneLibrary.FreeFlight(3, seed: 1)),
            Throws.ArgumentException.With.Property("ParamName").EqualTo("scene"));
        Assert.That(SceneLibrary.FreeFlight(3, seed: 1).Colliders.Any(c => c.Kind == ColliderKind.HalfSpace), Is.False);
    }

    /// <summary>Smallest centre distance between two balls (uniform grid of 2 m cells: only neighbouring cells can be closer).</summary>
    private static float ClosestPair(SceneDef scene)
    {
        var cells = scene.Bodies.Select(b => b.Position).GroupBy(p => (X: (int)MathF.Floor(p.X / 2f), Y: (int)MathF.Floor(p.Y / 2f), Z: (int)MathF.Floor(p.Z / 2f))).ToDictionary(g => g.Key, g => g.ToArray());
        float best = float.PositiveInfinity;
        foreach (var (key, points) in cells)
        {
            for (int dx = -1; dx <= 1; dx++)
            for (int dy = -1; dy <= 1; dy++)
            for (int dz = -1; dz <= 1; dz++)
            {
                if (!cells.TryGetValue((key.X + dx, key.Y + dy, key.Z + dz), out Vector3[]? others))
                {
                    continue;
                }

                foreach (Vector3 a in points)
                {
                    foreach (Vector3 b in others)
                    {
                        if (a != b)
                        {
                            best = MathF.Min(best, Vector3.Distance(a, b));
                        }
                    }
                }
            }
        }

        return best;
    }
}
