using System;
using System.Collections.Generic;
using System.Numerics;
using System.Runtime.InteropServices;
using CartoonSim.Tests.Properties;

namespace CartoonSim.Tests.Snapshots;

/// <summary>
/// Runs a world and its restored copy side by side and reports the first difference: every step's events (bytes) and
/// every body's pose (bits), and the state hash at intervals. Worlds come from <see cref="WorldSpec"/> (the property
/// generators) and get the spec's calls on both sides; the handles are shared, since a restored world keeps them.
/// </summary>
public static class Lockstep
{
    /// <summary>Builds the spec's world (colliders, kinematic motion, bodies) with <paramref name="workers"/> threads.</summary>
    public static CartoonWorld Build(WorldSpec spec, int workers, List<BodyId> bodies, List<ColliderId> colliders)
    {
        var world = new CartoonWorld(new WorldDef { Gravity = spec.Gravity, Deformation = spec.Deformation, WorkerCount = workers });
        foreach (ColliderSpec c in spec.Colliders)
        {
            ColliderId id = world.AddCollider(c.ToDef(spec.Offset));
            colliders.Add(id);
            if (c.Kinematic)
            {
                world.SetKinematicVelocity(id, c.LinearVelocity, c.AngularVelocity);
            }
        }

        foreach (BodySpec b in spec.Bodies)
        {
            bodies.Add(world.CreateBody(b.ToDef(spec.Offset)));
        }

        return world;
    }

    /// <summary>Applies the spec's calls for <paramref name="step"/> to every world in <paramref name="worlds"/> (the handle lists follow the first).</summary>
    public static void ApplyActions(WorldSpec spec, int step, List<BodyId> bodies, List<ColliderId> colliders, params CartoonWorld[] worlds)
    {
        foreach (ActionSpec a in spec.Actions)
        {
            if (a.Step != step)
            {
                continue;
            }

            BodyId body = bodies.Count > 0 ? bodies[a.Target % bodies.Count] : default;
            BodyId created = default;
            ColliderId added = default;
            ColliderId victim = default;
            int removable = colliders.Count - spec.Colliders.Length;
            foreach (CartoonWorld world in worlds)
            {
                switch (a.Kind)
                {
                    case ActionKind.SetVelocity when bodies.Count > 0:
                        world.SetVelocity(body, a.Vector);
                        break;
                    case ActionKind.AddVelocity when bodies.Count > 0:
                        if ((world.GetMotion(body).Velocity + a.Vector).Length() < CartoonWorld.MaxSpeed)
                        {
                            world.AddVelocity(body, a.Vector);
                        }

                        break;
                    case ActionKind.SetPosition when bodies.Count > 0:
                        world.SetPosition(body, a.Vector + spec.Offset);
                        break;
                    case ActionKind.SetStyle when bodies.Count > 0:
                        world.SetStyle(body, a.Style);
                        break;
                    case ActionKind.SetGravity:
                        world.Gravity = a.Vector;
                        break;
                    case ActionKind.CreateBody when a.Body is not null:
                        BodyId id = world.CreateBody(a.Body.ToDef(spec.Offset));
                        if (created.IsNull)
                        {
                            created = id;
                        }
                        else if (id != created)
                        {
                            throw new InvalidOperationException($"step {step}: CreateBody gave {id} in one world and {created} in another");
                        }

                        break;
                    case ActionKind.DestroyBody when bodies.Count > 1:
                        world.DestroyBody(body);
                        break;
                    case ActionKind.AddCollider when a.Collider is not null:
                        ColliderId cid = world.AddCollider(a.Collider.ToDef(spec.Offset));
                        if (added.IsNull)
                        {
                            added = cid;
                        }
                        else if (cid != added)
                        {
                            throw new InvalidOperationException($"step {step}: AddCollider gave {cid} in one world and {added} in another");
                        }

                        break;
                    case ActionKind.RemoveCollider when removable > 0:
                        victim = colliders[spec.Colliders.Length + (a.Target % removable)];
                        world.RemoveCollider(victim);
                        break;
                }
            }

            if (!created.IsNull)
            {
                bodies.Add(created);
            }

            if (a.Kind == ActionKind.DestroyBody && bodies.Count > 1)
            {
                bodies.Remove(body);
            }

            if (!added.IsNull)
            {
                colliders.Add(added);
            }

            if (!victim.IsNull)
            {
                colliders.Remove(victim);
            }
        }
    }

    /// <summary>Null when both worlds hold the same events and the same pose for every body; otherwise the first difference.</summary>
    public static string? Difference(CartoonWorld a, CartoonWorld b, IReadOnlyList<BodyId> bodies)
    {
        ReadOnlySpan<CartoonEvent> ea = a.Events, eb = b.Events;
        if (ea.Length != eb.Length)
        {
            return $"event counts differ: {ea.Length} vs {eb.Length}";
        }

        for (int e = 0; e < ea.Length; e++)
        {
            if (!SameEvent(ea[e], eb[e]))
            {
                return $"event {e} of {ea.Length} differs: {Describe(ea[e])} vs {Describe(eb[e])}";
            }
        }

        if (BitConverter.DoubleToInt64Bits(a.Time) != BitConverter.DoubleToInt64Bits(b.Time) || a.StepCount != b.StepCount)
        {
            return $"time differs: {a.Time} vs {b.Time}";
        }

        foreach (BodyId body in bodies)
        {
            BodyPose pa = a.GetPose(body), pb = b.GetPose(body);
            if (!SameBits(pa, pb))
            {
                return $"pose of {body} differs: {Bits(pa)} vs {Bits(pb)}";
            }
        }

        return null;
    }

    /// <summary>True when two events are equal field by field, bit for bit.</summary>
    public static bool SameEvent(in CartoonEvent a, in CartoonEvent b) =>
        a.Kind == b.Kind && a.Body == b.Body && a.Collider == b.Collider &&
        BitConverter.DoubleToInt64Bits(a.Time) == BitConverter.DoubleToInt64Bits(b.Time) &&
        SameBits(a.Point, b.Point) && SameBits(a.Normal, b.Normal) && BitConverter.SingleToInt32Bits(a.Speed) == BitConverter.SingleToInt32Bits(b.Speed);

    private static bool SameBits(Vector3 a, Vector3 b) =>
        BitConverter.SingleToInt32Bits(a.X) == BitConverter.SingleToInt32Bits(b.X) &&
        BitConverter.SingleToInt32Bits(a.Y) == BitConverter.SingleToInt32Bits(b.Y) &&
        BitConverter.SingleToInt32Bits(a.Z) == BitConverter.SingleToInt32Bits(b.Z);

    private static string Describe(in CartoonEvent e) => $"{e.Kind} {e.Body} {e.Collider} t={e.Time:R} p={e.Point} n={e.Normal} s={e.Speed}";

    /// <summary>
    /// True when two poses are bitwise equal, field by field. Not the struct's bytes: <see cref="BodyPose"/> has two bytes
    /// of padding after its two enums, which no field writes, so their content is whatever the stack held (it can differ
    /// between two identical poses, with JIT tier and timing).
    /// </summary>
    public static bool SameBits(BodyPose a, BodyPose b) =>
        SameBits(a.Center, b.Center) && SameBits(a.Orientation, b.Orientation) && SameBits(a.ShapeRotation, b.ShapeRotation) &&
        BitConverter.SingleToInt32Bits(a.Stretch) == BitConverter.SingleToInt32Bits(b.Stretch) && a.Mode == b.Mode && a.Deformation == b.Deformation;

    private static bool SameBits(Quaternion a, Quaternion b) =>
        BitConverter.SingleToInt32Bits(a.X) == BitConverter.SingleToInt32Bits(b.X) &&
        BitConverter.SingleToInt32Bits(a.Y) == BitConverter.SingleToInt32Bits(b.Y) &&
        BitConverter.SingleToInt32Bits(a.Z) == BitConverter.SingleToInt32Bits(b.Z) &&
        BitConverter.SingleToInt32Bits(a.W) == BitConverter.SingleToInt32Bits(b.W);

    /// <summary>A pose's fields with their bits, for a failure message that shows what differs.</summary>
    private static string Bits(BodyPose p) => FormattableString.Invariant(
        $"{p.Center} {p.Orientation} {p.Stretch:R} {p.Mode} [{BitConverter.SingleToInt32Bits(p.Center.X):X8} {BitConverter.SingleToInt32Bits(p.Center.Y):X8} {BitConverter.SingleToInt32Bits(p.Center.Z):X8} | {BitConverter.SingleToInt32Bits(p.Orientation.X):X8} {BitConverter.SingleToInt32Bits(p.Orientation.Y):X8} {BitConverter.SingleToInt32Bits(p.Orientation.Z):X8} {BitConverter.SingleToInt32Bits(p.Orientation.W):X8} | {BitConverter.SingleToInt32Bits(p.Stretch):X8}]");

    /// <summary>
    /// Steps <paramref name="a"/> and <paramref name="b"/> through the spec from <paramref name="fromStep"/> (its steps,
    /// then 1/60 s steps up to <paramref name="totalSteps"/> in all) and returns the first difference, or null.
    /// </summary>
    public static string? Compare(WorldSpec spec, int fromStep, int totalSteps, CartoonWorld a, CartoonWorld b, List<BodyId> bodies, List<ColliderId> colliders, int hashEvery = 250)
    {
        if (a.ComputeStateHash() != b.ComputeStateHash())
        {
            return "state hashes differ right after the restore";
        }

        for (int k = 0; k < totalSteps; k++)
        {
            int step = fromStep + k;
            if (step < spec.Steps.Length)
            {
                ApplyActions(spec, step, bodies, colliders, a, b);
            }

            float dt = step < spec.Steps.Length ? spec.Steps[step] : 1f / 60f;
            a.Step(dt);
            b.Step(dt);
            string? d = Difference(a, b, bodies);
            if (d is not null)
            {
                return $"step {step} ({k} after the snapshot): {d}";
            }

            if ((k % hashEvery == 0 || k == totalSteps - 1) && a.ComputeStateHash() != b.ComputeStateHash())
            {
                return $"step {step} ({k} after the snapshot): state hashes differ";
            }
        }

        return null;
    }
}
