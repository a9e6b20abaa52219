using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using NUnit.Framework;

namespace CartoonSim.Tests.Bodies;

[TestFixture]
public sealed class BodyContactTests
{
    private const float Dt = 1f / 60f;

    private static CartoonWorld ZeroG(int workers = 1, int capacity = 64) =>
        new(new WorldDef { Gravity = Vector3.Zero, WorkerCount = workers, BodyCapacity = capacity, EventCapacity = 1024, BodyContacts = true });

    private static BodyId Ball(CartoonWorld w, Vector3 p, Vector3 v, float r = 1f, float radius = 0.5f, float density = 1f) =>
        w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(radius), Position = p, Velocity = v, Style = CartoonStyle.Figure1.WithRestitution(r), Density = density });

    [Test]
    public void HeadOn_SwapsVelocities_WhenMassesAreEqualAndRestitutionIsOne()
    {
        var w = ZeroG();
        BodyId a = Ball(w, new Vector3(-3f, 0f, 0f), new Vector3(2f, 0f, 0f));
        BodyId b = Ball(w, new Vector3(3f, 0f, 0f), new Vector3(-2f, 0f, 0f));
        var impacts = new List<CartoonEvent>();
        for (int k = 0; k < 240; k++)
        {
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                if (e.Kind == CartoonEventKind.Impact)
                {
                    impacts.Add(e);
                }
            }

            Assert.That(w.SignedDistance(a, b), Is.GreaterThan(-1e-4f), $"step {k}");
        }

        Assert.That(impacts, Has.Count.EqualTo(2));
        Assert.That(impacts[0].Body, Is.EqualTo(a));
        Assert.That(impacts[0].OtherBody, Is.EqualTo(b));
        Assert.That(impacts[1].Body, Is.EqualTo(b));
        Assert.That(impacts[1].OtherBody, Is.EqualTo(a));
        Assert.That(impacts[0].Speed, Is.EqualTo(4f).Within(1e-4f));
        // Each ball flies stretched along x by s = (k s_max + 1) / (k + 1), k = 0.1 * 2 m/s: s = 1.4 / 1.2. The surfaces
        // (0.5 s from each centre) meet at x = 0 once the 6 m between the centres has closed to s, at 4 m/s.
        double stretch = 1.4 / 1.2;
        Assert.That(impacts[0].Time, Is.EqualTo((6.0 - stretch) / 4.0).Within(1e-5));
        Assert.That(impacts[0].Point.X, Is.EqualTo(0f).Within(1e-4f));
        Assert.That(w.GetMode(a), Is.EqualTo(BodyMode.FreeSpace));
        Assert.That(w.GetMotion(a).Velocity.X, Is.EqualTo(-2f).Within(1e-5f));
        Assert.That(w.GetMotion(b).Velocity.X, Is.EqualTo(2f).Within(1e-5f));
    }

    [Test]
    public void HeadOn_PassesThrough_WhenBodyContactsAreOff()
    {
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero });
        Assert.That(w.BodyContacts, Is.False, "body contacts are opt-in");
        BodyId a = Ball(w, new Vector3(-3f, 0f, 0f), new Vector3(2f, 0f, 0f));
        BodyId b = Ball(w, new Vector3(3f, 0f, 0f), new Vector3(-2f, 0f, 0f));
        int impacts = 0;
        for (int k = 0; k < 240; k++)
        {
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                impacts += e.Kind == CartoonEventKind.Impact ? 1 : 0;
            }
        }

        // 4 s at 2 m/s: each ball ends 8 m from where it started, through the other.
        Assert.That(impacts, Is.EqualTo(0));
        Assert.That(w.GetMotion(a).Center.X, Is.EqualTo(5f).Within(1e-4f));
        Assert.That(w.GetMotion(b).Center.X, Is.EqualTo(-5f).Within(1e-4f));
    }

    [Test]
    public void BodyContacts_SurviveASnapshot_WhenTheWorldIsRestoredFromIt()
    {
        var on = ZeroG();
        Ball(on, new Vector3(-3f, 0f, 0f), new Vector3(2f, 0f, 0f));
        var buffer = new byte[on.GetSnapshotSize()];
        on.WriteSnapshot(buffer);
        Assert.That(CartoonWorld.FromSnapshot(buffer).BodyContacts, Is.True);
        var off = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, BodyCapacity = 64, EventCapacity = 1024 });
        off.Restore(buffer);
        Assert.That(off.BodyContacts, Is.True, "a restore takes the snapshot's setting");
    }

    [Test]
    public void HeavyAndLight_ConserveMomentum_WhenTheyMeetHeadOn()
    {
        var w = ZeroG();
        // m_a = 8 m_b (density 8), r = 0.5 each, so the pair's r is 0.5: v_cm = (8 * 1 + 1 * -3) / 9 = 5/9.
        BodyId a = Ball(w, new Vector3(-2f, 0f, 0f), new Vector3(1f, 0f, 0f), r: 0.5f, density: 8f);
        BodyId b = Ball(w, new Vector3(2f, 0f, 0f), new Vector3(-3f, 0f, 0f), r: 0.5f);
        for (int k = 0; k < 180; k++)
        {
            w.Step(Dt);
        }

        float cm = 5f / 9f;
        // Relative velocities about the centre of mass reverse at half their speed.
        float va = cm - 0.5f * (1f - cm);
        float vb = cm - 0.5f * (-3f - cm);
        Assert.That(w.GetMotion(a).Velocity.X, Is.EqualTo(va).Within(1e-5f));
        Assert.That(w.GetMotion(b).Velocity.X, Is.EqualTo(vb).Within(1e-5f));
        float before = w.GetMass(a) * 1f + w.GetMass(b) * -3f;
        float after = w.GetMass(a) * w.GetMotion(a).Velocity.X + w.GetMass(b) * w.GetMotion(b).Velocity.X;
        Assert.That(after, Is.EqualTo(before).Within(1e-5f * (8f * 1f + 3f) * w.GetMass(b)));
    }

    [Test]
    public void Bullet_DoesNotTunnel_WhenACentimetreBodyFliesAtAThousandMetresPerSecondAtAThinBody()
    {
        var w = ZeroG();
        BodyId plate = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.005f, 0.5f, 0.5f)), Position = new Vector3(10f, 0f, 0f), Style = CartoonStyle.Rigid });
        BodyId bullet = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.005f), Position = Vector3.Zero, Velocity = new Vector3(1000f, 0f, 0f), Style = CartoonStyle.Rigid.WithRestitution(1f) });
        bool hit = false;
        for (int k = 0; k < 30; k++)
        {
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                hit |= e.Kind == CartoonEventKind.Impact && e.Body == bullet && e.OtherBody == plate;
            }

            Assert.That(w.SignedDistance(bullet, plate), Is.GreaterThan(-1e-4f), $"step {k}");
        }

        Assert.That(hit, Is.True);
        Assert.That(w.GetMotion(bullet).Center.X, Is.LessThan(w.GetMotion(plate).Center.X));
        Assert.That(w.GetMotion(bullet).Velocity.X, Is.LessThan(0f));
    }

    [Test]
    public void Filters_LetBodiesPass_WhenTheirGroupIsSharedAndNegative()
    {
        var w = ZeroG();
        var filter = new CollisionFilter(1u, uint.MaxValue, -3);
        BodyId a = w.CreateBody(new BodyDef { Position = new Vector3(-2f, 0f, 0f), Velocity = new Vector3(2f, 0f, 0f), Filter = filter });
        BodyId b = w.CreateBody(new BodyDef { Position = new Vector3(2f, 0f, 0f), Velocity = new Vector3(-2f, 0f, 0f), Filter = filter });
        Assert.That(w.IsCollisionEnabled(a, b), Is.False);
        for (int k = 0; k < 120; k++)
        {
            w.Step(Dt);
            Assert.That(w.Events.ToArray(), Has.None.Matches<CartoonEvent>(e => e.Kind == CartoonEventKind.Impact));
        }

        Assert.That(w.GetMotion(a).Center.X, Is.EqualTo(2f).Within(1e-4f));
    }

    [Test]
    public void SetCollisionEnabled_LetsOnePairPass_WhileOthersStillCollide()
    {
        var w = ZeroG();
        BodyId a = Ball(w, new Vector3(-2f, 0f, 0f), new Vector3(2f, 0f, 0f));
        BodyId b = Ball(w, new Vector3(2f, 0f, 0f), new Vector3(-2f, 0f, 0f));
        BodyId c = Ball(w, new Vector3(6f, 0f, 0f), Vector3.Zero);
        w.SetCollisionEnabled(a, b, false);
        Assert.That(w.IsCollisionEnabled(b, a), Is.False);
        Assert.That(w.IsCollisionEnabled(a, c), Is.True);
        bool ac = false, ab = false;
        for (int k = 0; k < 240; k++)
        {
            w.Step(Dt);
            foreach (CartoonEvent e in w.Events)
            {
                ab |= e.Kind == CartoonEventKind.Impact && e.Body == a && e.OtherBody == b;
                ac |= e.Kind == CartoonEventKind.Impact && e.Body == a && e.OtherBody == c;
            }
        }

        Assert.That(ab, Is.False);
        Assert.That(ac, Is.True);
        w.SetCollisionEnabled(b, a, true);
        Assert.That(w.IsCollisionEnabled(a, b), Is.True);
    }

    [Test]
    public void SetCollisionEnabled_Throws_WhenAHandleIsBadOrBothAreTheSame()
    {
        var w = ZeroG();
        BodyId a = Ball(w, Vector3.Zero, Vector3.Zero);
        BodyId b = Ball(w, new Vector3(3f, 0f, 0f), Vector3.Zero);
        BodyId gone = Ball(w, new Vector3(6f, 0f, 0f), Vector3.Zero);
        w.DestroyBody(gone);
        w.SetCollisionEnabled(a, b, false);
        byte[] before = new byte[w.GetSnapshotSize()];
        w.WriteSnapshot(before);
        Assert.That(() => w.SetCollisionEnabled(a, a, true), Throws.ArgumentException.With.Property("ParamName").EqualTo("b"));
        Assert.That(() => w.SetCollisionEnabled(default, b, true), Throws.ArgumentException.With.Property("ParamName").EqualTo("a"));
        Assert.That(() => w.SetCollisionEnabled(a, gone, true), Throws.ArgumentException.With.Property("ParamName").EqualTo("b"));
        byte[] after = new byte[w.GetSnapshotSize()];
        w.WriteSnapshot(after);
        Assert.That(after, Is.EqualTo(before));
        Assert.That(w.IsCollisionEnabled(a, b), Is.False);
    }

    [Test]
    public void DestroyBody_ForgetsItsOptOuts_WhenItsSlotIsReused()
    {
        var w = ZeroG();
        BodyId a = Ball(w, Vector3.Zero, Vector3.Zero);
        BodyId b = Ball(w, new Vector3(3f, 0f, 0f), Vector3.Zero);
        w.SetCollisionEnabled(a, b, false);
        w.DestroyBody(b);
        BodyId c = Ball(w, new Vector3(3f, 0f, 0f), Vector3.Zero);
        Assert.That(w.IsCollisionEnabled(a, c), Is.True);
    }

    [Test]
    public void LoneBody_TakesTheSamePath_WhenAnotherBodyIsFarAway()
    {
        static CartoonWorld Make(bool second, out BodyId a)
        {
            var w = new CartoonWorld(new WorldDef { BodyContacts = true });
            w.AddCollider(ColliderDef.Floor());
            a = w.CreateBody(new BodyDef { Position = new Vector3(0f, 3f, 0f), Velocity = new Vector3(1f, 0f, 0.5f) });
            if (second)
            {
                w.CreateBody(new BodyDef { Position = new Vector3(100f, 3f, 0f), Velocity = new Vector3(-1f, 2f, 0f) });
            }

            return w;
        }

        CartoonWorld alone = Make(false, out BodyId a1);
        CartoonWorld two = Make(true, out BodyId a2);
        for (int k = 0; k < 300; k++)
        {
            alone.Step(Dt);
            two.Step(Dt);
            Assert.That(two.GetPose(a2), Is.EqualTo(alone.GetPose(a1)), $"step {k}");
        }
    }
}

[TestFixture]
public sealed class BodyContactWorldTests
{
    private static CartoonWorld Crowd(int workers, int count)
    {
        var w = new CartoonWorld(new WorldDef { Gravity = new Vector3(0f, -9.81f, 0f), WorkerCount = workers, BodyCapacity = count, EventCapacity = 4096, BodyContacts = true });
        // A jittered grid of 0.5 m cells: no two bodies start overlapping.
        int side = (int)MathF.Ceiling(MathF.Cbrt(count));
        float half = 0.25f * side + 0.5f;
        w.AddCollider(ColliderDef.Floor());
        w.AddCollider(ColliderDef.HalfSpace(Vector3.UnitX, new Vector3(-half, 0f, 0f)));
        w.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitX, new Vector3(half, 0f, 0f)));
        w.AddCollider(ColliderDef.HalfSpace(Vector3.UnitZ, new Vector3(0f, 0f, -half)));
        w.AddCollider(ColliderDef.HalfSpace(-Vector3.UnitZ, new Vector3(0f, 0f, half)));
        var random = new Random(11);
        for (int i = 0; i < count; i++)
        {
            w.CreateBody(new BodyDef
            {
                Shape = i % 3 == 0 ? ShapeDef.Box(new Vector3(0.12f, 0.1f, 0.1f)) : ShapeDef.Sphere(0.12f),
                Position = new Vector3(-0.25f * side + 0.5f * (i % side) + 0.25f, 0.5f + 0.5f * (i / (side * side)), -0.25f * side + 0.5f * (i / side % side) + 0.25f) +
                           new Vector3(random.NextSingle() - 0.5f, random.NextSingle() - 0.5f, random.NextSingle() - 0.5f) * 0.2f,
                Velocity = new Vector3(random.NextSingle() * 4f - 2f, random.NextSingle() * 4f - 2f, random.NextSingle() * 4f - 2f),
                Style = i % 2 == 0 ? CartoonStyle.Figure1 : CartoonStyle.LightAndRigid,
            });
        }

        return w;
    }

    /// <summary>Pairs of bodies 1 m apart flying at each other (with a random aim), the pairs 4 m apart: many small islands.</summary>
    private static CartoonWorld Pairs(int workers, int pairs)
    {
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, WorkerCount = workers, BodyCapacity = 2 * pairs, EventCapacity = 4096, BodyContacts = true });
        var random = new Random(5);
        for (int k = 0; k < pairs; k++)
        {
            var c = new Vector3(4f * (k % 10), 4f * (k / 10 % 10), 4f * (k / 100));
            var aim = new Vector3(random.NextSingle() - 0.5f, random.NextSingle() - 0.5f, random.NextSingle() - 0.5f) * 0.2f;
            ShapeDef shape = k % 2 == 0 ? ShapeDef.Sphere(0.2f) : ShapeDef.Box(new Vector3(0.2f, 0.15f, 0.1f));
            w.CreateBody(new BodyDef { Shape = shape, Position = c, Velocity = new Vector3(1f, 0f, 0f) + aim, Style = CartoonStyle.Figure1, Density = 1f + k % 3 });
            w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.2f), Position = c + new Vector3(1f, 0f, 0f), Velocity = new Vector3(-1f, 0f, 0f), Style = CartoonStyle.Soft });
        }

        return w;
    }

    [Test]
    public void Pairs_StepBitIdentically_OnOneAndTwoWorkers()
    {
        CartoonWorld one = Pairs(1, 550);
        CartoonWorld two = Pairs(2, 550);
        int bodyImpacts = 0;
        for (int step = 0; step < 60; step++)
        {
            one.Step(1f / 60f);
            two.Step(1f / 60f);
            Assert.That(two.LastLaneCount, Is.EqualTo(2));
            Assert.That(two.Events.Length, Is.EqualTo(one.Events.Length), $"event count at step {step}");
            for (int e = 0; e < one.Events.Length; e++)
            {
                CartoonEvent a = one.Events[e], b = two.Events[e];
                Assert.That((b.Kind, b.Body.Index, b.Collider.Index, b.OtherBody.Index, b.Time, b.Point, b.Normal, b.Speed), Is.EqualTo((a.Kind, a.Body.Index, a.Collider.Index, a.OtherBody.Index, a.Time, a.Point, a.Normal, a.Speed)));
                bodyImpacts += a.Kind == CartoonEventKind.Impact && !a.OtherBody.IsNull ? 1 : 0;
            }
        }

        Assert.That(bodyImpacts, Is.GreaterThan(500));
        var second = new List<BodyId>();
        foreach (BodyId id in two.Bodies) second.Add(id);
        int k = 0;
        foreach (BodyId id in one.Bodies)
        {
            Assert.That(two.GetPose(second[k++]).Center, Is.EqualTo(one.GetPose(id).Center));
        }
    }

    [Test]
    public void Crowd_BodiesStayInsideTheirSweptBounds()
    {
        // A squashing body used to be carried along by a queued body contact's plane moving at the other body's stale
        // velocity (up to 50 m/s, metres out of its bounds), and a colliding body's bounds were drawn about a contact
        // point that a moving plane carried away while a floor held the body.
        CartoonWorld w = Crowd(1, 200);
        var bodies = new List<BodyId>();
        foreach (BodyId id in w.Bodies) bodies.Add(id);
        for (int step = 0; step < 45; step++)
        {
            w.Step(1f / 60f);
            foreach (BodyId id in bodies)
            {
                Vector3 c = w.GetMotion(id).Center;
                global::CartoonSim.Geometry.Aabb box = w.SweptBoundsOf(id);
                Vector3 inside = Vector3.Min(c - box.Min, box.Max - c);
                Assert.That(MathF.Min(inside.X, MathF.Min(inside.Y, inside.Z)), Is.GreaterThanOrEqualTo(0f), $"{id} at step {step}: {c} outside {box.Min}..{box.Max}");
            }
        }
    }

    [Test]
    public void Crowd_KeepsBodiesApart_OverItsFirst80Steps()
    {
        // A pair search and the motion the bodies then follow used to disagree: a steep free flight turned otherwise when
        // cut into events than the search saw it uncut, and a body squashing against a body support was not searched
        // again when that body changed. The first overlap beyond 1e-4 m came at step 53 (0.56 mm; 11 cm at step 95).
        // Then a body resolved at its own clock was freed from squashing into the wall the contact pushed it into, and
        // its free pose jumped into a stopped neighbour (8.6 mm at step 35). Then (2026-12-24) a ball squashing on a
        // resting ball was swung round it when that ball woke, and a box whose pose changed at a slide's start stood
        // 2 cm inside a stopped neighbour, its pair contact refused (bodies 82 and 148 at step 66).
        (float worst, string where) = DeepestCrowdOverlap(80);
        Assert.That(worst, Is.GreaterThan(-1e-4f), where);
    }

    [Test]
    public void Crowd_NeverPenetrates_BetweenBodies()
    {
        // Open until 2026-12-24 (crowd5, docs/reliability.md "dense crowds"); on main 56d3248 it passed by chance, and a
        // fix for the collider test below first made it fail by 3.7 cm (bodies 7 and 26 at step 77): a ball squashing
        // down on one that then came to rest on the floor, its plane still moving at the hit's centre-of-mass velocity,
        // the pair held (never searched) because the other body rested.
        (float worst, string where) = DeepestCrowdOverlap(120);
        // The deepest overlap of the whole run, with where it was.
        Assert.That(worst, Is.GreaterThan(-1e-4f), where);
    }

    [Test]
    public void Crowd_NeverPutsABodyInsideACollider()
    {
        // Open until 2026-12-24 (crowd5, docs/reliability.md "dense crowds"): on main 56d3248, 25 samples deeper than
        // 1e-4 m, 3.76 cm at worst (body 10 in the floor at step 75: squashing against body 50 with the floor queued, freed
        // by body 76, it jumped from s = 0.76 to its free pose stretched along its velocity down, 4.2 cm into the floor).
        // Fixed with it: a lagging body pushed out of colliders rebased at the world time (1 sample, body 108), and a
        // held axis's turn cut back for one collider into another checked before it (2 samples, body 78).
        (float worst, string where) = DeepestCrowdPenetration(120);
        // The deepest a body reached into a wall or the floor over the whole run, with where it was.
        Assert.That(worst, Is.GreaterThan(-1e-4f), where);
    }

    /// <summary>The deepest any body of the 200-body crowd reaches into a collider over <paramref name="steps"/> steps, where, and how many samples were deeper than 1e-4 m.</summary>
    private static (float Worst, string Where) DeepestCrowdPenetration(int steps)
    {
        CartoonWorld w = Crowd(1, 200);
        var bodies = new List<BodyId>();
        foreach (BodyId id in w.Bodies) bodies.Add(id);
        var colliders = new List<ColliderId>();
        foreach (ColliderId c in w.Colliders) colliders.Add(c);
        float worst = 0f;
        string where = "";
        int deep = 0;
        for (int step = 0; step < steps; step++)
        {
            w.Step(1f / 60f);
            foreach (BodyId id in bodies)
            {
                foreach (ColliderId c in colliders)
                {
                    float d = w.SignedDistance(id, c, out _);
                    deep += d < -1e-4f ? 1 : 0;
                    if (d < worst)
                    {
                        worst = d;
                        where = $"{id} ({w.GetPose(id).Mode}) in {c} at step {step}";
                    }
                }
            }
        }

        return (worst, $"{where}; {deep} samples deeper than 1e-4 m");
    }

    /// <summary>The deepest overlap of any two bodies (closer than 1 m) of the 200-body crowd over <paramref name="steps"/> steps, and where it was.</summary>
    private static (float Worst, string Where) DeepestCrowdOverlap(int steps)
    {
        CartoonWorld w = Crowd(1, 200);
        var bodies = new List<BodyId>();
        foreach (BodyId id in w.Bodies) bodies.Add(id);
        float worst = 0f;
        string where = "";
        for (int step = 0; step < steps; step++)
        {
            w.Step(1f / 60f);
            for (int i = 0; i < bodies.Count; i++)
            {
                for (int j = i + 1; j < bodies.Count; j++)
                {
                    if ((w.GetMotion(bodies[i]).Center - w.GetMotion(bodies[j]).Center).Length() < 1f)
                    {
                        float d = w.SignedDistance(bodies[i], bodies[j]);
                        if (d < worst)
                        {
                            worst = d;
                            where = $"{bodies[i]} and {bodies[j]} at step {step}";
                        }
                    }
                }
            }
        }

        return (worst, where);
    }

    [Test]
    public void Step_AllocatesNothing_WhileBodiesCollide()
    {
        // Forty bodies bouncing for ever in a closed box without gravity (r = 1): body–body impacts all along.
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, BodyCapacity = 64, EventCapacity = 4096, BodyContacts = true });
        for (int axis = 0; axis < 3; axis++)
        {
            Vector3 n = Vector3.Zero;
            n[axis] = 1f;
            w.AddCollider(ColliderDef.HalfSpace(n, -3f * n));
            w.AddCollider(ColliderDef.HalfSpace(-n, 3f * n));
        }

        var random = new Random(3);
        for (int k = 0; k < 40; k++)
        {
            var p = new Vector3(-2.25f + 1.5f * (k % 4), -2.25f + 1.5f * (k / 4 % 4), -2f + 1.5f * (k / 16));
            var v = new Vector3(random.NextSingle() - 0.5f, random.NextSingle() - 0.5f, random.NextSingle() - 0.5f) * 6f;
            w.CreateBody(new BodyDef { Shape = k % 2 == 0 ? ShapeDef.Sphere(0.25f) : ShapeDef.Box(new Vector3(0.2f)), Position = p, Velocity = v, Style = CartoonStyle.LightAndRigid.WithRestitution(1f) });
        }

        for (int k = 0; k < 600; k++)
        {
            w.Step(1f / 60f);
        }

        // Steady state is the same 300 steps played again: the warm-up passes (each from a restore, whose shuffled sweep
        // order takes the sort's fallback; the runtime sets up a few lazy objects once, 24 B, in the first replay) grow
        // every buffer (events, near pairs) to the largest step they meet; the replay from the same snapshot must then
        // allocate nothing.
        byte[] snapshot = new byte[w.GetSnapshotSize()];
        int length = w.WriteSnapshot(snapshot);
        for (int pass = 0; pass < 2; pass++)
        {
            w.Restore(snapshot.AsSpan(0, length));
            for (int k = 0; k < 300; k++)
            {
                w.Step(1f / 60f);
            }
        }

        w.Restore(snapshot.AsSpan(0, length));
        int impacts = 0;
        long before = GC.GetAllocatedBytesForCurrentThread();
        for (int k = 0; k < 300; k++)
        {
            w.Step(1f / 60f);
            foreach (CartoonEvent e in w.Events)
            {
                impacts += e.Kind == CartoonEventKind.Impact && !e.OtherBody.IsNull ? 1 : 0;
            }
        }

        Assert.That(GC.GetAllocatedBytesForCurrentThread() - before, Is.EqualTo(0));
        Assert.That(impacts, Is.GreaterThan(20));
    }
    /// <summary>
    /// Regression (stack seed 0000c3-Xy0f6): a body touching the world's only collider (a floor) hit by a body from the
    /// other side squashes against the plane through their contact, which moves with the pair's centre of mass, toward
    /// the floor. Its search for a second surface was skipped whenever the world had one collider, as if that collider
    /// were the one it squashed against, so the plane carried it into the floor unchecked (a stack's bottom box sank
    /// 20 cm into it). The floor is now queued as a pending contact and the body is pushed out of it.
    /// </summary>
    [Test]
    public void BodyHitTowardTheOnlyCollider_StaysOutOfIt_WhileItSquashesAgainstTheOtherBody()
    {
        // No gravity: nothing rests, so the two balls meet as free bodies; A touches the floor, B comes down onto it at
        // 0.3 m/s, and A squashes against a plane moving down at 0.15 m/s for seconds (it sank 36 cm into the floor).
        var w = new CartoonWorld(new WorldDef { Gravity = Vector3.Zero, BodyContacts = true });
        ColliderId floor = w.AddCollider(ColliderDef.HalfSpace(Vector3.UnitY, Vector3.Zero));
        BodyId a = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.5f), Position = new Vector3(0f, 0.5005f, 0f), Style = CartoonStyle.Figure1 });
        BodyId b = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(0.5f), Position = new Vector3(0f, 1.55f, 0f), Velocity = new Vector3(0f, -0.3f, 0f), Style = CartoonStyle.Figure1 });
        float deepest = float.PositiveInfinity;
        bool met = false;
        for (int step = 0; step < 240; step++)
        {
            w.Step(1f / 60f);
            foreach (CartoonEvent e in w.Events)
            {
                met |= e.Kind == CartoonEventKind.Impact && e.Body == a && e.OtherBody == b;
            }

            deepest = MathF.Min(deepest, w.SignedDistance(a, floor, out _));
        }

        Assert.That(met, Is.True, "the balls meet");
        Assert.That(deepest, Is.GreaterThan(-1e-3f), "ball A stays out of the floor");
    }

    /// <summary>
    /// Regression (stack seed 0000c3-Xy072): a sphere squashing on the floor after its 3 cm/s landing (s = 0.98) was
    /// freed by the pair contact with the box that falls on it; freed on a support it is not lifted, so its free pose,
    /// grown back to s = 1 about its centre, reached 7.7 mm into the floor, and the floor contact that followed closed
    /// at no speed: a rest with no squash to play, held 7.7 mm in the floor for good. A rest is now set on the collider
    /// it starts inside. Since a settling squash pressed onto its support is not made a take-off (docs/model.md,
    /// "Decision (a settling squash pressed onto its support)"), the box's push no longer frees the sphere at all: the
    /// floor takes the push's part along its normal, and the sphere's squash ends at rest as planned (it was freed,
    /// taking off into the floor, before).
    /// </summary>
    [Test]
    public void StackBottomBody_RestsOnTheFloor_WhenTheBodyAboveLandsMidSquash()
    {
        var w = new CartoonWorld(new WorldDef { BodyContacts = true });
        ColliderId floor = w.AddCollider(ColliderDef.Floor());
        Quaternion upright = Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2f);
        const float r = 0.39325842f, h = 0.36363637f, width = 0.6909091f;
        BodyId sphere = w.CreateBody(new BodyDef { Shape = ShapeDef.Sphere(r), Position = new Vector3(0f, 0.0012747096f + r, 0f), Style = CartoonStyle.Figure1, Orientation = upright });
        BodyId box = w.CreateBody(new BodyDef { Shape = ShapeDef.Box(new Vector3(0.5f * h, 0.5f * width, 0.5f * width)), Position = new Vector3(0f, 0.0012747096f + 2f * r + 0.0014428876f + 0.5f * h, 0f), Style = CartoonStyle.Figure1, Orientation = upright });
        bool freed = false;
        for (int step = 0; step < 120; step++)
        {
            w.Step(1f / 60f);
            foreach (CartoonEvent e in w.Events)
            {
                freed |= e.Kind == CartoonEventKind.TakeOff && e.Body == sphere;
            }
        }

        Assert.That(freed, Is.False, "the box's push presses the sphere onto the floor: its squash is not made a take-off");
        Assert.That(w.GetMode(sphere), Is.EqualTo(BodyMode.Rest));
        Assert.That(w.GetMode(box), Is.EqualTo(BodyMode.Rest));
        Assert.That(w.SignedDistance(sphere, floor, out _), Is.InRange(-1e-4f, 2e-3f), "the sphere rests on the floor, not in it");
        Assert.That(w.SignedDistance(box, sphere), Is.InRange(-1e-4f, 2e-3f), "the box rests on the sphere");
    }
}
