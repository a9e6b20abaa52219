using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

[TestFixture]
public sealed class StackingTests
{
    private const float Dt = 1f / 60f;

    private static readonly Quaternion Upright = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);

    private static CartoonWorld Stack(ShapeDef[] shapes, float[] heights, out BodyId[] bodies)
    {
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        w.AddCollider(ColliderDef.Floor());
        bodies = new BodyId[shapes.Length];
        float y = 0f;
        for (int k = 0; k < shapes.Length; k++)
        {
            // Each body starts 1 mm above the one below it, undeformed.
            // The principal axis (local x) stands vertical, as a falling body holds it.
            bodies[k] = w.CreateBody(new BodyDef { Shape = shapes[k], Position = new Vector3(0f, y + 0.5f * heights[k] + 1e-3f, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
            y += heights[k] + 1e-3f;
        }

        return w;
    }

    private static void AssertHoldsStill(CartoonWorld w, BodyId[] bodies, float[] heights)
    {
        for (int k = 0; k < 120; k++)
        {
            w.Step(Dt);
        }

        var settled = new Vector3[bodies.Length];
        for (int b = 0; b < bodies.Length; b++)
        {
            settled[b] = w.GetPose(bodies[b]).Center;
            Assert.That(w.GetMode(bodies[b]), Is.EqualTo(BodyMode.Rest), $"body {b} after 2 s");
        }

        // No jitter: a stack at rest on a still floor is held in the frames of bodies that do not move, so no step may
        // move any body at all (bitwise; the bound is 0, not a tolerance).
        var before = new Vector3[bodies.Length];
        float largestStep = 0f;
        for (int k = 0; k < 480; k++)
        {
            for (int b = 0; b < bodies.Length; b++)
            {
                before[b] = w.GetPose(bodies[b]).Center;
            }

            w.Step(Dt);
            for (int b = 0; b < bodies.Length; b++)
            {
                largestStep = MathF.Max(largestStep, Vector3.Distance(w.GetPose(bodies[b]).Center, before[b]));
            }
        }

        TestContext.Out.WriteLine($"largest move of any body in one step between 2 s and 10 s: {largestStep:E3} m");
        Assert.That(largestStep, Is.EqualTo(0f), "jitter");

        float bottom = 0f;
        for (int b = 0; b < bodies.Length; b++)
        {
            Vector3 p = w.GetPose(bodies[b]).Center;
            Assert.That(Vector3.Distance(p, settled[b]), Is.LessThan(1e-4f), $"body {b} moved between 2 s and 10 s");
            Assert.That(w.GetMode(bodies[b]), Is.EqualTo(BodyMode.Rest), $"body {b} after 10 s");
            // No sinking: each body stands on the one below (to the contact skin), not in it.
            Assert.That(p.Y - 0.5f * heights[b], Is.EqualTo(bottom).Within(1e-4f + 2e-3f), $"body {b}'s bottom");
            Assert.That(p.Y - 0.5f * heights[b], Is.GreaterThan(bottom - 1e-4f), $"body {b} sinks");
            bottom = p.Y + 0.5f * heights[b];
        }
    }

    [Test]
    public void ThreeBoxes_HoldStill_WhenStackedOnAFloor()
    {
        ShapeDef box = ShapeDef.Box(new Vector3(0.25f, 0.5f, 0.5f));
        float[] heights = { 0.5f, 0.5f, 0.5f };
        CartoonWorld w = Stack(new[] { box, box, box }, heights, out BodyId[] bodies);
        AssertHoldsStill(w, bodies, heights);
    }

    [Test]
    public void SphereOnBox_HoldsStill_WhenStackedOnAFloor()
    {
        float[] heights = { 0.5f, 0.6f };
        CartoonWorld w = Stack(new[] { ShapeDef.Box(new Vector3(0.25f, 0.5f, 0.5f)), ShapeDef.Sphere(0.3f) }, heights, out BodyId[] bodies);
        AssertHoldsStill(w, bodies, heights);
    }

    [Test]
    public void TopBody_Falls_WhenTheBodyUnderItIsRemoved()
    {
        ShapeDef box = ShapeDef.Box(new Vector3(0.25f, 0.5f, 0.5f));
        CartoonWorld w = Stack(new[] { box, box }, new[] { 0.5f, 0.5f }, out BodyId[] bodies);
        for (int k = 0; k < 120; k++)
        {
            w.Step(Dt);
        }

        Assert.That(w.GetMode(bodies[1]), Is.EqualTo(BodyMode.Rest));
        float resting = w.GetPose(bodies[1]).Center.Y;
        Assert.That(resting, Is.GreaterThan(0.7f));
        w.DestroyBody(bodies[0]);
        for (int k = 0; k < 360; k++)
        {
            w.Step(Dt);
        }

        Assert.That(w.GetMode(bodies[1]), Is.EqualTo(BodyMode.Rest));
        Assert.That(w.GetPose(bodies[1]).Center.Y, Is.EqualTo(0.25f).Within(1e-3f));
    }

    [Test]
    public void TwoSpheres_HoldStill_WhenStackedOnAFloor()
    {
        float[] heights = { 0.6f, 0.4f };
        CartoonWorld w = Stack(new[] { ShapeDef.Sphere(0.3f), ShapeDef.Sphere(0.2f) }, heights, out BodyId[] bodies);
        AssertHoldsStill(w, bodies, heights);
    }

    [Test]
    public void TwoBoxes_HoldStill_WhenStackedOnAFloor()
    {
        ShapeDef box = ShapeDef.Box(new Vector3(0.25f, 0.5f, 0.5f));
        float[] heights = { 0.5f, 0.5f };
        CartoonWorld w = Stack(new[] { box, box }, heights, out BodyId[] bodies);
        AssertHoldsStill(w, bodies, heights);
    }

    /// <summary>
    /// A box 0.5 m tall (Figure 1 style, r = 0.5) resting on a floor, and a second one 3 cm above it moving down at
    /// <paramref name="v0"/> (the gap is wider than the free-flight stretch reaches, so the two meet by the fall).
    /// Returns the approach speed of the landing (the impact event's) and the top box's mode right after it.
    /// </summary>
    private static (float Speed, BodyMode After, bool BottomWoke, bool TopSquashed, float Gap) Land(float v0)
    {
        ShapeDef box = ShapeDef.Box(new Vector3(0.25f, 0.5f, 0.5f));
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        w.AddCollider(ColliderDef.Floor());
        BodyId bottom = w.CreateBody(new BodyDef { Shape = box, Position = new Vector3(0f, 0.2505f, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        for (int k = 0; k < 120; k++)
        {
            w.Step(Dt);
        }

        Assert.That(w.GetMode(bottom), Is.EqualTo(BodyMode.Rest), "setup: the bottom box rests");
        float top = w.GetPose(bottom).Center.Y + 0.25f;
        BodyId upper = w.CreateBody(new BodyDef { Shape = box, Position = new Vector3(0f, top + 0.03f + 0.25f, 0f), Velocity = new Vector3(0f, -v0, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        float speed = float.NaN;
        bool woke = false, squashed = false;
        for (int k = 0; k < 60 && float.IsNaN(speed); k++)
        {
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Kind == CartoonEventKind.Impact && e.Body == upper && e.OtherBody == bottom)
                {
                    speed = e.Speed;
                }

                woke |= e.Kind == CartoonEventKind.WokeUp && e.Body == bottom;
                squashed |= e.Kind == CartoonEventKind.MaxSquash && e.Body == upper;
            }
        }

        BodyMode after = w.GetMode(upper);
        squashed |= after == BodyMode.Collision;
        TestContext.Out.WriteLine($"v0 {v0} m/s: landed at {speed} m/s, then {after}");
        return (speed, after, woke, squashed, w.SignedDistance(upper, bottom));
    }

    // The visibility rule for the 0.5 m box: h = max(1 mm, 1 % of 0.5 m) = 5 mm; a bounce at r = sqrt(0.5 * 0.5) = 0.5
    // rises that high from v_n = sqrt(2 * 9.81 * 0.005) / 0.5 = 0.6264 m/s.
    private const float VisibleLanding = 0.6264f;

    [Test]
    public void Landing_RestsAtOnce_WhenTooSlowForAVisibleBounce()
    {
        (float speed, BodyMode after, bool woke, bool squashed, float gap) = Land(0.2f);
        Assert.That(speed, Is.InRange(0.8f * VisibleLanding, VisibleLanding), "setup: a landing just under the visible bounce");
        Assert.That(after, Is.EqualTo(BodyMode.Rest), "rests in the step it lands");
        Assert.That(squashed, Is.False, "no squash is played");
        Assert.That(woke, Is.False, "the body below is not disturbed");
        Assert.That(gap, Is.InRange(-1e-4f, 2e-3f));
    }

    [Test]
    public void Landing_Squashes_WhenFastEnoughForAVisibleBounce()
    {
        (float speed, BodyMode after, _, bool squashed, _) = Land(0.45f);
        Assert.That(speed, Is.InRange(VisibleLanding, 1.2f * VisibleLanding), "setup: a landing just over the visible bounce");
        Assert.That(after, Is.EqualTo(BodyMode.Collision));
        Assert.That(squashed, Is.True);
    }

    [Test]
    public void Stack_IsCarried_ByAMovingPlatform()
    {
        ShapeDef box = ShapeDef.Box(new Vector3(0.25f, 0.5f, 0.5f));
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        var platformDef = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(3f, 0.25f, 3f));
        platformDef.IsKinematic = true;
        ColliderId platform = w.AddCollider(platformDef);
        var bodies = new BodyId[2];
        for (int k = 0; k < 2; k++)
        {
            bodies[k] = w.CreateBody(new BodyDef { Shape = box, Position = new Vector3(0f, 0.251f + 0.501f * k, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        }

        for (int k = 0; k < 120; k++)
        {
            w.Step(Dt);
        }

        Vector3[] start = { w.GetPose(bodies[0]).Center, w.GetPose(bodies[1]).Center };
        Assert.That(w.GetMode(bodies[1]), Is.EqualTo(BodyMode.Rest), "setup: the stack rests");
        // The platform moves 1 m/s sideways for 2 s: the stack goes with it, the top box on the bottom one.
        for (int k = 1; k <= 120; k++)
        {
            w.MoveKinematic(platform, new Vector3(1f * k * Dt, -0.25f, 0f));
            w.Step(Dt);
            Assert.That(w.SignedDistance(bodies[1], bodies[0]), Is.InRange(-1e-4f, 2e-3f), $"step {k}");
        }

        for (int b = 0; b < 2; b++)
        {
            Vector3 moved = w.GetPose(bodies[b]).Center - start[b];
            TestContext.Out.WriteLine($"body {b} moved {moved}, mode {w.GetMode(bodies[b])}");
            Assert.That(moved.X, Is.EqualTo(2f).Within(1e-3f), $"body {b}");
            Assert.That(moved.Y, Is.EqualTo(0f).Within(1e-4f), $"body {b}");
            Assert.That(w.GetMode(bodies[b]), Is.EqualTo(BodyMode.Rest), $"body {b}");
        }
    }

    [Test]
    public void TopBody_Falls_WhenTheBodyUnderItIsKnockedAway()
    {
        ShapeDef box = ShapeDef.Box(new Vector3(0.25f, 0.5f, 0.5f));
        CartoonWorld w = Stack(new[] { box, box }, new[] { 0.5f, 0.5f }, out BodyId[] bodies);
        for (int k = 0; k < 120; k++)
        {
            w.Step(Dt);
        }

        Assert.That(w.GetMode(bodies[1]), Is.EqualTo(BodyMode.Rest), "setup");
        w.SetVelocity(bodies[0], new Vector3(6f, 0f, 0f));
        bool woke = false;
        for (int k = 0; k < 240; k++)
        {
            w.Step(Dt);
            woke |= w.GetMode(bodies[1]) == BodyMode.FreeSpace;
        }

        Assert.That(woke, Is.True, "the top box falls");
        Assert.That(w.GetMode(bodies[1]), Is.EqualTo(BodyMode.Rest));
        Assert.That(w.GetPose(bodies[1]).Center.Y, Is.EqualTo(0.25f).Within(1e-3f), "on the floor");
    }

    /// <summary>Three boxes dropped 1 mm apart on a kinematic platform (moved by <see cref="StepCarried"/>: still, then 1 m/s sideways).</summary>
    private static (CartoonWorld World, ColliderId Platform) CarriedStack(int workers)
    {
        ShapeDef box = ShapeDef.Box(new Vector3(0.25f, 0.5f, 0.5f));
        var w = new CartoonWorld(new WorldDef { BodyContacts = true, WorkerCount = workers });
        var platformDef = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(3f, 0.25f, 3f));
        platformDef.IsKinematic = true;
        ColliderId platform = w.AddCollider(platformDef);
        for (int k = 0; k < 3; k++)
        {
            w.CreateBody(new BodyDef { Shape = box, Position = new Vector3(0f, 0.251f + 0.501f * k, 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
        }

        return (w, platform);
    }

    private static void StepCarried(CartoonWorld w, ColliderId platform, int from, int to, int moveFrom = 120)
    {
        for (int k = from; k < to; k++)
        {
            w.MoveKinematic(platform, new Vector3(1f * MathF.Max(0, k + 1 - moveFrom) * Dt, -0.25f, 0f));
            w.Step(Dt);
        }
    }

    [Test]
    public void CarriedStack_AllocatesNothing_WhileItLandsSettlesAndIsCarried()
    {
        // A twin world runs the same motion first, so the runtime's one-time work on this thread (first calls of rare
        // branches, lazily built statics) is done before the count; what is left is the step's own allocation.
        (CartoonWorld twin, ColliderId twinPlatform) = CarriedStack(1);
        StepCarried(twin, twinPlatform, 0, 240);
        (CartoonWorld w, ColliderId platform) = CarriedStack(1);
        StepCarried(w, platform, 0, 2);
        long before = GC.GetAllocatedBytesForCurrentThread();
        StepCarried(w, platform, 2, 240);
        long bytes = GC.GetAllocatedBytesForCurrentThread() - before;
        Assert.That(w.ComputeStateHash(), Is.EqualTo(twin.ComputeStateHash()), "setup: the twin ran the same motion");
        Assert.That(bytes, Is.Zero);
    }

    [Test]
    public void CarriedStack_StepsBitIdentically_OnOneAndTwoWorkersAndAfterARestore()
    {
        (CartoonWorld one, ColliderId p1) = CarriedStack(1);
        (CartoonWorld two, ColliderId p2) = CarriedStack(2);
        StepCarried(one, p1, 0, 40);
        StepCarried(two, p2, 0, 40);
        // A snapshot taken while the stack lands and squashes, restored into a fresh world, continues bit for bit.
        var bytes = new byte[one.GetSnapshotSize()];
        one.WriteSnapshot(bytes);
        CartoonWorld restored = CartoonWorld.FromSnapshot(bytes);
        ColliderId p3 = p1;
        StepCarried(one, p1, 40, 240);
        StepCarried(two, p2, 40, 240);
        StepCarried(restored, p3, 40, 240);
        Assert.That(two.ComputeStateHash(), Is.EqualTo(one.ComputeStateHash()), "two workers");
        Assert.That(restored.ComputeStateHash(), Is.EqualTo(one.ComputeStateHash()), "restored");
        foreach (BodyId b in one.Bodies)
        {
            Assert.That(one.GetMode(b), Is.EqualTo(BodyMode.Rest), "the stack rests on the moving platform");
        }
    }

    /// <summary>
    /// Regression: the bottom box of a stack dropped onto a platform moving sideways at 1 m/s squashes on it, carried at
    /// 1 m/s, when the box above lands on it; the pair contact that followed took it out of its collision into free
    /// flight and turned its axis onto its velocity at once, unchecked (across: a box 0.5 m tall and 1 m wide then stood
    /// 1 m tall), 0.25 m into the platform and 23 cm into the box above, and the pushes out of those threw one box about
    /// 40 m up and sent one through the platform. The turn now keeps out of colliders (as a body woken from rest does):
    /// every box stays on the platform, none below its top and none thrown up.
    /// </summary>
    [Test]
    public void StackDroppedOnAMovingPlatform_StaysOnThePlatform_WhenItsBottomBoxIsFreedInAPairContact()
    {
        (CartoonWorld w, ColliderId platform) = CarriedStack(1);
        float lowest = float.PositiveInfinity, highest = float.NegativeInfinity;
        for (int k = 0; k < 200; k++)
        {
            StepCarried(w, platform, k, k + 1, moveFrom: 0);
            foreach (BodyId b in w.Bodies)
            {
                float y = w.GetPose(b).Center.Y;
                lowest = MathF.Min(lowest, y);
                highest = MathF.Max(highest, y);
            }
        }

        // A box's centre stands 0.25 m above what holds it, 0.19 m at its deepest squash (s = 0.75).
        Assert.That(lowest, Is.GreaterThan(0.15f), "no box sinks into the platform");
        Assert.That(highest, Is.LessThan(2f), "no box is thrown up (the stack's top starts at 1.5 m)");
    }

    /// <summary>
    /// Regression: the bottom box of a stack dropped onto a platform moving at 1 m/s squashes on it in a slow landing
    /// (a collision planned to end at rest) when the box above lands on it. The pair contact freed it into free flight:
    /// its pose jumped from the squash to its free pose, stretched along its velocity about its centre, 2.5 cm into the
    /// platform; it hit the platform at once at no speed, squashed, and was freed again by the same pair, at one instant,
    /// until its event budget ran out, and flew on inside (7.7 to 8.6 cm at the ends of later collisions). Now a body
    /// squashing on a support in a collision that ends at rest, pressed onto it by the pair, rests there at once.
    /// </summary>
    [Test]
    public void StackDroppedOnAMovingPlatform_NeverReachesIntoIt_WhenTheBoxAboveLandsOnTheSquashingBottomBox()
    {
        (CartoonWorld w, ColliderId platform) = CarriedStack(1);
        float deepest = 0f;
        string where = "";
        int pairImpacts = 0;
        for (int k = 0; k < 200; k++)
        {
            StepCarried(w, platform, k, k + 1, moveFrom: 0);
            foreach (CartoonEvent e in w.Events)
            {
                pairImpacts += e.Kind == CartoonEventKind.Impact && !e.OtherBody.IsNull ? 1 : 0;
            }

            foreach (BodyId b in w.Bodies)
            {
                float d = w.SignedDistance(b, platform, out _);
                if (d < deepest)
                {
                    deepest = d;
                    where = $"{b} ({w.GetMode(b)}) at step {k}";
                }
            }
        }

        Assert.That(deepest, Is.GreaterThan(-1e-4f), where);
        Assert.That(pairImpacts, Is.GreaterThan(0), "the boxes met");
    }

    /// <summary>
    /// Three boxes dropped 1 mm apart onto a platform already moving at 1 m/s: each box picks up the speed of the one
    /// under it by friction (it slides on it, in its frame, and rests on it), so after 200 steps the stack rests, stacked,
    /// moving with the platform. A box that picks up 1 m/s by friction slips v^2 / (2 mu g) = 0.102 m behind what
    /// carries it (mu = 0.5, worked out by hand in <see cref="BodyFrictionTests"/>), and the platform runs on for the
    /// 0.06 s at most that a box takes to land on what is under it: box k (0 at the bottom, which the platform picks up
    /// the same way) lags the platform's travel by at most (k + 1) (0.102 m + 0.06 m). (The bottom box rested on the
    /// platform at once while its squash turned it onto the slide's line and the turn's rise took the slide's speed back;
    /// a squash that ends in a picked-up slide now keeps its axis: docs/model.md, "Decision (picked up by a moving collider)".)
    /// </summary>
    [Test]
    public void StackDroppedOnAMovingPlatform_IsCarried()
    {
        (CartoonWorld w, ColliderId platform) = CarriedStack(1);
        StepCarried(w, platform, 0, 200, moveFrom: 0);
        var bodies = new BodyId[3];
        int n = 0;
        foreach (BodyId b in w.Bodies)
        {
            bodies[n++] = b;
        }

        float travel = 200 * Dt;
        float bottom = 0f;
        for (int k = 0; k < 3; k++)
        {
            BodyId b = bodies[k];
            BodyPose pose = w.GetPose(b);
            TestContext.Out.WriteLine($"box {k}: {w.GetMode(b)} at {pose.Center}, velocity {w.GetMotion(b).Velocity}");
            Assert.That(w.GetMode(b), Is.EqualTo(BodyMode.Rest), $"box {k}");
            Assert.That(w.GetMotion(b).Velocity.X, Is.EqualTo(1f).Within(1e-5f), $"box {k} moves with the platform");
            Assert.That(pose.Center.X, Is.InRange(travel - (k + 1) * (0.102f + 0.06f), travel + 1e-3f), $"box {k}");
            // Stacked: each box stands on the one below (to the contact skin).
            Assert.That(pose.Center.Y - 0.25f, Is.EqualTo(bottom).Within(2e-3f), $"box {k}'s bottom");
            bottom = pose.Center.Y + 0.25f;
        }

        Assert.That(w.SignedDistance(bodies[1], bodies[0]), Is.InRange(-1e-4f, 2e-3f), "the middle box on the bottom one");
        Assert.That(w.SignedDistance(bodies[2], bodies[1]), Is.InRange(-1e-4f, 2e-3f), "the top box on the middle one");
    }

    [Test]
    public void StackDroppedOnAMovingPlatform_AllocatesNothing_WhileItsBoxesSlideOnEachOther()
    {
        // The twin world as above: its run takes the runtime's one-time work out of the count (3,648 B were seen once in
        // a full Debug run without it, and never alone).
        (CartoonWorld twin, ColliderId twinPlatform) = CarriedStack(1);
        StepCarried(twin, twinPlatform, 0, 200, moveFrom: 0);
        (CartoonWorld w, ColliderId platform) = CarriedStack(1);
        StepCarried(w, platform, 0, 2, moveFrom: 0);
        // Two windows, the lesser counted (as World/AllocationTests): an allocation per step shows in both, a one-time one
        // of the runtime in one only (1,744 B were seen once in a clean-clone Debug CI run even after the twin's run).
        long before = GC.GetAllocatedBytesForCurrentThread();
        StepCarried(w, platform, 2, 100, moveFrom: 0);
        long first = GC.GetAllocatedBytesForCurrentThread() - before;
        before = GC.GetAllocatedBytesForCurrentThread();
        StepCarried(w, platform, 100, 200, moveFrom: 0);
        long second = GC.GetAllocatedBytesForCurrentThread() - before;
        Assert.That(w.ComputeStateHash(), Is.EqualTo(twin.ComputeStateHash()), "setup: the twin ran the same motion");
        Assert.That(Math.Min(first, second), Is.Zero, $"bytes in the two windows: {first} and {second}");
    }

    [Test]
    public void StackDroppedOnAMovingPlatform_StepsBitIdentically_OnOneAndTwoWorkersAndAfterARestoreMidSlide()
    {
        (CartoonWorld one, ColliderId p1) = CarriedStack(1);
        (CartoonWorld two, ColliderId p2) = CarriedStack(2);
        // The snapshot is taken at the first step a box slides (on the platform or the box below), and so mid-slide.
        bool sliding = false;
        int at = 0;
        while (!sliding && at < 60)
        {
            StepCarried(one, p1, at, at + 1, moveFrom: 0);
            StepCarried(two, p2, at, at + 1, moveFrom: 0);
            at++;
            foreach (BodyId b in one.Bodies)
            {
                sliding |= one.GetMode(b) == BodyMode.Slide;
            }
        }

        Assert.That(sliding, Is.True, "setup: a box slides when the snapshot is taken");
        var bytes = new byte[one.GetSnapshotSize()];
        one.WriteSnapshot(bytes);
        CartoonWorld restored = CartoonWorld.FromSnapshot(bytes);
        StepCarried(one, p1, at, 200, moveFrom: 0);
        StepCarried(two, p2, at, 200, moveFrom: 0);
        StepCarried(restored, p1, at, 200, moveFrom: 0);
        Assert.That(two.ComputeStateHash(), Is.EqualTo(one.ComputeStateHash()), "two workers");
        Assert.That(restored.ComputeStateHash(), Is.EqualTo(one.ComputeStateHash()), "restored");
    }
}

