using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

/// <summary>Pairs of bodies whose time-of-impact search makes no progress: resolved as contacts, never left to stop each other.</summary>
[TestFixture]
public sealed class PairContactTests
{
    private static CartoonWorld Box24(int seed)
    {
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, BodyCapacity = 32, EventCapacity = 4096, BodyContacts = true });
        for (int axis = 0; axis < 3; axis++)
        {
            Vector3 n = Vector3.Zero;
            n[axis] = 1f;
            w.AddCollider(ColliderDef.HalfSpace(n, -4f * n));
            w.AddCollider(ColliderDef.HalfSpace(-n, 4f * n));
        }

        var random = new Random(seed);
        for (int k = 0; k < 24; k++)
        {
            var p = new Vector3(-3f + 2f * (k % 4), -3f + 2f * (k / 4 % 3), -2f + 4f * (k / 12));
            var v = new Vector3(random.NextSingle() - 0.5f, random.NextSingle() - 0.5f, random.NextSingle() - 0.5f) * 8f;
            w.CreateBody(new BodyDef { Shape = k % 3 == 0 ? ShapeDef.Box(new Vector3(0.3f, 0.25f, 0.2f)) : ShapeDef.Sphere(0.35f), Position = p, Velocity = v, Style = k % 2 == 0 ? CartoonStyle.Figure1 : CartoonStyle.LightAndRigid });
        }

        return w;
    }

    /// <summary>
    /// Regression: from step ~125 two bodies side by side (touching, neither closing nor leaving) or squashing into each
    /// other against other things stopped each other every step, so their lag grew by a step per step and a step cost
    /// seconds. A pair that makes no progress is now resolved as a contact: nobody lags more than a few steps.
    /// </summary>
    [Test]
    public void Bodies_NeverLagFar_InAZeroGravityBoxOf24()
    {
        CartoonWorld w = Box24(1);
        var bodies = new List<BodyId>();
        foreach (BodyId id in w.Bodies) bodies.Add(id);
        int bodyImpacts = 0;
        for (int step = 0; step < 600; step++)
        {
            w.Step(1f / 60f);
            foreach (CartoonEvent e in w.Events)
            {
                bodyImpacts += e.Kind == CartoonEventKind.Impact && !e.OtherBody.IsNull ? 1 : 0;
            }

            foreach (BodyId id in bodies)
            {
                Assert.That((w.Time - w.BodyClock(id)) * 60.0, Is.LessThanOrEqualTo(3.0), $"{id} at step {step}");
            }
        }

        // The scene must keep its bodies meeting. How often is a property of one chaotic run: seeds 1, 2, 3 gave 123, 127,
        // 43 body impacts in 600 steps before the take-off lift ended one reach from the plane, 51, 107, 44 after (the
        // same motion up to rounding, re-based at other instants); the lag above is what this test is about.
        Assert.That(bodyImpacts, Is.GreaterThan(40));
    }

    [Test]
    public void OverlappingBodies_ArePushedApart_WithEqualAndOppositeImpulses()
    {
        // Two balls (r = 0.5 m, masses 1 and 3 by density) created 5 cm into each other along x, at rest, no gravity.
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, BodyContacts = true });
        BodyId a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.5f), Position = new Vector3(-0.475f, 0f, 0f), Style = CartoonStyle.Figure1, Density = 1f });
        BodyId b = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.5f), Position = new Vector3(0.475f, 0f, 0f), Style = CartoonStyle.Figure1, Density = 3f });
        w.Step(1f / 60f);
        Assert.That(w.SignedDistance(a, b), Is.GreaterThan(0f));
        // The pair opens at the push floor (0.05 m/s) with equal and opposite impulses: the light ball takes 3/4 of it.
        Assert.That(w.GetMotion(b).Velocity.X - w.GetMotion(a).Velocity.X, Is.EqualTo(0.05f).Within(2e-3f));
        Assert.That(w.GetMotion(a).Velocity.X, Is.LessThan(0f));
        Vector3 p = w.GetMass(a) * w.GetMotion(a).Velocity + w.GetMass(b) * w.GetMotion(b).Velocity;
        Assert.That(p.Length(), Is.LessThan(1e-5f * w.GetMass(b)));
        Assert.That(-w.GetMotion(a).Velocity.X / w.GetMotion(b).Velocity.X, Is.EqualTo(3f).Within(1e-3f));
        Assert.That(w.IsLagging(a) || w.IsLagging(b), Is.False);
    }
    /// <summary>
    /// Regression (the billiards break): a pair contact between a ball resting on the floor and a neighbour a little
    /// higher (by its squash) pushed the resting ball at about 3.9 m/s along a normal tilted 5.7 degrees into the floor
    /// (too shallow for the floor to back it), so at 0.39 m/s into the floor, and the floor bounced it back up at
    /// 0.39 m/s: a break set rack balls hopping and spent their momentum on it. The floor now takes the part of the push
    /// into it: the ball moves along the floor and never rises.
    /// </summary>
    [Test]
    public void PairContact_PushesABallAlongTheFloor_WhenItsNormalTiltsIntoTheFloor()
    {
        const float r = 0.06f;
        var style = new CartoonStyle(0.95f, 1.3f, 0.6f, 0.05f, 2f, 0.05f).WithRolling(true);
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        w.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        // B 2 mm into A, its centre along a line tilted by asin(0.095) above A's, moving at 4 m/s along +x into A.
        float d = 2f * r - 0.002f;
        const float sin = 0.095f;
        float cos = MathF.Sqrt(1f - sin * sin);
        BodyId a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(0f, r, 0f), Style = style });
        BodyId b = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(-d * cos, r + d * sin, 0f), Velocity = new Vector3(4f, 0f, 0f), Style = style });
        float rising = float.NegativeInfinity, farthest = 0f;
        for (int step = 0; step < 20; step++)
        {
            w.Step(1f / 60f);
            rising = MathF.Max(rising, w.GetMotion(a).Velocity.Y);
            farthest = MathF.Max(farthest, w.GetPose(a).Center.X);
        }

        Assert.That(rising, Is.LessThanOrEqualTo(1e-3f), "the ball pushed into the floor does not bounce off it (m/s up)");
        Assert.That(farthest, Is.GreaterThan(0.5f), "the push moves it along the floor (about 4 m/s for a third of a second)");
    }

    /// <summary>
    /// Regression (the 200-body crowd, body 26 at step 31 once a steep path's apex turn changed its motion: squashing
    /// on the floor, rising, it was pushed 0.17 mm into the floor by a ball beside it and the step ended there). A rigid
    /// ball (r = 0.1 m) touching the floor, rising at 1 m/s, and a second one created 1 cm into it, its centre on a line
    /// tilted asin(0.05) = 2.9 degrees above the first's, closing at 2 m/s along x. The pair contact pushes the two
    /// apart by half the overlap each along their normal, 2.9 degrees below level for the lower ball: 5 mm along it, of
    /// it 0.25 mm down. That push grazes the floor (under the 17 degrees at which a push into a collider is held back)
    /// and was left whole, and nothing pushes a body out of its support after a pair contact: the ball flew on from
    /// 0.25 mm inside the floor. A support now takes the part of a grazing push that would leave a body deeper in it than
    /// 1e-4 m: the ball is pushed along the floor from where it was, its lowest point at the floor (the free pose right after the contact, exact for a rigid
    /// ball: centre height less the radius).
    /// </summary>
    [Test]
    public void PairContact_KeepsABallOutOfTheFloor_WhenAGrazingPushPressesItIn()
    {
        const float r = 0.1f;
        const float sin = 0.05f;
        var w = new CartoonWorld(new WorldDef { BodyContacts = true, EventCapacity = 4096 });
        w.AddCollider(ColliderDef.Floor());
        BodyId a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(0f, r, 0f), Velocity = new Vector3(0f, 1f, 0f), Style = CartoonStyle.Rigid });
        float d = 2f * r - 0.01f;
        float cos = MathF.Sqrt(1f - sin * sin);
        BodyId b = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(-d * cos, r + d * sin, 0f), Velocity = new Vector3(2f, 0f, 0f), Style = CartoonStyle.Rigid });
        w.Step(1f / 60f);
        double contact = double.NaN;
        int floorEvents = 0;
        foreach (CartoonEvent e in w.Events)
        {
            if (e.Kind == CartoonEventKind.Impact && e.Body == a && e.OtherBody == b && double.IsNaN(contact))
            {
                contact = e.Time;
            }

            floorEvents += e.Body == a && !e.Collider.IsNull ? 1 : 0;
        }

        Assert.That(contact, Is.EqualTo(0.0), "the pair contact of the overlap, at the start of the step (s)");
        Assert.That(w.GetPose(a, 1e-6).Center.Y - r, Is.GreaterThan(-1e-4f), "the pushed ball's lowest point below the floor 1 us after the contact (m)");
        // Pushed in, the ball met the floor from inside at once and slid along it: its rise was lost.
        Assert.That(floorEvents, Is.Zero, "the ball's events with the floor in the step");
        Assert.That(w.GetMode(a), Is.EqualTo(BodyMode.FreeSpace));
        // It flies on from the floor at the contact's velocity, 0.894 m/s up (1 m/s less its share of the hit along the
        // normal, which points 2.9 degrees down): 0.894 / 60 - 9.81 / (2 * 3600) = 13.5 mm up at the step end.
        Assert.That(w.GetPose(a).Center.Y - r, Is.EqualTo(0.01354f).Within(2e-4f), "the ball's rise over the step (m)");
    }

    /// <summary>
    /// Regression (the 300-body ball pit, body 16 at step 76: a box at rest on the floor, freed by one body and pushed
    /// apart from another about ten times at one instant along normals a little below level, ended the step lagging
    /// there 0.9 mm in the floor). A stretchy ball (r = 0.15 m) at rest on the floor, and two balls created 1 cm into
    /// it from above its level (centre lines tilted asin(0.05) = 2.9 degrees up, the second also turned 31 degrees
    /// round), moving at 8 m/s along x; each body's budget is 4 events a step, so the resting ball, resolved against
    /// both at the first instant, ends the step there. Each push apart grazes the floor (2.9 degrees below level), and
    /// the support's limit on it was measured only at the pose the ball flies on, stretched along its new 3.9 m/s
    /// and so higher off the floor, though the ball still held its resting pose until it was next
    /// moved, and it ended the step in that pose, 2.2 mm in the floor. A free body held at its own clock now takes its
    /// free path's pose there: the ball stays within the 1e-4 m bound.
    /// </summary>
    [Test]
    public void PairContact_KeepsAFreedBallOutOfTheFloor_WhenItEndsTheStepAtTheGrazingPushes()
    {
        CartoonWorld w = GrazedRestingBall.Build(4, out ColliderId floor, out BodyId rest);
        w.Step(1f / 60f);

        Assert.That(w.GetMode(rest), Is.EqualTo(BodyMode.FreeSpace), "freed by the pushes");
        Assert.That(w.BodyClock(rest), Is.LessThan(w.Time), "the freed ball ends the step at the instant of the pushes (lagging)");
        Assert.That(w.SignedDistance(rest, floor, out _), Is.GreaterThanOrEqualTo(-1e-4f), "the freed ball's depth in the floor at the step end (m)");
    }

    /// <summary>
    /// Regression (the 200-body crowd's body 60 at step 62): a ball (r = 0.2 m) sliding along the floor at 2 m/s, and a
    /// second ball placed on top of it, touching (centres 0.4 m apart, straight up), moving with it: the pair touches
    /// without closing, a stuck pair. Its contact freed the sliding ball, which met the floor at once at no speed, slid
    /// again, and the pair was resolved again at the same instant until the ball's event budget ran out. Now a pair that
    /// is not closing leaves the sliding ball sliding (the floor takes the push) and the upper ball alone leaves: a few
    /// events in the step, never the budget, and neither ball enters the other or the floor.
    /// </summary>
    [Test]
    public void PairContact_LeavesASlidingBodySliding_WhenABodyAbovePressesOnItWithoutClosing()
    {
        const float r = 0.2f;
        var w = new CartoonWorld(new WorldDef { BodyContacts = true, EventCapacity = 4096 });
        ColliderId floor = w.AddCollider(ColliderDef.Floor());
        BodyId low = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(0f, r, 0f), Velocity = new Vector3(2f, 0f, 0f), Style = CartoonStyle.Figure1 });
        // (Stretched along its velocity it first drops onto the floor, then slides.)
        for (int step = 0; step < 30 && w.GetMode(low) != BodyMode.Slide; step++)
        {
            w.Step(1f / 60f);
        }

        Assert.That(w.GetMode(low), Is.EqualTo(BodyMode.Slide), "the lower ball slides on the floor before the other is placed");
        BodyMotion m = w.GetMotion(low);
        BodyId high = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = w.GetPose(low).Center + new Vector3(0f, 2f * r, 0f), Velocity = m.Velocity, Style = CartoonStyle.Figure1 });
        // Both stretched along their motion, they are a gap apart: the upper one is lowered onto the lower one's pose.
        w.SetPosition(high, w.GetPose(high).Center - new Vector3(0f, w.SignedDistance(low, high), 0f));
        for (int step = 0; step < 30; step++)
        {
            w.Step(1f / 60f);
            // The sliding ball's events at each instant of the step (a loop at one instant spends its whole budget, 64).
            var atInstant = new Dictionary<double, int>();
            int freed = 0;
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Body == low)
                {
                    atInstant[e.Time] = atInstant.GetValueOrDefault(e.Time) + 1;
                    freed += e.Kind == CartoonEventKind.SlideEnded ? 1 : 0;
                }
            }

            if (step == 0)
            {
                // Freed, it ended its slide and started another at each of the pair's contacts, seven times in this step.
                Assert.That(freed, Is.Zero, "the sliding ball's slide ends in the first step (freed by a pair that does not close)");
                Assert.That(w.GetMode(low), Is.EqualTo(BodyMode.Slide));
            }

            foreach (KeyValuePair<double, int> k in atInstant)
            {
                // (A hit at a closing speed still frees it: its slide ends, it squashes, takes off, meets the floor and
                // slides again, seven events at that instant.)
                Assert.That(k.Value, Is.LessThanOrEqualTo(8), $"the sliding ball's events at t = {k.Key} (step {step})");
            }

            Assert.That(w.SignedDistance(low, high), Is.GreaterThan(-1e-4f), $"the balls overlap at step {step}");
            Assert.That(w.SignedDistance(low, floor, out _), Is.GreaterThan(-1e-4f), $"the sliding ball in the floor at step {step}");
            Assert.That(w.SignedDistance(high, floor, out _), Is.GreaterThan(-1e-4f), $"the upper ball in the floor at step {step}");
        }
    }

    /// <summary>
    /// A cube (half extents 0.15 m) resting on the floor, and a ball (r = 0.12 m) landing at 3 m/s beside it, 1 cm from
    /// its face: squashing (s_mid about 0.75), the ball bulges sideways by about 1.9 cm into the cube's face, whose
    /// normal is horizontal while the ball moves straight down: the pair touches at no closing speed. The impact
    /// exchanges nothing and leaves the cube at rest (loosened first, it woke), and the pair contact that follows at
    /// the same instant (the pair touching without closing or leaving) holds it at rest too (freed, it woke and slid):
    /// the ball alone leaves, and neither enters the other or the floor.
    /// </summary>
    [Test]
    public void BodyImpact_LeavesARestingBodyAtRest_WhenTheOtherTouchesItWithoutClosing()
    {
        const float r = 0.12f;
        var w = new CartoonWorld(new WorldDef { BodyContacts = true, EventCapacity = 4096 });
        ColliderId floor = w.AddCollider(ColliderDef.Floor());
        BodyId cube = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.15f)), Position = new Vector3(0f, 0.15f, 0f), Style = CartoonStyle.LightAndRigid });
        w.Step(1f / 60f);
        Assert.That(w.GetMode(cube), Is.EqualTo(BodyMode.Rest), "the cube rests on the floor before the ball lands");
        BodyId ball = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(0.15f + r + 0.01f, 0.3f, 0f), Velocity = new Vector3(0f, -3f, 0f), Style = CartoonStyle.Figure1 });
        int touches = 0;
        for (int step = 0; step < 120; step++)
        {
            w.Step(1f / 600f);
            foreach (CartoonEvent e in w.Events)
            {
                touches += e.Body == ball && e.OtherBody == cube ? 1 : 0;
                Assert.That(e.Body == cube && e.Kind == CartoonEventKind.WokeUp, Is.False, $"the cube woke at step {step}");
            }

            Assert.That(w.GetMode(cube), Is.EqualTo(BodyMode.Rest), $"step {step}");
            Assert.That(w.SignedDistance(ball, cube), Is.GreaterThan(-1e-4f), $"the ball in the cube at step {step}");
            Assert.That(w.SignedDistance(ball, floor, out _), Is.GreaterThan(-1e-4f), $"the ball in the floor at step {step}");
        }

        // The ball's squash did reach the cube (else nothing here was tested).
        Assert.That(touches, Is.GreaterThan(0));
    }
}
