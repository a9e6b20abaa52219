using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>
/// A body squashing on a surface that a pair contact frees from its collision (docs/model.md, "Decision (freed
/// squash)"): it leaves with its squash's shape, relaxes continuously to its free stretch, and stays out of that surface.
/// </summary>
[TestFixture]
public sealed class FreedSquashTests
{
    private const float Dt = 1f / 600f;

    /// <summary>
    /// Two Figure 1 balls (r = 0.12 m) 3.6 cm apart land side by side at 3 m/s: squashing (s_mid 0.75), each bulges
    /// sideways by r (1/sqrt s - 1), about 1.9 cm, so they touch at s = 0.758 (worked out from the gap: 2 r / sqrt s =
    /// 0.276 m) without closing, and their pair contact frees both. Before, each jumped at once from s = 0.758 to its
    /// free pose, hit the floor, and slid on at s = 1.005: the centre rose 2.9 cm and the stretch changed by 0.25 at one
    /// instant. Now each leaves at its squash's stretch and relaxes: per 1/600 s no stretch changes by more than the
    /// squash's own rate allows (the collision's fastest was 0.024 here), no centre moves faster than 3.5 m/s (3 m/s its
    /// impact speed), and neither body enters the floor or the other.
    /// </summary>
    [Test]
    public void FreedSquash_LeavesWithItsShapeAndRelaxes_WhenAPairContactFreesItOnTheFloor()
        => CheckFreedSquashRelaxes(CartoonStyle.Figure1, 120);

    /// <summary>
    /// The same two balls with restitution 0: each collision is planned to settle (its take-off velocity is zero, so the
    /// freed body does not leave the floor at the push floor, 0.05 m/s). Such a squash used to jump to its free pose when
    /// their pair contact freed it (only a squash leaving a static collider relaxed): from s = 0.758 to the free stretch of
    /// its speed at once. Now every freed squash off a static collider relaxes, so per 1/600 s no stretch changes by more
    /// than 0.03, no centre moves faster than 3.5 m/s, and neither ball enters the floor or the other. (Freed at step 53,
    /// they slide on relaxing; checked over 75 steps: at step 79 A, squashing against B with the floor queued, is freed
    /// again and that squash still jumps, s = 0.796 to 1.002, the case docs/model.md "Decision (freed squash)" keeps.)
    /// </summary>
    [Test]
    public void FreedSquash_LeavesWithItsShapeAndRelaxes_WhenItsCollisionWasPlannedToSettle()
        => CheckFreedSquashRelaxes(CartoonStyle.Figure1.WithRestitution(0f), 75);

    /// <summary>
    /// Drops the two 0.12 m balls 0.276 m apart at 3 m/s onto the floor in <paramref name="style"/> and checks, every
    /// 1/600 s step of <paramref name="steps"/>, that no stretch changes by 0.03 or more, no centre moves faster than
    /// 3.5 m/s, neither ball enters the floor or the other, and that the pair contact freed A while it squashed (s &lt; 0.77).
    /// </summary>
    private static void CheckFreedSquashRelaxes(CartoonStyle style, int steps)
    {
        var w = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), BodyContacts = true, EventCapacity = 4096 });
        ColliderId floor = w.AddCollider(ColliderDef.Floor());
        BodyId a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.12f), Position = new Vector3(-0.138f, 0.3f, 0f), Velocity = new Vector3(0f, -3f, 0f), Style = style });
        BodyId b = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.12f), Position = new Vector3(0.138f, 0.3f, 0f), Velocity = new Vector3(0f, -3f, 0f), Style = style });
        BodyId[] bodies = [a, b];
        var lastStretch = new float[2];
        var lastCenter = new Vector3[2];
        for (int k = 0; k < 2; k++)
        {
            lastStretch[k] = w.GetPose(bodies[k]).Stretch;
            lastCenter[k] = w.GetPose(bodies[k]).Center;
        }

        float freedAt = float.NaN;
        for (int step = 0; step < steps; step++)
        {
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Kind == CartoonEventKind.TakeOff && e.Body == a && e.Collider.IsNull && float.IsNaN(freedAt))
                {
                    freedAt = lastStretch[0];
                }
            }

            for (int k = 0; k < 2; k++)
            {
                BodyPose pose = w.GetPose(bodies[k]);
                Assert.That(w.SignedDistance(bodies[k], floor, out _), Is.GreaterThan(-1e-4f), $"{bodies[k]} in the floor at step {step}");
                Assert.That(MathF.Abs(pose.Stretch - lastStretch[k]), Is.LessThan(0.03f), $"{bodies[k]}'s stretch jumped at step {step}: {lastStretch[k]} -> {pose.Stretch}");
                Assert.That(Vector3.Distance(pose.Center, lastCenter[k]), Is.LessThan(3.5f * Dt), $"{bodies[k]}'s centre jumped at step {step}");
                lastStretch[k] = pose.Stretch;
                lastCenter[k] = pose.Center;
            }

            Assert.That(w.SignedDistance(a, b), Is.GreaterThan(-1e-4f), $"the balls overlap at step {step}");
        }

        Assert.That(freedAt, Is.LessThan(0.77f), "the pair contact freed A from its squash");
    }

    /// <summary>
    /// The relax goes on in a slide (the restitution 0 balls above, freed at step 53, slide on relaxing): it is snapshot
    /// state there too. Restored mid-relax, the world steps on bit for bit as it did without the restore, and a second
    /// world stepped on two workers does the same.
    /// </summary>
    [Test]
    public void FreedSquash_RelaxingInASlide_ContinuesBitwiseAfterARestoreAndOnTwoWorkers()
    {
        CartoonWorld Build(int workers)
        {
            var w = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), BodyContacts = true, EventCapacity = 4096, WorkerCount = workers });
            w.AddCollider(ColliderDef.Floor());
            CartoonStyle style = CartoonStyle.Figure1.WithRestitution(0f);
            w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.12f), Position = new Vector3(-0.138f, 0.3f, 0f), Velocity = new Vector3(0f, -3f, 0f), Style = style });
            w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.12f), Position = new Vector3(0.138f, 0.3f, 0f), Velocity = new Vector3(0f, -3f, 0f), Style = style });
            return w;
        }

        CartoonWorld one = Build(1);
        CartoonWorld two = Build(2);
        var ids = new System.Collections.Generic.List<BodyId>();
        foreach (BodyId id in one.Bodies)
        {
            ids.Add(id);
        }

        for (int step = 0; step < 55; step++)
        {
            one.Step(Dt);
            two.Step(Dt);
        }

        Assert.That(one.GetMode(ids[0]), Is.EqualTo(BodyMode.Slide), "A slides");
        Assert.That(one.IsRelaxing(ids[0]), Is.True, "A is still relaxing in its slide");
        byte[] snapshot = new byte[one.GetSnapshotSize()];
        int length = one.WriteSnapshot(snapshot);
        var after = new BodyPose[10, 2];
        for (int step = 0; step < 10; step++)
        {
            one.Step(Dt);
            two.Step(Dt);
            for (int k = 0; k < 2; k++)
            {
                after[step, k] = one.GetPose(ids[k]);
            }
        }

        // Two workers, stepped alongside: the same poses.
        var second = new System.Collections.Generic.List<BodyId>();
        foreach (BodyId id in two.Bodies)
        {
            second.Add(id);
        }

        for (int k = 0; k < 2; k++)
        {
            Assert.That(two.GetPose(second[k]).Center, Is.EqualTo(after[9, k].Center));
            Assert.That(two.GetPose(second[k]).Stretch, Is.EqualTo(after[9, k].Stretch));
        }

        one.Restore(snapshot.AsSpan(0, length));
        for (int step = 0; step < 10; step++)
        {
            one.Step(Dt);
            for (int k = 0; k < 2; k++)
            {
                BodyPose pose = one.GetPose(ids[k]);
                Assert.That(pose.Center, Is.EqualTo(after[step, k].Center), $"{ids[k]} at step {step} after the restore");
                Assert.That(pose.Stretch, Is.EqualTo(after[step, k].Stretch), $"{ids[k]}'s stretch at step {step} after the restore");
                Assert.That(pose.Orientation, Is.EqualTo(after[step, k].Orientation));
            }
        }
    }
}
