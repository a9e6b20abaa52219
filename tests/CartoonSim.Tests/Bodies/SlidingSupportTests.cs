using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>
/// A body resting on a body that slides on a collider as a rigid body (undeformed, along a straight line): it lands and
/// rests on it, is carried by it, and meets the still colliders it is carried into.
/// </summary>
[TestFixture]
public sealed class SlidingSupportTests
{
    private const float Dt = 1f / 60f;

    private const float Speed = 0.8f;

    /// <summary>
    /// Planar: a frictionless rigid box (0.4 x 0.2 m, restitution 0) sliding on the floor at <see cref="Speed"/>, and a
    /// rigid box (0.2 x 0.2 m, friction 1) created 5 cm above it moving with it; with <paramref name="hangingWall"/>, a
    /// still wall hanging from above, its face at x = 1.4 m and its bottom at y = 0.25 m: the lower box (0.2 m tall)
    /// slides on under it, the box resting on it (at least 0.1 m of it above 0.3 m) is carried into its face.
    /// </summary>
    private static CartoonWorld BoxOnSlidingBox(bool hangingWall, out BodyId lower, out BodyId upper, out ColliderId wall) =>
        BoxOnSlidingBox(hangingWall ? 1.25f : null, 0.35f, out lower, out upper, out wall);

    /// <summary>
    /// The two boxes of <see cref="BoxOnSlidingBox(bool, out BodyId, out BodyId, out ColliderId)"/>, the upper one's centre
    /// at <paramref name="upperY"/>, and a hanging wall 2 m tall whose centre is at <paramref name="wallCentreY"/> (none if null).
    /// </summary>
    private static CartoonWorld BoxOnSlidingBox(float? wallCentreY, float upperY, out BodyId lower, out BodyId upper, out ColliderId wall)
    {
        var w = new CartoonWorld(new WorldDef { BodyContacts = true, Deformation = DeformationMode.Planar });
        w.AddCollider(ColliderDef.Floor());
        wall = wallCentreY is float y ? w.AddCollider(ColliderDef.Box(new Vector3(1.5f, y, 0f), new Vector3(0.1f, 1f, 1f))) : default;
        lower = w.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.2f, 0.1f, 0.1f)),
            Position = new Vector3(0f, 0.1f, 0f),
            Velocity = new Vector3(Speed, 0f, 0f),
            Style = CartoonStyle.Rigid.WithRestitution(0f).WithFriction(0f),
        });
        upper = w.CreateBody(new BodyDef
        {
            Shape = ShapeDef.Box(new Vector3(0.1f, 0.1f, 0.1f)),
            Position = new Vector3(0f, upperY, 0f),
            Velocity = new Vector3(Speed, 0f, 0f),
            Style = CartoonStyle.Rigid.WithFriction(1f),
        });
        return w;
    }

    [Test]
    public void DroppedBox_RestsCarriedOnTheBoxUnderIt_WhenThatBoxSlidesRigidOnTheFloor()
    {
        // The drop of 5 cm lands (pair restitution sqrt(0 x 0.5) = 0) by t = sqrt(2 x 0.05 / 9.81) = 0.101 s (sooner on
        // the corner its turn in flight lowers), within the first 7 steps. From step 10 the box rests on the sliding box and moves with it: 0.8 m/s, 0.8 x 230 / 60 =
        // 3.0667 m over steps 10-240, and no event. Before, the sliding box held nothing (a slide on a collider was taken
        // for a stretched, turning one): each landing was shared with it (it met the floor again at once) and the box
        // hopped 2.4-3.3 mm above it, in free flight, for as long as it slid.
        CartoonWorld w = BoxOnSlidingBox(false, out BodyId lower, out BodyId upper, out _);
        for (int k = 1; k <= 10; k++)
        {
            w.Step(Dt);
        }

        Vector3 upperAt10 = w.GetPose(upper).Center;
        Vector3 lowerAt10 = w.GetPose(lower).Center;
        float highest = upperAt10.Y;
        float lowest = upperAt10.Y;
        int events = 0;
        for (int k = 11; k <= 240; k++)
        {
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                events += e.Body == upper || e.OtherBody == upper ? 1 : 0;
            }

            Assert.That(w.GetMode(upper), Is.EqualTo(BodyMode.Rest), $"step {k}");
            Assert.That(w.GetMode(lower), Is.EqualTo(BodyMode.Slide), $"step {k}");
            Assert.That(w.SignedDistance(upper, lower), Is.InRange(0f, CartoonWorld.ContactTolerance), $"step {k}: on the box under it");
            highest = MathF.Max(highest, w.GetPose(upper).Center.Y);
            lowest = MathF.Min(lowest, w.GetPose(upper).Center.Y);
        }

        Vector3 carried = w.GetPose(upper).Center - upperAt10;
        Vector3 slid = w.GetPose(lower).Center - lowerAt10;
        Assert.That(events, Is.EqualTo(0), "events of the box on top after it rested");
        Assert.That(highest - lowest, Is.LessThan(1e-5f), "no hop");
        Assert.That(slid.X, Is.EqualTo(Speed * 230f * Dt).Within(1e-3f), "the sliding box");
        Assert.That(carried.X, Is.EqualTo(slid.X).Within(1e-3f), "carried along");
        Assert.That(w.GetMotion(upper).Velocity.X, Is.EqualTo(Speed).Within(1e-4f), "carried at the sliding box's speed");
    }

    [Test]
    public void CarriedBox_MeetsTheWall_WhenTheBoxUnderItSlidesOnUnderTheWall()
    {
        // Resting on the sliding box, the box on top is carried toward the wall's face at x = 1.4 m; whatever its turn,
        // its centre stays 0.1 m (its half side) or more from the face, so x <= 1.3 m. It must meet the face (wake there
        // and collide) rather than be carried through: a resting body's event search looks for still colliders while a
        // moving body carries it (CartoonWorld.Rest, onMovingBody). Checked with that rule removed (onMovingBody false):
        // the box stays at rest on the sliding box and is carried into the wall, 0.21 m deep at t = 1.883 s (x = 1.507).
        CartoonWorld w = BoxOnSlidingBox(true, out BodyId lower, out BodyId upper, out ColliderId wall);
        float deepest = 0f;
        float farthest = float.NegativeInfinity;
        bool met = false;
        for (int k = 1; k <= 108; k++)
        {
            w.Step(Dt);
            if (k == 90)
            {
                // t = 1.5 s: carried, still 7 cm short of the face.
                Assert.That(w.GetMode(upper), Is.EqualTo(BodyMode.Rest), "resting on the sliding box at step 90");
                Assert.That(w.GetPose(upper).Center.X, Is.EqualTo(w.GetPose(lower).Center.X).Within(1e-3f), "carried at step 90");
            }

            foreach (CartoonEvent e in w.Events)
            {
                if (e.Kind == CartoonEventKind.Impact && e.Body == upper && e.Collider == wall)
                {
                    met = true;
                    Assert.That(e.Normal.X, Is.EqualTo(-1f).Within(1e-4f), "the face's normal");
                }
            }

            deepest = MathF.Max(deepest, -w.SignedDistance(upper, wall, out _));
            farthest = MathF.Max(farthest, w.GetPose(upper).Center.X);
        }

        Assert.That(met, Is.True, "the carried box meets the wall");
        Assert.That(deepest, Is.LessThanOrEqualTo(1e-4f), "depth in the wall");
        Assert.That(farthest, Is.LessThanOrEqualTo(1.3f + 1e-4f), "its centre's farthest x");
        Assert.That(w.GetPose(lower).Center.X, Is.EqualTo(Speed * 108f * Dt).Within(1e-3f), "the sliding box went on under the wall");
    }

    /// <summary>
    /// Planar: as <see cref="BoxOnSlidingBox(bool, out BodyId, out BodyId, out ColliderId)"/>, but the box on top is created touching the sliding box (its bottom at
    /// y = 0.2 m, moving with it: no drop, so no turn in flight; it rests flat on it) and the hanging wall's bottom is at
    /// y = 0.27 m, so the box's bounce off the floor after its fall (apex 0.25 m for its top) passes under it.
    /// </summary>
    private static CartoonWorld FlatBoxOnSlidingBox(out BodyId lower, out BodyId upper, out ColliderId wall) =>
        BoxOnSlidingBox(1.27f, 0.3f, out lower, out upper, out wall);

    [Test]
    public void CarriedBox_StopsAgainstTheWall_WhenTheBoxUnderItDragsItThere()
    {
        // The scene of CarriedBox_MeetsTheWall_WhenTheBoxUnderItSlidesOnUnderTheWall, to t = 1.767 s (step 106), before
        // the sliding box's end passes under the corner the box on top rests on (it then falls off it). Bounced off the
        // face at r v, the box slides back on the box under it (0.8 m/s) and friction (mu g = 9.81 m/s^2) brings it back
        // into the face at the same r v: impacts at 0.8, 0.4, 0.2 ... m/s, each 2 r v / (mu g) after the one before,
        // until one under the slide speed (1 cm/s): 0.8 x 2^-k for k = 0..6 (0.0125 m/s), seven impacts, at most three
        // in a step (the last three, 2.5, 1.3 and 0.6 ms apart). The next, at 6.3 mm/s, puts it in the crease its
        // support drags it into: it stays against the face while the box under it slides on. Before, the face was no
        // crease (gravity does not press it): the impacts went on down to the 1 mm/s bounce floor, 174 events in step
        // 107, and the box then hung on the face in one collision, 0.33 m up, for 0.85 s.
        CartoonWorld w = BoxOnSlidingBox(true, out BodyId lower, out BodyId upper, out ColliderId wall);
        int impacts = 0;
        int mostInAStep = 0;
        float expected = 0.8f;
        for (int k = 1; k <= 106; k++)
        {
            w.Step(Dt);
            int inStep = 0;
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Kind == CartoonEventKind.Impact && e.Body == upper && e.Collider == wall)
                {
                    Assert.That(e.Speed, Is.EqualTo(expected).Within(2e-3f * expected), $"impact {impacts} at step {k}");
                    expected *= 0.5f;
                    impacts++;
                    inStep++;
                }
            }

            mostInAStep = Math.Max(mostInAStep, inStep);
        }

        Assert.That(impacts, Is.EqualTo(7), "impacts on the face");
        Assert.That(mostInAStep, Is.LessThanOrEqualTo(3), "impacts in one step");
        Assert.That(w.GetMode(upper), Is.EqualTo(BodyMode.Slide), "sliding on the box under it at step 106");
        Assert.That(w.SignedDistance(upper, wall, out _), Is.InRange(0f, CartoonWorld.ContactTolerance), "against the face at step 106");
        Assert.That(w.GetMotion(upper).Velocity.X, Is.EqualTo(0f).Within(1e-5f), "held still by the face at step 106");
        Assert.That(w.SignedDistance(upper, lower), Is.InRange(0f, CartoonWorld.ContactTolerance), "on the box under it at step 106");
    }

    [Test]
    public void CarriedBox_FallsOffAlongTheWall_WhenTheBoxUnderItHasSlidOnPast()
    {
        // Flat on the sliding box, the box on top meets the face at x = 1.4 m when 0.1 + 0.8 t = 1.4: t = 1.625 s. It
        // bounces at 0.8, 0.4 ... 0.0125 m/s (CarriedBox_StopsAgainstTheWall_WhenTheBoxUnderItDragsItThere) and is in
        // the crease by 1.625 + (2 / 9.81)(0.4 + 0.2 + ... + 0.00625) = 1.7868 s; from step 108 (t = 1.8 s) it stays
        // against the face, centre (1.3, 0.3), still, while the box under it slides on, until that box's end (x = 0.8 t -
        // 0.2) passes its side at x = 1.4 m: t = 2.0 s. It falls from there along the face, 0.2 m in sqrt(2 x 0.2 / 9.81)
        // = 0.2019 s, onto the floor at 1.981 m/s (t = 2.2019 s), bounces at r = 0.5 (0.99 m/s, 0.2019 s; 0.495 m/s)
        // and rests at y = 0.1 m (t = 2.505 s). Not in free flight, it is never more than 1 mm above what
        // it lies on: the box under it until t = 2.0 s, the floor after. Before, it hung on the face in one collision at
        // the 1 mm/s bounce floor, 0.2 m above the floor, after the box under it had gone.
        CartoonWorld w = FlatBoxOnSlidingBox(out BodyId lower, out BodyId upper, out ColliderId wall);
        double floorImpact = double.NaN;
        float floorSpeed = float.NaN;
        for (int k = 1; k <= 160; k++)
        {
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Kind == CartoonEventKind.Impact && e.Body == upper && e.Collider != wall && e.OtherBody != lower && double.IsNaN(floorImpact))
                {
                    floorImpact = e.Time;
                    floorSpeed = e.Speed;
                }
            }

            Vector3 c = w.GetPose(upper).Center;
            BodyMode mode = w.GetMode(upper);
            if (k >= 108 && k <= 119)
            {
                Assert.That(mode, Is.EqualTo(BodyMode.Slide), $"step {k}: on the box under it");
                Assert.That(c.X, Is.EqualTo(1.3f).Within(1e-4f), $"step {k}: against the face");
                Assert.That(c.Y, Is.EqualTo(0.3f).Within(1e-4f), $"step {k}: on the box under it");
            }

            if (k >= 121 && mode != BodyMode.FreeSpace)
            {
                Assert.That(c.Y - 0.1f, Is.LessThanOrEqualTo(1e-3f), $"step {k}: {mode} above the floor");
            }
        }

        Assert.That(floorImpact, Is.EqualTo(2.2019).Within(2e-3), "falls onto the floor when the box under it has gone");
        Assert.That(floorSpeed, Is.EqualTo(1.981f).Within(1e-2f), "falls from rest at the face");
        Assert.That(w.GetMode(upper), Is.EqualTo(BodyMode.Rest), "rests on the floor");
        Assert.That(w.GetPose(upper).Center.X, Is.EqualTo(1.3f).Within(1e-4f), "below where the face held it");
        Assert.That(w.GetPose(upper).Center.Y, Is.EqualTo(0.1f).Within(1e-4f), "on the floor");
    }
}
