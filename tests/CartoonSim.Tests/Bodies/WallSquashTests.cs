using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>A ball squashing against a wall when another ball hits it: the wall takes the push, and neither ball crosses it.</summary>
[TestFixture]
public sealed class WallSquashTests
{
    // The Breakout ball (r = 0.3 m, restitution 1) against its right wall (x = 6), in its planar zero-gravity world.
    private static readonly CartoonStyle BallStyle = new(restitution: 1f, maxStretch: 1.8f, minSquash: 0.45f, stretchRate: 0.1f, squashRate: 1f, restSpeed: 0f);

    private static CartoonWorld Field(out ColliderId wall)
    {
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, Deformation = DeformationMode.Planar, BodyContacts = true, EventCapacity = 1024 });
        wall = w.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(6f, 0f, 0f)));
        return w;
    }

    /// <summary>
    /// Regression (Breakout at t = 15.70 s, its two balls' states taken from the game): ball A squashes against the wall
    /// (it hits it at 8.3 m/s) when ball B, 15.7 m/s faster toward the wall, hits it from the far side. The exchange in
    /// the pair's centre-of-mass frame turned A's planned take-off into the wall (+7.2 m/s), and A queued B as a plane
    /// moving on at B's speed before the impact: being pushed out of it along the wall, A's centre ran up the wall at
    /// 60 to 120 m/s (6.8 → 12.5 m in four frames, then 6 m back), and once freed by a pair contact its free pose was
    /// drawn 16 cm through the wall. Now the wall backs A: A keeps its own bounce, B bounces off A as off the wall, and
    /// neither crosses it nor jumps along it.
    /// </summary>
    [Test]
    public void BallSquashingAgainstAWall_KeepsItsBounceAndStaysOut_WhenAnotherBallHitsIt()
    {
        CartoonWorld w = Field(out ColliderId wall);
        BodyId a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.3f), Position = new Vector3(5.5821624f, 7.1520047f, 0f), Velocity = new Vector3(8.334793f, -5.525505f, 0f), Style = BallStyle });
        BodyId b = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.3f), Position = new Vector3(4.755472f, 7.2104096f, 0f), Velocity = new Vector3(7.5397153f, -6.5690703f, 0f), Style = BallStyle });
        int bodyImpacts = 0;
        bool aLeftWall = false;
        Vector3? bounceB = null;
        Vector3 lastA = w.GetMotion(a).Center;
        for (int step = 0; step < 60; step++)
        {
            w.Step(1f / 60f);
            foreach (CartoonEvent e in w.Events)
            {
                bodyImpacts += e.Kind == CartoonEventKind.Impact && !e.OtherBody.IsNull ? 1 : 0;
                if (e.Kind == CartoonEventKind.Impact && e.Body == b && e.OtherBody == a && bounceB is null)
                {
                    // B bounces off A (backed by the wall) as off the wall: elastic, so it keeps its 10 m/s, toward -x.
                    bounceB = w.GetMotion(b).Velocity;
                }

                if (e.Kind == CartoonEventKind.TakeOff && e.Body == a && e.Collider == wall)
                {
                    aLeftWall = true;
                    // A leaves the wall with its own bounce, v_out = v_t - r v_n at r = 1: the wall took the push.
                    Vector3 v = w.GetMotion(a).Velocity;
                    Assert.That(v.X, Is.EqualTo(-8.334793f).Within(1e-3f), $"take-off {v}");
                    Assert.That(v.Y, Is.EqualTo(-5.525505f).Within(1e-3f), $"take-off {v}");
                }
            }

            foreach (BodyId body in new[] { a, b })
            {
                Assert.That(w.SignedDistance(body, wall, out _), Is.GreaterThanOrEqualTo(-1e-4f), $"{body} through the wall at step {step}");
            }

            // No jump (the pushes out of B's plane ran at 60 to 120 m/s: 1 to 2 m per step, then 6 m back).
            Vector3 nowA = w.GetMotion(a).Center;
            Assert.That(Vector3.Distance(nowA, lastA), Is.LessThan(0.5f), $"A jumped at step {step}");
            lastA = nowA;
        }

        Assert.That(bodyImpacts, Is.GreaterThanOrEqualTo(2), "the balls met");
        Assert.That(aLeftWall, Is.True);
        Assert.That(bounceB, Is.Not.Null);
        Vector3 vb = bounceB!.Value;
        Assert.That(vb.Length(), Is.EqualTo(10f).Within(2e-3f), $"B {vb}");
        Assert.That(vb.X, Is.LessThan(0f), $"B {vb}");
    }

    /// <summary>
    /// Regression (<c>WallSquashProperties</c> seed 0000c3-Xy0d5): ball B (0.3 m, 13 m/s) catches ball A (0.45 m, rigid,
    /// 2 m/s) 4 cm before the wall (x = 1). Each squashes against the plane through their contact point moving with the
    /// pair's centre of mass, toward the wall; with the wall the world's only collider, a colliding body's search for a
    /// second surface was skipped (the wall was taken for its primary), so the plane carried A 3.2 cm through the wall
    /// (step 29) and it never touched it. Now a body squashing against a body searches every collider: A queues the
    /// wall when it reaches it and is held out of it, the pair (now overlapping) is resolved with the wall backing A,
    /// A then hits the wall, and neither ball crosses it.
    /// </summary>
    [Test]
    public void BallSquashingAgainstABall_IsHeldByTheWall_WhenTheirPlaneCarriesItThere()
    {
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, Deformation = DeformationMode.Planar, BodyContacts = true, EventCapacity = 1024 });
        ColliderId wall = w.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(1f, 0f, 0f)));
        BodyId a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.45f), Position = new Vector3(-0.45f, 0f, 0f), Velocity = new Vector3(1.9824558f, 0.26432745f, 0f), Style = CartoonStyle.Rigid, Density = 2.0196078f });
        BodyId b = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.3f), Position = new Vector3(-6.6772835f, -0.12875801f, 0f), Velocity = new Vector3(12.989612f, 0.51958452f, 0f), Style = CartoonStyle.Stiff, Density = 4f });
        bool met = false, aQueuedWall = false, aHitWall = false;
        for (int step = 0; step < 90; step++)
        {
            w.Step(1f / 60f);
            foreach (CartoonEvent e in w.Events)
            {
                met |= e.Kind == CartoonEventKind.Impact && e.Body == a && e.OtherBody == b;
                aQueuedWall |= e.Kind == CartoonEventKind.ContactQueued && e.Body == a && e.Collider == wall;
                aHitWall |= e.Kind == CartoonEventKind.Impact && e.Body == a && e.Collider == wall && aQueuedWall;
            }

            foreach (BodyId body in new[] { a, b })
            {
                Assert.That(w.SignedDistance(body, wall, out _), Is.GreaterThanOrEqualTo(-1e-4f), $"{(body == a ? "A" : "B")} through the wall at step {step}");
            }
        }

        Assert.That(met, Is.True, "B hit A");
        Assert.That(aQueuedWall, Is.True, "A, squashing against B, reached the wall");
        Assert.That(aHitWall, Is.True, "A, freed from B with the wall backing it, then hit the wall");
    }

    /// <summary>
    /// Regression (<c>WallSquashProperties</c> seed 0000c3-Xy3pH1, in space): ball A (0.17 m, restitution 0.08, stretching
    /// up to 3) bounces off the wall (x = 1) at 9.5 m/s and is caught by clay ball B (0.26 m, restitution 0); the pair
    /// squashes back into the wall, A is held by it, and at t = 0.48 s the two are a stuck pair touching off axis. The
    /// resolution pushed A off B with a part toward the wall, and A's free pose, stretched along its new velocity,
    /// reached 1.9 cm through the wall. Now a body freed or pushed by a pair contact is held out of a collider beside it
    /// (not a support under it), and neither ball crosses the wall.
    /// </summary>
    [Test]
    public void BallPushedOffABall_StaysOutOfTheWall_WhenTheyAreAStuckPairBesideIt()
    {
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, BodyContacts = true, EventCapacity = 1024 });
        ColliderId wall = w.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(1f, 0f, 0f)));
        var styleA = new CartoonStyle(0.07966f, 3f, 1f, 1f, 20f, 0f).WithFriction(0f);
        var styleB = new CartoonStyle(0f, 2f, 0.90625f, 0.8299012f, 6f, 0f).WithFriction(0f);
        BodyId a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.17174935f), Position = new Vector3(-0.17174935f, 0f, 0f), Velocity = new Vector3(9.526316f, 0f, 0f), Style = styleA, Density = 1.0326087f });
        BodyId b = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.25675675f), Position = new Vector3(-1.7864f, 0f, 0f), Velocity = new Vector3(5.105822f, 0f, 0f), Style = styleB, Density = 1.0833334f });
        int pairImpacts = 0, wallImpactsA = 0;
        for (int step = 0; step < 90; step++)
        {
            w.Step(1f / 60f);
            foreach (CartoonEvent e in w.Events)
            {
                pairImpacts += e.Kind == CartoonEventKind.Impact && e.Body == a && e.OtherBody == b ? 1 : 0;
                wallImpactsA += e.Kind == CartoonEventKind.Impact && e.Body == a && e.Collider == wall ? 1 : 0;
            }

            foreach (BodyId body in new[] { a, b })
            {
                Assert.That(w.SignedDistance(body, wall, out _), Is.GreaterThanOrEqualTo(-1e-4f), $"{(body == a ? "A" : "B")} through the wall at step {step}");
            }
        }

        Assert.That(pairImpacts, Is.GreaterThanOrEqualTo(2), "B caught A, and they met again as a stuck pair");
        Assert.That(wallImpactsA, Is.GreaterThanOrEqualTo(2), "A hit the wall, and again pressed by B");
    }

    /// <summary>
    /// A stuck pair in a corner: ball A leaving the floor at 1 m/s, ball B against the wall above and beside it,
    /// overlapping by 6.5 cm along a normal 27 degrees below level (as a crowd left them). Both are backed (A by the floor
    /// under the push, B by the wall), so each took its share of the push apart along their normal, and A's share carried
    /// it 2.2 cm into the floor, where it flew on, rising out of it (the crowd's bodies flew on inside the floor in the
    /// same way). Now a body pushed apart moves toward a collider no further than the middle of the contact skin.
    /// </summary>
    [Test]
    public void BallPushedOffABall_StaysOutOfTheFloor_WhenBothAreBackedInACorner()
    {
        var w = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), BodyContacts = true, EventCapacity = 1024 });
        ColliderId floor = w.AddCollider(ColliderDef.Floor());
        ColliderId wall = w.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, Vector3.Zero));
        BodyId a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.2f), Position = new Vector3(0.5f, 0.2f, 0f), Velocity = new Vector3(0f, 1f, 0f), Style = CartoonStyle.LightAndRigid });
        BodyId b = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.2f), Position = new Vector3(0.2f, 0.35f, 0f), Style = CartoonStyle.LightAndRigid });
        Assert.That(w.SignedDistance(a, b), Is.LessThan(-0.06f), "placed overlapping");
        int pairImpacts = 0;
        for (int step = 0; step < 30; step++)
        {
            // Short steps: the state is seen soon after the push apart, before anything else moves the bodies.
            w.Step(1e-3f);
            foreach (CartoonEvent e in w.Events)
            {
                pairImpacts += e.Kind == CartoonEventKind.Impact && e.Body == a && e.OtherBody == b ? 1 : 0;
            }

            foreach (BodyId body in new[] { a, b })
            {
                Assert.That(w.SignedDistance(body, floor, out _), Is.GreaterThanOrEqualTo(-1e-4f), $"{(body == a ? "A" : "B")} in the floor at step {step}");
                Assert.That(w.SignedDistance(body, wall, out _), Is.GreaterThanOrEqualTo(-1e-4f), $"{(body == a ? "A" : "B")} in the wall at step {step}");
            }

            Assert.That(w.SignedDistance(a, b), Is.GreaterThan(-1e-4f), $"still overlapping at step {step}");
        }

        Assert.That(pairImpacts, Is.GreaterThanOrEqualTo(1), "resolved as a stuck pair");
    }

    /// <summary>
    /// A game that re-velocities a ball touching a wall (Breakout keeps its balls at the level's speed) stretches it along
    /// the new velocity at once: 1.4 along (-0.88, -0.47) reaches 0.3843 m along x from the centre of a 0.3 m ball at rest
    /// 0.3 m from the wall, 8.4 cm through it. It was pushed out only at the start of the next step, so the pose drawn
    /// in between crossed the wall. Now it is pushed out at once.
    /// </summary>
    [Test]
    public void SetVelocity_LeavesThePoseOutOfAWall_WhenTheNewStretchReachesIntoIt()
    {
        CartoonWorld w = Field(out ColliderId wall);
        BodyId ball = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.3f), Position = new Vector3(5.7f, 2f, 0f), Style = BallStyle });
        w.Step(1f / 60f);
        Assert.That(w.SignedDistance(ball, wall, out _), Is.EqualTo(0f).Within(1e-4f), "touching the wall, at rest");

        w.SetVelocity(ball, new Vector3(-8.831846f, -4.6902556f, 0f));

        Assert.That(w.GetDeformation(ball).Stretch, Is.EqualTo(1.4f).Within(1e-5f), "stretched at once: (k 1.8 + 1) / (k + 1), k = 0.1 x 10");
        Assert.That(w.SignedDistance(ball, wall, out _), Is.GreaterThanOrEqualTo(0f));
        // Pushed out along the wall's normal only, to the middle of the contact skin: 0.3 m x (1.28104 - 1) = 8.43 cm.
        BodyMotion m = w.GetMotion(ball);
        Assert.That(m.Center.Y, Is.EqualTo(2f).Within(1e-6f));
        Assert.That(m.Center.X, Is.EqualTo(5.7f - 0.08431f).Within(1e-4f));
    }

    /// <summary>
    /// Regression (the wall rule merged onto stacking: <c>StackProperties</c> seeds 0000c3-Xy0d5, 0000c3-Xy1jE and
    /// 0000c3-Xy0j8): a floor is no wall. Each stack (bodies 1-2 mm apart, sizes as the property draws them: a box's
    /// half-height, its half-width, or a sphere's radius) drops onto the floor and its bottom body is hit from above while
    /// it still squashes there. With the floor counted as a backing wall, (1) the bottom sphere kept its bounce and the
    /// box bounced off the still floor's frame while the squash under it went on rising: it hit again faster (0.82, then
    /// 1.36 m/s) and never settled; (2) a stuck pair kept the bottom box in its collision with the sphere above it (the
    /// floor backing it), and that collision carried it 0.14 m into the floor, throwing the stack apart; (3) a stuck pair
    /// freed the bottom box and lifted it off the floor into the sphere, which hit it again every 15 ms at 0.47 m/s for
    /// 6 s. A push onto a support is the stacking rules' case: the wall rule leaves it alone, and each stack rests.
    /// </summary>
    [TestCase(new[] { false, true }, new[] { 0.34146342f, 0.25818342f / 2f }, new[] { 0f, 0.4375f / 2f }, new[] { 0.001469828f, 0.0012638131f }, TestName = "Stack_Rests_WhenItsBottomSphereIsHitWhileSquashingOnTheFloor")]
    [TestCase(new[] { true, false, true }, new[] { 0.2580645f / 2f, 0.16666667f, 0.31253254f / 2f }, new[] { 0.9175328f / 2f, 0f, 0.94736844f / 2f }, new[] { 0.0013099804f, 0.0018912749f, 0.0014362202f }, TestName = "Stack_Rests_WhenItsBottomBoxIsAStuckPairWithTheSphereAbove")]
    [TestCase(new[] { true, false, true }, new[] { 0.5714286f / 2f, 0.1875f, 0.4615205f / 2f }, new[] { 0.8079812f / 2f, 0f, 0.4901494f / 2f }, new[] { 0.0016572424f, 0.0016797758f, 0.00161133f }, TestName = "Stack_Rests_WhenItsBottomBoxIsFreedFromTheFloorByAStuckPair")]
    public void Stack_Rests_WhenItsBottomBodyIsHitWhileSquashingOnTheFloor(bool[] boxes, float[] sizes, float[] widths, float[] gaps)
    {
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        w.AddCollider(ColliderDef.Floor());
        // A box's principal axis (local x, its height) stands vertical.
        Quaternion upright = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);
        var bodies = new BodyId[boxes.Length];
        float y = 0f;
        for (int k = 0; k < boxes.Length; k++)
        {
            ShapeDef shape = boxes[k] ? ShapeDef.Box(new Vector3(sizes[k], widths[k], widths[k])) : ShapeDef.Sphere(sizes[k]);
            y += gaps[k];
            bodies[k] = w.CreateBody(new BodyDef { Shape = shape, Position = new Vector3(0f, y + sizes[k], 0f), Style = CartoonStyle.Figure1, Orientation = upright });
            y += 2f * sizes[k];
        }

        for (int k = 0; k < 360; k++)
        {
            w.Step(1f / 60f);
        }

        for (int k = 0; k < bodies.Length; k++)
        {
            Assert.That(w.GetMode(bodies[k]), Is.EqualTo(BodyMode.Rest), $"body {k} after 6 s");
            Assert.That(w.GetPose(bodies[k]).Center.X, Is.EqualTo(0f).Within(1e-3f), $"body {k} stays on the stack's axis");
        }

        for (int k = 1; k < bodies.Length; k++)
        {
            Assert.That(w.SignedDistance(bodies[k], bodies[k - 1]), Is.InRange(-1e-4f, 2e-3f), $"body {k} stands on body {k - 1}");
        }
    }
}
