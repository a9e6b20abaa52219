using System;
using System.Collections.Generic;
using System.Numerics;
using NUnit.Framework;

namespace CartoonSim.Scenes.Tests.BodyBodyScenes;

/// <summary>The billiards break (<see cref="SceneLibrary.Billiards"/>): its layout, and what body-body collisions make of it.</summary>
[TestFixture]
public sealed class BilliardsTests
{
    private const double Seconds = 1.5;
    private SceneRun _run = null!;

    [OneTimeSetUp]
    public void RunTheBreak() => _run = SceneRun.Of(SceneLibrary.Billiards(), Seconds);

    [Test]
    public void Billiards_RacksFifteenBallsOneMillimetreApart_WhenBuilt()
    {
        SceneDef scene = SceneLibrary.Billiards();
        float r = SceneLibrary.BilliardBallRadius;

        Assert.That(scene.Bodies, Has.Count.EqualTo(16));
        Assert.That(scene.Bodies[0].Velocity, Is.EqualTo(new Vector3(SceneLibrary.CueSpeed, 0f, 0f)));
        Assert.That(scene.Bodies[1].Position, Is.EqualTo(new Vector3(0.6f, r, 0f)), "the apex on the foot spot");
        int touching = 0;
        for (int i = 0; i < 16; i++)
        {
            Assert.That(scene.Bodies[i].Position.Y, Is.EqualTo(r), "every ball sits on the table");
            for (int j = i + 1; j < 16; j++)
            {
                float gap = Vector3.Distance(scene.Bodies[i].Position, scene.Bodies[j].Position) - (2f * r);
                Assert.That(gap, Is.GreaterThan(0.0009f), $"balls {i} and {j}");
                touching += gap < 0.0011f ? 1 : 0;
            }
        }

        // A triangle of 15 has 3 * (1 + 2 + 3 + 4) = 30 neighbouring pairs.
        Assert.That(touching, Is.EqualTo(30));
    }

    [Test]
    [Explicit("Open defect (docs/reliability.md, the billiards break): the one-instant cradle of stuck-pair contacts is resolved pair by pair, so the spread is luck: 8 of the 15 move at the scene's 8 m/s, 7 to 14 at cue speeds of 6 to 10 m/s or 2 mm off the axis")]
    public void Break_SetsAtLeastTenRackBallsMoving_WithinASecondAndAHalf()
    {
        BodyPose[] start = _run.Poses[0], end = _run.Poses[^1];
        int moved = 0;
        for (int i = 1; i < 16; i++)
        {
            moved += Vector3.Distance(start[i].Center, end[i].Center) > 0.05f ? 1 : 0;
        }

        Assert.That(moved, Is.GreaterThanOrEqualTo(10), "the cue ball's momentum spreads through the rack");
    }

    [Test]
    public void Break_NeverOverlapsTwoBallsByMoreThanATenthOfAMillimetre_AtAnyStep()
    {
        (double depth, double time, int a, int b) = _run.DeepestOverlap;

        Assert.That(depth, Is.LessThanOrEqualTo(1e-4), $"balls {a} and {b} at t = {time:F4} s");
    }

    [Test]
    public void Break_SquashesTheCueBallAndTheApexBall_WhenTheyMeet()
    {
        BodyId cue = _run.Instance.Bodies[0], apex = _run.Instance.Bodies[1];
        CartoonEvent? meeting = null;
        foreach (CartoonEvent e in _run.Events)
        {
            if (e.Kind == CartoonEventKind.Impact && ((e.Body == cue && e.OtherBody == apex) || (e.Body == apex && e.OtherBody == cue)))
            {
                meeting = e;
                break;
            }
        }

        Assert.That(meeting, Is.Not.Null, "an impact event names both balls");

        // 1.08 m between the cue ball's front and the apex ball: 0.135 s at 8 m/s, and a little more, as the cue ball
        // skips on the table (each tiny floor collision holds it at its contact point for a moment).
        Assert.That(meeting!.Value.Time, Is.InRange(1.08 / SceneLibrary.CueSpeed, 0.25));
        float cueSquash = float.PositiveInfinity, apexSquash = float.PositiveInfinity;
        foreach (BodyPose[] poses in _run.Poses)
        {
            cueSquash = MathF.Min(cueSquash, poses[0].Stretch);
            apexSquash = MathF.Min(apexSquash, poses[1].Stretch);
        }

        Assert.That(cueSquash, Is.LessThan(0.95f), "the cue ball squashes visibly");
        Assert.That(apexSquash, Is.LessThan(0.95f), "the apex ball squashes visibly");
    }

    [Test]
    public void Break_NeverLiftsABallMoreThanACentimetreOffTheTable_AtAnyStep()
    {
        // A ball of the break rolls on the table: resting, its lowest point touches the bed (y = 0). A ball freed from a
        // squash against a ball with the table queued, relaxing from its squash, was once carried 8 cm up by a slow body
        // collision and later thrown 0.22 m above the table. The lowest point is measured, not the centre, so a ball
        // squashed sideways (taller by its lateral scale) does not count as lifted.
        float r = SceneLibrary.BilliardBallRadius;
        float highest = float.NegativeInfinity;
        string where = "";
        for (int s = 0; s < _run.Poses.Count; s++)
        {
            BodyPose[] poses = _run.Poses[s];
            for (int i = 0; i < poses.Length; i++)
            {
                float gap = LowestPoint(poses[i], r);
                if (gap > highest)
                {
                    highest = gap;
                    where = $"ball {i} at step {s}: {poses[i].Center}, s = {poses[i].Stretch}, {poses[i].Mode}";
                }
            }
        }

        TestContext.Out.WriteLine($"highest lowest point: {highest:F4} m ({where})");
        Assert.That(highest, Is.LessThanOrEqualTo(0.01f), where);
    }

    [Test]
    public void LowestPoint_IsTheCentreHeightLessTheVerticalHalfExtent_OfATurnedSquashedSphere()
    {
        // A sphere of radius 0.1 squashed to s = 0.64 along x (volume mode: lateral scale 1/sqrt(0.64) = 1.25), its
        // axis turned 90 degrees about z onto +y: its vertical half extent is 0.1 * 0.64 = 0.064, so from a centre at
        // y = 0.5 its lowest point is at 0.436. Unturned, the vertical half extent is the lateral 0.125: 0.375.
        var centre = new Vector3(0f, 0.5f, 0f);
        var scale = new Vector3(0.64f, 1.25f, 1.25f);
        Quaternion up = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);

        Assert.That(LowestPoint(centre, up, scale, 0.1f), Is.EqualTo(0.436f).Within(1e-6f));
        Assert.That(LowestPoint(centre, Quaternion.Identity, scale, 0.1f), Is.EqualTo(0.375f).Within(1e-6f));
    }

    /// <summary>Height above y = 0 of the lowest point of a sphere of radius <paramref name="r"/> in <paramref name="pose"/>.</summary>
    private static float LowestPoint(BodyPose pose, float r) => LowestPoint(pose.Center, pose.Orientation, pose.Scale, r);

    /// <summary>Height above y = 0 of the lowest point of a sphere of radius <paramref name="r"/> scaled by <paramref name="scale"/> along the axes of <paramref name="orientation"/> about <paramref name="centre"/>.</summary>
    private static float LowestPoint(Vector3 centre, Quaternion orientation, Vector3 scale, float r)
    {
        // The deformed sphere is an ellipsoid with semi-axes r * scale_k along the frame's axes a_k; its half extent
        // along y is r * sqrt(sum_k (scale_k * a_k.y)^2).
        float ax = scale.X * Vector3.Transform(Vector3.UnitX, orientation).Y;
        float ay = scale.Y * Vector3.Transform(Vector3.UnitY, orientation).Y;
        float az = scale.Z * Vector3.Transform(Vector3.UnitZ, orientation).Y;
        return centre.Y - (r * MathF.Sqrt((ax * ax) + (ay * ay) + (az * az)));
    }

    [Test]
    public void Break_KeepsEveryBallOnTheTable_AtEveryStep()
    {
        Vector2 half = SceneLibrary.TableHalfSize;
        for (int s = 0; s < _run.Poses.Count; s++)
        {
            BodyPose[] poses = _run.Poses[s];
            for (int i = 0; i < poses.Length; i++)
            {
                Vector3 c = poses[i].Center;
                Assert.That(MathF.Abs(c.X) < half.X && MathF.Abs(c.Z) < half.Y && c.Y > 0f && c.Y < 0.2f, Is.True, $"ball {i} at step {s}: {c}");
            }
        }
    }
}
