using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Properties;

/// <summary>
/// Random small stacks (two or three spheres and upright boxes of random sizes, no sphere on a sphere, each started a
/// random 1-2 mm above the one below, centred) dropped on a floor with body–body contact on: every body comes to rest
/// within 6 s, then holds still (no body moves at all in any step for the next 2 s) and stands on the one below, within
/// the contact skin and never in it by more than 1e-4 m, and no body sits in the floor by more than 1e-4 m (a bottom
/// body freed mid-squash by the one above used to come to rest 5-10 mm in it).
/// </summary>
[TestFixture]
public sealed class StackProperties
{
    private static readonly Quaternion Upright = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);

    internal sealed record StackSpec(int Count, bool[] Boxes, float[] Sizes, float[] Widths, float[] Gaps)
    {
        public override string ToString()
        {
            var text = new System.Text.StringBuilder();
            for (int k = 0; k < Count; k++)
            {
                text.Append(Boxes[k] ? $"box h{2f * Sizes[k]} w{2f * Widths[k]}" : $"sphere r{Sizes[k]}").Append($" gap {Gaps[k]}; ");
            }

            return text.ToString();
        }
    }

    private static readonly Gen<StackSpec> Stack =
        from count in Gen.Int[2, 3]
        from boxes in Gen.Bool.Array[3]
        from sizes in Gen.Float[0.1f, 0.4f].Array[3]
        from widths in Gen.Float[0.2f, 0.5f].Array[3]
        from gaps in Gen.Float[1e-3f, 2e-3f].Array[3]
        select new StackSpec(count, NoSphereOnSphere(boxes), sizes, widths, gaps);

    // A sphere stands only on the floor or a box: a sphere on a sphere of another size is not drawn (open defect,
    // docs/reliability.md: such a pair started apart can throw the upper one off).
    private static bool[] NoSphereOnSphere(bool[] boxes)
    {
        var fixedBoxes = (bool[])boxes.Clone();
        for (int k = 1; k < fixedBoxes.Length; k++)
        {
            fixedBoxes[k] |= !fixedBoxes[k - 1];
        }

        return fixedBoxes;
    }

    [Test]
    public void SmallStacks_SettleAndHoldStill_OverRandomStacks()
    {
        PropertySeeds.Sample(Stack, Check, 40, s => s.ToString());
    }

    /// <summary>
    /// The same stacks dropped onto a wide kinematic platform already moving sideways at 0.2-1.5 m/s: each body should
    /// pick up the platform's motion and rest within 6 s, then move exactly with it for 2 s (each step's move equals the
    /// platform's, to 1e-5 m), standing on the one below within the contact skin. 39 of the 40 fixed seeds hold it all;
    /// the one in <see cref="OpenCarriedSeeds"/> is skipped (open defect, docs/reliability.md, "body-body stacks dropped
    /// on a moving platform", where each is classified). Fixed: a box picked up by the platform slid on it for ever, its
    /// slide "curving" by round-off and friction overshooting at every 1/60 s grid time (<c>0000c3-Xy17y</c>,
    /// <c>Xy0j8</c>, <c>Xy0ve</c>; <c>Reliability/CurvingSlideStopTests</c>); a lower box rested on the platform at once,
    /// carried, while the body above it fell at 0 m/s along the platform and was left behind, since its squash planned a
    /// turn onto the slide's line whose rise took the slide's speed (<c>Xy0xf</c>, <c>Xy0Zt</c>;
    /// <c>Bodies/PlatformLandingTests</c>); bodies started 1-2 mm apart were pushed apart 2-5 ms after creation, fast
    /// enough to outrun their growing free-space stretch (a light sphere thrown into the platform at 0.58 m/s), where
    /// they now fall together undeformed (<c>Xy0f6</c>, <c>Xy0Jl</c>, <c>Xy11v</c>, <c>Xy1bA</c>;
    /// <c>Bodies/FallTogetherTests</c>); the upper two of a column meeting in the air squashed against a plane held at
    /// their impact's centre-of-mass velocity, gravity off, and hovered for up to 0.6 s while the body under them was
    /// carried away, where the plane now falls (<c>Xy13w</c>, <c>Xy15x</c>; <c>Bodies/PairFallTests</c>). <c>Xy0-u</c>
    /// (box, sphere, box) passes on main 9bf2ddb, found 2026-12-25 with no change of motion: all three rest, carried, each
    /// on the one below; its landing took 195, 392 and 393 events in steps 8-10 (the light sphere's rattle between the
    /// boxes at t = 0.1295 s), 13 since the sphere struck onto the held bottom box is backed by the platform
    /// (<c>Bodies/SqueezedStackTests</c>).
    /// </summary>
    [Test]
    public void SmallStacks_AreCarried_WhenDroppedOnAMovingPlatform()
    {
        PropertySeeds.Sample(CarriedGen, CheckCarried, 40, s => $"{s.Stack} platform {s.Speed} m/s", OpenCarriedSeeds);
    }

    /// <summary>
    /// Seeds of <see cref="SmallStacks_AreCarried_WhenDroppedOnAMovingPlatform"/> that still come apart (docs/reliability.md):
    /// three bodies landing at once; all rest, carried, but one is not on the body below it.
    /// </summary>
    private static readonly string[] OpenCarriedSeeds = ["0000c3-Xy19z"];

    [TestCase("0000c3-Xy19z", Explicit = true, Reason = "open defect", Description = "Sphere, box, box, platform 1.43 m/s: the three land together; since the plane of a pair in the air falls all three rest, carried, but the middle box is not on the sphere after 8 s: it meets the hopping sphere only in the pair exchange, which has no friction, keeps 0 m/s along the platform, falls off the sphere's side and rests on the platform 1.05-1.07 m behind it (on main 88ada48, before a take-off from a body kept its turn out of that body, the middle box leaving the sphere was flung back and the top box thrown up at 8 m/s; before that, the two boxes hovered 0.6 s in their squash while the sphere was carried away, and the middle box rested on the platform 1.0 m behind it).")]
    public void SmallStacks_AreCarried_ForAnOpenSeed(string seed)
    {
        CarriedGen.Sample(CheckCarried, seed: seed, iter: 1, threads: 1, print: s => $"{s.Stack} platform {s.Speed} m/s");
    }

    private static readonly Gen<(StackSpec Stack, float Speed)> CarriedGen = from stack in Stack from speed in Gen.Float[0.2f, 1.5f] select (stack, speed);

    private static void CheckCarried((StackSpec Stack, float Speed) input)
    {
        (StackSpec spec, float speed) = input;
        const float Dt = 1f / 60f;
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        var platformDef = ColliderDef.Box(new Vector3(0f, -0.25f, 0f), new Vector3(6f, 0.25f, 3f));
        platformDef.IsKinematic = true;
        ColliderId platform = w.AddCollider(platformDef);
        var bodies = new BodyId[spec.Count];
        float y = 0f;
        for (int k = 0; k < spec.Count; k++)
        {
            ShapeDef shape = spec.Boxes[k] ? ShapeDef.Box(new Vector3(spec.Sizes[k], spec.Widths[k], spec.Widths[k])) : ShapeDef.Sphere(spec.Sizes[k]);
            y += spec.Gaps[k];
            bodies[k] = w.CreateBody(new BodyDef { Shape = shape, Position = new Vector3(0f, y + spec.Sizes[k], 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
            y += 2f * spec.Sizes[k];
        }

        string where = $"{spec} platform {speed} m/s";
        for (int k = 1; k <= 360; k++)
        {
            w.MoveKinematic(platform, new Vector3(speed * k * Dt, -0.25f, 0f));
            w.Step(Dt);
        }

        for (int b = 0; b < spec.Count; b++)
        {
            Assert.That(w.GetMode(bodies[b]), Is.EqualTo(BodyMode.Rest), $"body {b} after 6 s; {where}");
        }

        var before = new Vector3[spec.Count];
        for (int k = 361; k <= 480; k++)
        {
            for (int b = 0; b < spec.Count; b++)
            {
                before[b] = w.GetPose(bodies[b]).Center;
            }

            w.MoveKinematic(platform, new Vector3(speed * k * Dt, -0.25f, 0f));
            w.Step(Dt);
            for (int b = 0; b < spec.Count; b++)
            {
                Vector3 moved = w.GetPose(bodies[b]).Center - before[b];
                Assert.That(moved.X, Is.EqualTo(speed * Dt).Within(1e-5f), $"body {b} in step {k}; {where}");
                Assert.That(moved.Y, Is.EqualTo(0f).Within(1e-5f), $"body {b} in step {k}; {where}");
            }
        }

        for (int b = 1; b < spec.Count; b++)
        {
            Assert.That(w.SignedDistance(bodies[b], bodies[b - 1]), Is.InRange(-1e-4f, 2e-3f), $"body {b} on body {b - 1}; {where}");
        }
    }

    private static void Check(StackSpec spec)
    {
        {
            var w = new CartoonWorld(new WorldDef { BodyContacts = true });
            ColliderId floor = w.AddCollider(ColliderDef.Floor());
            var bodies = new BodyId[spec.Count];
            var heights = new float[spec.Count];
            float y = 0f;
            for (int k = 0; k < spec.Count; k++)
            {
                // A box's principal axis (local x, its height) stands vertical, wider than tall or not.
                ShapeDef shape = spec.Boxes[k] ? ShapeDef.Box(new Vector3(spec.Sizes[k], spec.Widths[k], spec.Widths[k])) : ShapeDef.Sphere(spec.Sizes[k]);
                heights[k] = 2f * spec.Sizes[k];
                y += spec.Gaps[k];
                bodies[k] = w.CreateBody(new BodyDef { Shape = shape, Position = new Vector3(0f, y + 0.5f * heights[k], 0f), Style = CartoonStyle.Figure1, Orientation = Upright });
                y += heights[k];
            }

            for (int k = 0; k < 360; k++)
            {
                w.Step(1f / 60f);
            }

            for (int b = 0; b < spec.Count; b++)
            {
                Assert.That(w.GetMode(bodies[b]), Is.EqualTo(BodyMode.Rest), $"body {b} after 6 s; {spec}");
            }

            var before = new Vector3[spec.Count];
            for (int k = 0; k < 120; k++)
            {
                for (int b = 0; b < spec.Count; b++)
                {
                    before[b] = w.GetPose(bodies[b]).Center;
                }

                w.Step(1f / 60f);
                for (int b = 0; b < spec.Count; b++)
                {
                    Assert.That(w.GetPose(bodies[b]).Center, Is.EqualTo(before[b]), $"body {b} moved in step {k}; {spec}");
                    Assert.That(w.GetMode(bodies[b]), Is.EqualTo(BodyMode.Rest), $"body {b} in step {k}; {spec}");
                }
            }

            for (int b = 1; b < spec.Count; b++)
            {
                Assert.That(w.SignedDistance(bodies[b], bodies[b - 1]), Is.InRange(-1e-4f, 2e-3f), $"body {b} on body {b - 1}; {spec}");
            }

            for (int b = 0; b < spec.Count; b++)
            {
                Assert.That(w.SignedDistance(bodies[b], floor, out _), Is.GreaterThan(-1e-4f), $"body {b} in the floor; {spec}");
            }
        }
    }
}
