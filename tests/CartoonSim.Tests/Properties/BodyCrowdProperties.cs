using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Shapes;
using CsCheck;
using NUnit.Framework;

namespace CartoonSim.Tests.Properties;

/// <summary>
/// Random crowded worlds with body contacts on: up to 27 bodies of any shape and style on a grid barely wider than they
/// are, flying at up to 6 m/s, either in a closed box (with or without gravity) or as a free cluster thrown together
/// without gravity. No body ever lags world time by more than <see cref="MaxLagSteps"/> steps, no two bodies whose states
/// are at the same time overlap by more than 1e-4 m, no body is more than 1e-4 m inside a wall, and in the free cluster (nothing but the bodies acts) the total
/// momentum stays what it was to 1e-5 of the momenta involved.
/// </summary>
[TestFixture]
public sealed class BodyCrowdProperties
{
    /// <summary>The most steps a body may lag behind world time.</summary>
    private const int MaxLagSteps = 3;

    private const float Dt = 1f / 60f;

    internal sealed record BodySpec(ShapeDef Shape, CartoonStyle Style, float Density, Vector3 Velocity, Vector3 Jitter, Quaternion Orientation);

    internal sealed record CrowdSpec(BodySpec[] Bodies, int Side, bool Walls, bool Gravity)
    {
        public override string ToString()
        {
            var text = new System.Text.StringBuilder($"{Bodies.Length} bodies, side {Side}, walls {Walls}, gravity {Gravity}");
            foreach (BodySpec b in Bodies)
            {
                text.Append($"\n  {b.Shape.Kind} {WorldGen.Reach(b.Shape)} r{b.Style.Restitution} smax{b.Style.MaxStretch} rho{b.Density} v{b.Velocity}");
            }

            return text.ToString();
        }
    }

    private static readonly Gen<ShapeDef> Shape = WorldGen.BodyShape(0.08f, 0.3f);

    private static readonly Gen<BodySpec> Body =
        from shape in Shape
        from style in WorldGen.Style
        from density in Gen.Float[0.2f, 5f]
        from direction in WorldGen.UnitVector
        from speed in Gen.Float[0f, 6f]
        from jitter in WorldGen.UnitVector
        from q in WorldGen.Rotation
        select new BodySpec(shape, style, density, direction * speed, jitter, q);

    private static readonly Gen<CrowdSpec> Crowd =
        from side in Gen.Int[2, 3]
        from count in Gen.Int[side * side * side - 3, side * side * side]
        from bodies in Body.Array[count]
        from walls in Gen.Bool
        from gravity in Gen.Bool
        select new CrowdSpec(bodies, side, walls, walls && gravity);

    private static CartoonWorld Build(CrowdSpec spec, out BodyId[] ids)
    {
        var w = new CartoonWorld(new WorldDef { Gravity = spec.Gravity ? new Vector3(0f, -9.81f, 0f) : Vector3.Zero, BodyCapacity = 32, EventCapacity = 8192, BodyContacts = true });
        // Cells as wide as the widest body stretched to its style's limit: no two bodies start overlapping.
        float cell = 0f;
        foreach (BodySpec b in spec.Bodies)
        {
            cell = MathF.Max(cell, 2f * WorldGen.Reach(b.Shape) * MathF.Max(1f, b.Style.MaxStretch));
        }

        cell += 0.05f;
        float half = 0.5f * cell * spec.Side;
        if (spec.Walls)
        {
            for (int axis = 0; axis < 3; axis++)
            {
                Vector3 n = Vector3.Zero;
                n[axis] = 1f;
                w.AddCollider(ColliderDef.HalfSpace(n, -(half + 0.1f) * n));
                w.AddCollider(ColliderDef.HalfSpace(-n, (half + 0.1f) * n));
            }
        }

        ids = new BodyId[spec.Bodies.Length];
        for (int k = 0; k < spec.Bodies.Length; k++)
        {
            BodySpec b = spec.Bodies[k];
            var p = new Vector3(-half + cell * (k % spec.Side + 0.5f), -half + cell * (k / spec.Side % spec.Side + 0.5f), -half + cell * (k / (spec.Side * spec.Side) + 0.5f));
            // Without walls the cluster is thrown together: each body also flies toward the centre.
            Vector3 v = spec.Walls ? b.Velocity : b.Velocity - 1.5f * p;
            ids[k] = w.CreateBody(new BodyDef { Shape = b.Shape, Style = b.Style, Density = b.Density, Orientation = b.Orientation, Position = p + b.Jitter * 0.02f, Velocity = v });
        }

        return w;
    }

    [Test]
    public void Crowds_NeverLagFarOrPenetrateAndConserveMomentum_OverRandomWorlds()
    {
        int bodyImpacts = 0;
        PropertySeeds.Sample(Crowd, spec =>
        {
            CartoonWorld w = Build(spec, out BodyId[] ids);
            Vector3 before = Momentum(w, ids, out float scale);
            for (int step = 0; step < 180; step++)
            {
                w.Step(Dt);
                foreach (CartoonEvent e in w.Events)
                {
                    if (e.Kind == CartoonEventKind.Impact && !e.OtherBody.IsNull)
                    {
                        System.Threading.Interlocked.Increment(ref bodyImpacts);
                    }
                }

                for (int i = 0; i < ids.Length; i++)
                {
                    double lag = w.Time - w.BodyClock(ids[i]);
                    if (!(lag <= MaxLagSteps * Dt + 1e-9))
                    {
                        throw new Exception($"body {i} lags {lag / Dt:F2} steps at step {step}");
                    }
                }

                for (int i = 0; i < ids.Length; i++)
                {
                    if (w.IsLagging(ids[i]))
                    {
                        continue;
                    }

                    for (int j = i + 1; j < ids.Length; j++)
                    {
                        if (w.IsLagging(ids[j]) || (w.GetMotion(ids[i]).Center - w.GetMotion(ids[j]).Center).Length() > 2f * 3f * 0.6f)
                        {
                            continue;
                        }

                        float d = w.SignedDistance(ids[i], ids[j]);
                        if (!(d > -1e-4f))
                        {
                            throw new Exception($"bodies {i} and {j} overlap by {-d} m at step {step}");
                        }
                    }
                }

                foreach (ColliderId c in w.Colliders)
                {
                    for (int i = 0; i < ids.Length; i++)
                    {
                        float d = w.SignedDistance(ids[i], c, out _);
                        if (!(d > -1e-4f))
                        {
                            var events = new System.Text.StringBuilder();
                            foreach (CartoonEvent e in w.Events)
                            {
                                if (e.Body == ids[i] && events.Length < 400)
                                {
                                    events.Append($" {e.Kind}{(e.OtherBody.IsNull ? "" : $"(body {Array.IndexOf(ids, e.OtherBody)})")}@{e.Time:F4}");
                                }
                            }

                            throw new Exception($"body {i} ({w.GetPose(ids[i]).Mode}, {spec.Bodies[i].Shape.Kind}) is {-d} m inside {c} at step {step}; its events in the step:{events}");
                        }
                    }
                }

                if (!spec.Walls)
                {
                    Vector3 now = Momentum(w, ids, out _);
                    if (!((now - before).Length() <= 1e-5f * scale))
                    {
                        throw new Exception($"momentum {before} became {now} at step {step} (|dp| = {(now - before).Length()}, allowed {1e-5f * scale})");
                    }
                }
            }
        }, count: 24, print: s => s.ToString());
        // Crowds collide: the property is not vacuous.
        Assert.That(bodyImpacts, Is.GreaterThan(24 * 20));
    }

    /// <summary>
    /// The island loop's pair searches run in slices, paused and run on as their entries come up
    /// (CartoonWorld.PairSearchSlices.cs); with slicing off every search runs to its end at once. Both must give the same
    /// world to the bit after every step (state hash) and the same events, in the same order, while slicing spends fewer
    /// search iterations over the worlds (a pair changed before its search came up drops the rest of it).
    /// </summary>
    [Test]
    public void SlicedPairSearches_LeaveEveryStepAndEventBitIdentical_OverRandomCrowds()
    {
        long sliced = 0, whole = 0;
        var gate = new object();
        PropertySeeds.Sample(Crowd, spec =>
        {
            CartoonWorld a = Build(spec, out _);
            CartoonWorld b = Build(spec, out _);
            b.SlicedPairSearches = false;
            for (int step = 0; step < 120; step++)
            {
                a.Step(Dt);
                b.Step(Dt);
                AssertSameStep(a, b, step);
            }

            lock (gate)
            {
                sliced += a.IslandSearchIterations;
                whole += b.IslandSearchIterations;
            }
        }, count: 24, print: s => s.ToString());
        TestContext.Out.WriteLine($"search iterations: {sliced} sliced, {whole} whole");
        Assert.That(sliced, Is.LessThan(whole), "iterations spent with slices against without");
    }

    /// <summary>
    /// The squeeze and room checks of a pair contact skip the island bodies whose centres lie further away than both
    /// reaches (with a quarter more), instead of measuring each: every step's state hash and every event are the same as
    /// with every body measured, over 24 random crowds, and fewer distances are measured.
    /// </summary>
    [Test]
    public void NearNeighbourCull_LeavesEveryStepAndEventBitIdentical_OverRandomCrowds()
    {
        long culled = 0, all = 0;
        var gate = new object();
        PropertySeeds.Sample(Crowd, spec =>
        {
            CartoonWorld a = Build(spec, out _);
            CartoonWorld b = Build(spec, out _);
            b.NearNeighbourCull = false;
            for (int step = 0; step < 120; step++)
            {
                a.Step(Dt);
                b.Step(Dt);
                AssertSameStep(a, b, step);
            }

            lock (gate)
            {
                culled += a.NeighbourDistances;
                all += b.NeighbourDistances;
            }
        }, count: 24, print: s => s.ToString());
        TestContext.Out.WriteLine($"neighbour distances: {culled} with the cull, {all} without");
        Assert.That(culled, Is.LessThan(all), "neighbour distances measured with the cull against without");
    }

    /// <summary>Throws unless worlds <paramref name="a"/> and <paramref name="b"/> have the same state hash and the same events after step <paramref name="step"/>.</summary>
    private static void AssertSameStep(CartoonWorld a, CartoonWorld b, int step)
    {
        if (a.ComputeStateHash() != b.ComputeStateHash())
        {
            throw new Exception($"state hash differs after step {step}");
        }

        ReadOnlySpan<CartoonEvent> ea = a.Events;
        ReadOnlySpan<CartoonEvent> eb = b.Events;
        if (ea.Length != eb.Length)
        {
            throw new Exception($"{ea.Length} against {eb.Length} events in step {step}");
        }

        for (int k = 0; k < ea.Length; k++)
        {
            // (The handles name their world: compared by slot.)
            CartoonEvent x = ea[k], y = eb[k];
            if (x.Kind != y.Kind || x.Body.Index1 != y.Body.Index1 || x.OtherBody.Index1 != y.OtherBody.Index1 || x.Collider.Index1 != y.Collider.Index1 ||
                x.Time != y.Time || x.Point != y.Point || x.Normal != y.Normal || x.Speed.CompareTo(y.Speed) != 0)
            {
                throw new Exception($"event {k} of step {step} differs: {x.Kind} body {x.Body.Index1} at {x.Time} against {y.Kind} body {y.Body.Index1} at {y.Time}");
            }
        }
    }

    private static Vector3 Momentum(CartoonWorld w, BodyId[] ids, out float scale)
    {
        Vector3 p = Vector3.Zero;
        scale = 0f;
        foreach (BodyId id in ids)
        {
            Vector3 v = w.GetMotion(id).Velocity;
            p += w.GetMass(id) * v;
            scale += w.GetMass(id) * v.Length();
        }

        return p;
    }
}
