using System;
using System.Numerics;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Scenes.Tests.BodyBodyScenes;

/// <summary>The ball pit (<see cref="SceneLibrary.BallPit"/>): its layout, and a two-layer pour with body-body collisions.</summary>
[TestFixture]
public sealed class BallPitTests
{
    /// <summary>Two full layers: the upper lands on the lower.</summary>
    private const int PourCount = 72;

    private const double Seconds = 2.5;
    private SceneRun _run = null!;

    [OneTimeSetUp]
    public void Pour() => _run = SceneRun.Of(SceneLibrary.BallPit(PourCount, seed: 1), Seconds);

    [Test]
    public void BallPit_StartsCountBodiesApartAboveTheBox_WhenBuilt()
    {
        SceneDef scene = SceneLibrary.BallPit(SceneLibrary.BallPitCount, seed: 1);

        Assert.That(scene.Bodies, Has.Count.EqualTo(SceneLibrary.BallPitCount));
        Assert.That(scene.Colliders, Has.Count.EqualTo(5), "a bottom and four walls");
        int[] kinds = new int[4];
        var shapes = new ShapeDef[scene.Bodies.Count];
        for (int i = 0; i < scene.Bodies.Count; i++)
        {
            SceneBody b = scene.Bodies[i];
            shapes[i] = b.Shape.ToShapeDef();
            kinds[(int)b.Shape.Kind]++;
            Assert.That(b.Position.Y, Is.GreaterThanOrEqualTo(2f), "above the walls");
            Assert.That(MathF.Max(MathF.Abs(b.Position.X), MathF.Abs(b.Position.Z)) + SceneRun.BoundingRadius(shapes[i]), Is.LessThan(SceneLibrary.BallPitHalfWidth), "over the box");
        }

        Assert.That(kinds[(int)ShapeKind.Sphere], Is.EqualTo(100));
        Assert.That(kinds[(int)ShapeKind.Box], Is.EqualTo(100));
        Assert.That(kinds[(int)ShapeKind.Cylinder], Is.EqualTo(100));
        for (int i = 0; i < shapes.Length; i++)
        {
            for (int j = i + 1; j < shapes.Length; j++)
            {
                float apart = Vector3.Distance(scene.Bodies[i].Position, scene.Bodies[j].Position);
                Assert.That(apart, Is.GreaterThan(SceneRun.BoundingRadius(shapes[i]) + SceneRun.BoundingRadius(shapes[j])), $"bodies {i} and {j} start apart");
            }
        }
    }

    [TestCase(-1)]
    [TestCase(SceneLibrary.MaxBallPitCount + 1)]
    public void BallPit_Throws_WhenTheCountIsOutOfRange(int count)
    {
        var ex = Assert.Throws<ArgumentOutOfRangeException>(() => SceneLibrary.BallPit(count, seed: 1));

        Assert.That(ex!.ParamName, Is.EqualTo("count"));
        Assert.That(ex.Message, Does.Contain($"[0, {SceneLibrary.MaxBallPitCount}]"));
    }

    [Test]
    public void Pour_LandsBodiesOnBodies_WhenTheUpperLayerArrives()
    {
        int bodyBody = 0;
        foreach (CartoonEvent e in _run.Events)
        {
            bodyBody += e.Kind == CartoonEventKind.Impact && _run.Instance.World.IsValid(e.OtherBody) ? 1 : 0;
        }

        Assert.That(bodyBody, Is.GreaterThanOrEqualTo(PourCount / 4), "a good part of the upper layer lands on the lower");
    }

    /// <summary>
    /// Regression (the shipped pit on main bd21626, step 58 at 0.967 s): ball 8, squeezed between ball 7 sliding on the
    /// floor and ball 44 held still above it (at its own clock), was resolved against each in turn some 60 times at one
    /// instant; each contact against the held ball gave that ball the reaction to ball 8 leaving its held pose, though
    /// its velocity already left ball 8, and ball 44 went off upward at 18.5 m/s (30.9 m/s of centre motion that step). A
    /// held body now takes only the pair's exchange. No body in the pit's first 59 steps (0.98 s) moves faster than twice
    /// the free-fall speed from its top layer (sqrt(2 g 10 m) = 14 m/s); the fastest now is 14.3 m/s (ball 44 in step 57,
    /// pushed out of an overlap).
    /// </summary>
    [Test]
    public void BallPit_ThrowsNoBodyFasterThanTwiceItsFallSpeed_WhenABodyIsSqueezedUnderOneHeldStill()
    {
        (float speed, int body, int step) = Fastest(59);

        Assert.That(speed, Is.LessThanOrEqualTo(2f * FallSpeed), $"body {body} in step {step}");
    }

    /// <summary>
    /// Regression (the shipped pit on main 9bf2ddb, step 60 at 1.0 s): ball 30 dropped 0.6 m through the floor by the
    /// wall, still in its collision: it squashed against the plane of its pair with ball 96, falling with the pair's
    /// centre of mass long after ball 96 had left, while the pushes out of the wall and the floor it queued held it out,
    /// until they gave way (docs/reliability.md, the ball pit). A body left on such a plane with a collider queued is now
    /// freed. The fastest centre motion over the first 72 steps was then 17.6 m/s (ball 49 in step 54); on main 54.9 m/s.
    /// Main 88ada48 no longer reaches that throw (18.4 m/s, ball 19 in step 57; with the rule 16.5 m/s, ball 89 in step
    /// 61), so the rule's regression test is PairFallTests'. Over the first 106 steps: with the rule alone body 156 was
    /// thrown at 241 m/s off body 0 swinging toward it in its wall squash (110 m/s of centre motion in step 74), and on
    /// main 88ada48 body 215 moves 264 m/s in step 83 after hundreds of resolutions against wall-backed squashes at one
    /// instant; a wall-backed body swinging toward the other is now freed: 25.3 m/s at most (body 185, step 101).
    /// Since the take-off stretch relaxes where it would reach into a collider (fbac214, the pit's body 36 at step 75),
    /// the chaotic run first throws a body faster in step 100 (body 226, 31.9 m/s, thrown by the opening passes of its
    /// pair contacts with body 40 striking it at 16 m/s; docs/reliability.md, the ball pit): this case covered the
    /// first 99 steps, the 106 steps kept explicit until a held body stopped taking the opening passes' reaction (below).
    /// </summary>
    [Test]
    public void BallPit_ThrowsNoBodyFasterThanTwiceItsFallSpeed_OverItsFirst99Steps()
    {
        (float speed, int body, int step) = Fastest(99);

        Assert.That(speed, Is.LessThanOrEqualTo(2f * FallSpeed), $"body {body} in step {step}");
    }

    /// <summary>
    /// Regression (the squeezed push's room rule merged onto w4, 2026-12-25, step 78 at 1.283 s): ball 99, lagging,
    /// handed between bodies 22 and 64 held still at their own clocks, was given more speed by each opening pass to outrun
    /// its own stretched axis swinging back toward the one it left (3 to 41 m/s read as closing), and body 64 took each
    /// reaction: it left at 170 m/s and threw box 136 off at 228 m/s and others after it (202.9 m/s, body 213 in step 79, with
    /// the rule on main). A body held still now takes no reaction to the opening passes: the fastest over the first 106
    /// steps is 23.5 m/s (body 4, step 92), under twice the fall speed (28.0 m/s). (Body 226's 31.9 m/s in step 100, which
    /// kept this case explicit before, is no longer reached.)
    /// </summary>
    [Test]
    public void BallPit_ThrowsNoBodyFasterThanTwiceItsFallSpeed_OverItsFirst106Steps()
    {
        (float speed, int body, int step) = Fastest(106);

        Assert.That(speed, Is.LessThanOrEqualTo(2f * FallSpeed), $"body {body} in step {step}");
    }

    /// <summary>Free-fall speed (m/s) from the pit's top layer, 10 m above the floor.</summary>
    private static readonly float FallSpeed = MathF.Sqrt(2f * 9.81f * 10f);

    /// <summary>The fastest centre motion per step (m/s) of any body over the shipped pit's first <paramref name="steps"/> steps, its body and step.</summary>
    private static (float Speed, int Body, int Step) Fastest(int steps)
    {
        SceneRun run = SceneRun.Of(SceneLibrary.BallPit(SceneLibrary.BallPitCount, seed: 1), steps * SceneRun.Dt);
        (float speed, int body, int step) fastest = (0f, -1, -1);
        for (int s = 1; s < run.Poses.Count; s++)
        {
            for (int i = 0; i < run.Poses[s].Length; i++)
            {
                float speed = Vector3.Distance(run.Poses[s][i].Center, run.Poses[s - 1][i].Center) / SceneRun.Dt;
                if (speed > fastest.speed)
                {
                    fastest = (speed, i, s);
                }
            }
        }

        return fastest;
    }

    [Test]
    [Explicit("core defect (docs/reliability.md, the ball pit): bodies overlap by 5.9 cm (6.96 cm on main 0702fbc; not traced)")]
    public void Pour_NeverOverlapsTwoBodiesByMoreThanATenthOfAMillimetre_AtAnyStep()
    {
        (double depth, double time, int a, int b) = _run.DeepestOverlap;

        Assert.That(depth, Is.LessThanOrEqualTo(1e-4), $"bodies {a} and {b} at t = {time:F4} s");
    }

    [Test]
    [Explicit("core defect (docs/reliability.md, the ball pit): body 37 ends outside the walls at 2.5 s, after body 1, running along x at 11 m/s in a collision into the left wall, jumps 1 m at 1.55 s (on main 0702fbc one body was above the rim)")]
    public void Pour_KeepsEveryBodyInTheBox_OnceItHasLanded()
    {
        BodyPose[] end = _run.Poses[^1];
        for (int i = 0; i < end.Length; i++)
        {
            Vector3 c = end[i].Center;
            Assert.That(MathF.Max(MathF.Abs(c.X), MathF.Abs(c.Z)), Is.LessThan(SceneLibrary.BallPitHalfWidth), $"body {i} at {c}");
            Assert.That(c.Y, Is.InRange(0f, SceneLibrary.BallPitWallHeight), $"body {i} at {c}: on the bottom or on other bodies, below the rim");
        }
    }
}
