using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using System.Numerics;
using System.Text;
using CartoonSim.Geometry;
using CartoonSim.Shapes;

namespace CartoonSim.Tests.Properties;

/// <summary>The invariants the docs promise, checked after every step of a random world.</summary>
public enum Invariant
{
    /// <summary>Every body's centre, velocity, orientation and stretch are finite.</summary>
    Finite,
    /// <summary>Orientations are unit quaternions.</summary>
    UnitOrientation,
    /// <summary>Stretch stays within the style's range (s_min .. s_max).</summary>
    StretchInRange,
    /// <summary>Planar bodies stay at their z and turn only about z.</summary>
    Planar,
    /// <summary>No body penetrates a collider by more than 1e-4 m (exact support of the deformed shape), once clear of where it was placed.</summary>
    NoPenetration,
    /// <summary>No body leaves a closed container.</summary>
    NoEscape,
    /// <summary>A resting body touches a supporting surface and is undeformed.</summary>
    RestSupported,
    /// <summary>One body's events come in time order, inside the step (from its own clock when it lagged into it).</summary>
    EventOrder,
    /// <summary>For restitution up to 1 and static colliders, a body's energy never increases.</summary>
    Energy,
    /// <summary>No body is left behind world time at the end of a run (carried time catches up).</summary>
    CatchesUp,
    /// <summary>
    /// GetPose(body, Time) is GetPose(body) bit for bit, and after its last event in the step a free flight with its axis
    /// held is posed with the orientation the step ends with.
    /// </summary>
    RenderPose,
    /// <summary>
    /// No body's centre jumps in a step with no API call: it moves at most as far as its speed, the fastest kinematic
    /// collider and gravity carry it, plus 2.5 times its reach stretched or squashed to the style's extreme, plus 5 cm
    /// (<see cref="WorldRun.PoseJumpBound"/>).
    /// </summary>
    PoseContinuity,
}

/// <summary>What one run of a random world checked and found.</summary>
public sealed class RunReport
{
    public long[] Checks { get; } = new long[Enum.GetValues<Invariant>().Length];

    public List<string> Violations { get; } = new();

    public int Steps { get; set; }

    public int Events { get; set; }

    /// <summary>Body-steps not held to the penetration bound: placed among colliders it may not fit between, or squeezed in a slot.</summary>
    public long Wedged { get; set; }

    /// <inheritdoc cref="Wedged"/>
    public long Squeezed { get; set; }

    public void Check(Invariant invariant, bool holds, Func<string> describe)
    {
        Checks[(int)invariant]++;
        if (!holds && Violations.Count < 20)
        {
            Violations.Add($"{invariant}: {describe()}");
        }
    }

    public void Add(RunReport other)
    {
        for (int k = 0; k < Checks.Length; k++)
        {
            Checks[k] += other.Checks[k];
        }

        Steps += other.Steps;
        Events += other.Events;
        Wedged += other.Wedged;
        Squeezed += other.Squeezed;
        Violations.AddRange(other.Violations.Take(Math.Max(0, 20 - Violations.Count)));
    }
}

/// <summary>Builds a <see cref="WorldSpec"/>, steps it through its plan with its API calls, and checks every invariant after each step.</summary>
public static class WorldRun
{
    /// <summary>The penetration the promise allows (m).</summary>
    public const float PenetrationTolerance = 1e-4f;

    /// <summary>How many of its (deformed) reaches a body's centre may move in a step beyond what its motion carries it.</summary>
    public const float PoseJumpReaches = 2.5f;

    /// <summary>
    /// The farthest a body's centre may move in a step of <paramref name="dt"/> with no API call: its speed (the larger of
    /// before and after) plus the fastest kinematic collider's, times dt; gravity's |g| dt^2; 2.5 times its reach at the
    /// style's extreme deformation (a collision squashes it about its contact point, moving the centre by up to about
    /// its deformed size, and a push out of a pending surface by as much again); and 5 cm.
    /// </summary>
    public static float PoseJumpBound(float speedBefore, float speedAfter, float kinematicSpeed, float gravity, float dt, float reach) =>
        ((MathF.Max(speedBefore, speedAfter) + kinematicSpeed) * dt) + (gravity * dt * dt) + (PoseJumpReaches * reach) + 0.05f;

    /// <summary>
    /// A body's reach at the style's extreme deformation: its bounding radius times the larger of s_max and the widening
    /// of its squash (1 / s_min in planar worlds, 1 / sqrt(s_min) in volume worlds, which keep the volume).
    /// </summary>
    public static float DeformedReach(ShapeDef shape, CartoonStyle style, DeformationMode mode)
    {
        float reach = shape.Kind switch
        {
            ShapeKind.Sphere => shape.Radius,
            ShapeKind.Box => shape.HalfExtents.Length(),
            ShapeKind.Hull => shape.Hull!.BoundingRadius,
            _ => MathF.Sqrt((shape.Radius * shape.Radius) + (shape.HalfLength * shape.HalfLength)),
        };
        float widening = mode == DeformationMode.Planar ? 1f / style.MinSquash : 1f / MathF.Sqrt(style.MinSquash);
        return reach * MathF.Max(style.MaxStretch, widening);
    }

    public static RunReport Run(WorldSpec spec, int workers = 1, Action<CartoonWorld, int, IReadOnlyList<BodyId>>? afterStep = null, Action<CartoonWorld>? setup = null)
    {
        var report = new RunReport();
        var world = new CartoonWorld(new WorldDef { Gravity = spec.Gravity, Deformation = spec.Deformation, WorkerCount = workers });
        setup?.Invoke(world);
        var colliders = new List<ColliderId>();
        var kinematic = new List<(ColliderId Id, ColliderSpec Spec)>();
        foreach (ColliderSpec c in spec.Colliders)
        {
            ColliderId id = world.AddCollider(c.ToDef(spec.Offset));
            colliders.Add(id);
            if (c.Kinematic)
            {
                world.SetKinematicVelocity(id, c.LinearVelocity, c.AngularVelocity);
                kinematic.Add((id, c));
            }
        }

        var bodies = new List<BodyId>();
        var tracked = new Dictionary<BodyId, Track>();
        foreach (BodySpec b in spec.Bodies)
        {
            BodyId id = world.CreateBody(b.ToDef(spec.Offset));
            bodies.Add(id);
            tracked[id] = new Track(b.Style, b.Position.Z + spec.Offset.Z);
        }

        foreach (BodyId id in bodies)
        {
            NotePlacement(world, id, colliders, tracked[id]);
        }

        // A kinematic collider carries a body at its linear speed plus its turn at a lever of up to 10 m.
        float kinematicSpeed = 0f;
        foreach ((_, ColliderSpec c) in kinematic)
        {
            kinematicSpeed = MathF.Max(kinematicSpeed, c.LinearVelocity.Length() + (c.AngularVelocity.Length() * 10f));
        }

        int next = 0;
        bool conservative = spec.Conservative;
        var clocks = new Dictionary<BodyId, double>();
        for (int step = 0; step < spec.Steps.Length; step++)
        {
            // A call may move any body (a collider added onto it, gravity turned): the step after it is not held to continuity.
            bool called = false;
            while (next < spec.Actions.Length && spec.Actions[next].Step == step)
            {
                Apply(world, spec, spec.Actions[next++], bodies, colliders, tracked);
                called = true;
            }

            double before = world.Time;
            clocks.Clear();
            foreach (BodyId body in bodies)
            {
                clocks[body] = world.BodyClock(body);
            }

            world.Step(spec.Steps[step]);
            afterStep?.Invoke(world, step, bodies);
            report.Steps++;
            report.Events += world.Events.Length;
            CheckEvents(world, report, before, clocks);
            foreach (BodyId body in bodies)
            {
                CheckBody(world, spec, report, body, colliders, tracked[body], conservative);
                CheckRenderPose(world, report, body);
                CheckContinuity(world, spec, report, body, tracked[body], spec.Steps[step], kinematicSpeed, called);
            }
        }

        // A long step's leftovers are carried, never dropped: a few ordinary steps later nothing lags.
        for (int k = 0; k < 10; k++)
        {
            world.Step(1f / 60f);
        }

        foreach (BodyId body in bodies)
        {
            report.Check(Invariant.CatchesUp, !world.IsLagging(body), () => $"{body} still lags after the run");
        }

        return report;
    }

    private sealed class Track
    {
        public Track(CartoonStyle style, float z)
        {
            LowStretch = style.MinSquash;
            HighStretch = style.MaxStretch;
            Z = z;
        }

        public float LowStretch;
        public float HighStretch;
        public float Z;
        public double? Energy;

        /// <summary>The centre and speed after the last step, for <see cref="Invariant.PoseContinuity"/> (none before the first).</summary>
        public Vector3? Center;
        public float Speed;

        /// <summary>Placed overlapping a collider while touching another (it may not fit anywhere near): not held to the penetration bound until it is clear once.</summary>
        public bool Wedged;
    }

    /// <summary>
    /// True when a colliding or resting body lies between two surfaces that face each other closer than its width along
    /// them (a slot narrower than its squashed width, or than its own width at rest): the body does not give way to them,
    /// so one is penetrated (docs/reliability.md, "Known limits").
    /// </summary>
    private static bool Squeezed(CartoonWorld world, BodyId body, List<ColliderId> colliders)
    {
        Span<float> gaps = stackalloc float[16];
        Span<Vector3> normals = stackalloc Vector3[16];
        int count = 0;
        foreach (ColliderId c in colliders)
        {
            float d = world.SignedDistance(body, c, out Vector3 n);
            if (count < gaps.Length && d < 1f)
            {
                gaps[count] = d;
                normals[count++] = n;
            }
        }

        return Squeezed(gaps[..count], normals[..count]);
    }

    /// <summary>
    /// From the body's signed distances to the surfaces near it and their normals: true when two face each other (normals
    /// more than 120 degrees apart) and the body does not fit between them: it touches both (within 1 mm), or the push
    /// out of the one it penetrates, along that one's normal, would close the gap to the other (the gap is less than the
    /// penetration times the cosine between them), so its width along them exceeds the room.
    /// </summary>
    public static bool Squeezed(ReadOnlySpan<float> gaps, ReadOnlySpan<Vector3> normals)
    {
        for (int a = 0; a < gaps.Length; a++)
        {
            for (int b = a + 1; b < gaps.Length; b++)
            {
                float facing = -Vector3.Dot(normals[a], normals[b]);
                if (!(facing > 0.5f))
                {
                    continue;
                }

                float deeper = MathF.Min(gaps[a], gaps[b]);
                float other = MathF.Max(gaps[a], gaps[b]);
                if (other < 1e-3f + MathF.Max(0f, -deeper) * facing)
                {
                    return true;
                }
            }
        }

        return false;
    }

    /// <summary>Marks a body the run just placed (created, moved, restyled, or a collider added onto it) inside two or more colliders.</summary>
    private static void NotePlacement(CartoonWorld world, BodyId body, List<ColliderId> colliders, Track track)
    {
        int overlapped = 0;
        int touched = 0;
        foreach (ColliderId c in colliders)
        {
            float d = world.SignedDistance(body, c, out _);
            overlapped += d < -PenetrationTolerance ? 1 : 0;
            touched += d < 1e-3f ? 1 : 0;
        }

        // One convex collider can always be left along its separating normal: only a body among several (overlapped, or
        // overlapped and pressed against another, e.g. a collider added under a body lying against a ceiling) may not fit.
        track.Wedged |= overlapped >= 1 && touched >= 2;
    }

    private static void Apply(CartoonWorld world, WorldSpec spec, ActionSpec a, List<BodyId> bodies, List<ColliderId> colliders, Dictionary<BodyId, Track> tracked)
    {
        BodyId body = bodies.Count > 0 ? bodies[a.Target % bodies.Count] : default;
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
                tracked[body].Z = a.Vector.Z + spec.Offset.Z;
                NotePlacement(world, body, colliders, tracked[body]);
                break;
            case ActionKind.SetStyle when bodies.Count > 0:
                world.SetStyle(body, a.Style);
                tracked[body].LowStretch = MathF.Min(tracked[body].LowStretch, a.Style.MinSquash);
                tracked[body].HighStretch = MathF.Max(tracked[body].HighStretch, a.Style.MaxStretch);
                NotePlacement(world, body, colliders, tracked[body]);
                break;
            case ActionKind.SetGravity:
                world.Gravity = a.Vector;
                break;
            case ActionKind.CreateBody when a.Body is not null:
                BodyId created = world.CreateBody(a.Body.ToDef(spec.Offset));
                bodies.Add(created);
                tracked[created] = new Track(a.Body.Style, a.Body.Position.Z + spec.Offset.Z);
                NotePlacement(world, created, colliders, tracked[created]);
                break;
            case ActionKind.DestroyBody when bodies.Count > 1:
                world.DestroyBody(body);
                bodies.Remove(body);
                tracked.Remove(body);
                break;
            case ActionKind.AddCollider when a.Collider is not null:
                colliders.Add(world.AddCollider(a.Collider.ToDef(spec.Offset)));
                foreach (BodyId b in bodies)
                {
                    NotePlacement(world, b, colliders, tracked[b]);
                }

                break;
            case ActionKind.RemoveCollider:
                // Only colliders added by calls: the container stays whole.
                int removable = colliders.Count - spec.Colliders.Length;
                if (removable > 0)
                {
                    ColliderId victim = colliders[spec.Colliders.Length + (a.Target % removable)];
                    world.RemoveCollider(victim);
                    colliders.Remove(victim);
                }

                break;
        }
    }

    private static void CheckEvents(CartoonWorld world, RunReport report, double before, Dictionary<BodyId, double> clocks)
    {
        var last = new Dictionary<BodyId, double>();
        foreach (CartoonEvent e in world.Events)
        {
            // A body that lagged into the step continues from its own clock: its events start there.
            double from = clocks.TryGetValue(e.Body, out double clock) ? Math.Min(clock, before) : before;
            bool inside = e.Time >= from - 1e-9 && e.Time <= world.Time + 1e-9;
            bool ordered = !last.TryGetValue(e.Body, out double previous) || e.Time >= previous - 1e-12;
            report.Check(Invariant.EventOrder, inside && ordered, () => string.Create(CultureInfo.InvariantCulture, $"{e.Body} {e.Kind} at {e.Time} after {previous} (step [{before}, {world.Time}])"));
            last[e.Body] = e.Time;
        }
    }

    /// <summary>
    /// The render pose at the step's end is the body's pose exactly, and a free flight whose axis is held, from its last
    /// event (or its segment's start, or the step start) to the end, keeps the orientation the step ends with, bit for bit, as the step keeps it.
    /// </summary>
    private static void CheckRenderPose(CartoonWorld world, RunReport report, BodyId body)
    {
        BodyPose end = world.GetPose(body);
        BodyPose at = world.GetPose(body, world.Time);
        report.Check(Invariant.RenderPose, at.Center == end.Center && at.Orientation == end.Orientation && at.Stretch == end.Stretch && at.Mode == end.Mode,
            () => $"{body} GetPose(body, Time) {at.Center} {at.Orientation} s={at.Stretch} {at.Mode} against GetPose(body) {end.Center} {end.Orientation} s={end.Stretch} {end.Mode}");
        if (end.Mode != BodyMode.FreeSpace || world.IsLagging(body) || !world.HoldsAxis(body))
        {
            return;
        }

        // From its last event, or the start of its segment where that is later (a segment may start with no event of its
        // own: the push out of a collider a body is given before it is stepped); before that the pose is blended.
        double from = Math.Max(world.PreviousTime, world.FreeSegmentStart(body));
        foreach (CartoonEvent e in world.Events)
        {
            if (e.Body == body || e.OtherBody == body)
            {
                from = Math.Max(from, e.Time);
            }
        }

        for (int k = 0; k < 4; k++)
        {
            double t = from + ((world.Time - from) * k / 4.0);
            Quaternion q = world.GetPose(body, t).Orientation;
            report.Check(Invariant.RenderPose, q == end.Orientation,
                () => string.Create(CultureInfo.InvariantCulture, $"{body} (axis held) posed {q} at {t} against {end.Orientation} at the step's end {world.Time}"));
        }
    }

    /// <summary>The body's centre moved no farther in the step than <see cref="PoseJumpBound"/> allows (unless a call came before it).</summary>
    private static void CheckContinuity(CartoonWorld world, WorldSpec spec, RunReport report, BodyId body, Track track, float dt, float kinematicSpeed, bool called)
    {
        BodyMotion motion = world.GetMotion(body);
        float speed = motion.Velocity.Length();
        Vector3? previous = track.Center;
        float speedBefore = track.Speed;
        track.Center = motion.Center;
        track.Speed = speed;
        // (A body whose clock has not started has not moved.)
        if (previous is null || called || !(world.BodyClock(body) > 0))
        {
            return;
        }

        float jump = (motion.Center - previous.Value).Length();
        float reach = DeformedReach(world.GetShape(body), world.GetStyle(body), spec.Deformation);
        float allowed = PoseJumpBound(speedBefore, speed, kinematicSpeed, world.Gravity.Length(), dt, reach);
        report.Check(Invariant.PoseContinuity, !(jump > allowed),
            () => string.Create(CultureInfo.InvariantCulture, $"{body} {world.GetMode(body)} centre moved {jump} m in a {dt} s step (allowed {allowed}: speed {speedBefore} -> {speed}, reach {reach}) from {previous.Value} to {motion.Center} at t = {world.Time}"));
    }

    private static void CheckBody(CartoonWorld world, WorldSpec spec, RunReport report, BodyId body, List<ColliderId> colliders, Track track, bool conservative)
    {
        BodyPose pose = world.GetPose(body);
        BodyMotion motion = world.GetMotion(body);
        Double3 center = world.ExactCenter(body);
        bool finite = center.IsFinite() && float.IsFinite(pose.Stretch) && float.IsFinite(motion.Velocity.X + motion.Velocity.Y + motion.Velocity.Z) &&
            float.IsFinite(pose.Orientation.X + pose.Orientation.Y + pose.Orientation.Z + pose.Orientation.W);
        report.Check(Invariant.Finite, finite, () => $"{body} {pose.Center} {motion.Velocity} {pose.Orientation} s={pose.Stretch}");
        if (!finite)
        {
            return;
        }

        report.Check(Invariant.UnitOrientation, MathF.Abs(pose.Orientation.Length() - 1f) < 1e-4f, () => $"{body} |q| = {pose.Orientation.Length()}");
        CartoonStyle style = world.GetStyle(body);
        float low = MathF.Min(track.LowStretch, style.MinSquash);
        float high = MathF.Max(track.HighStretch, style.MaxStretch);
        report.Check(Invariant.StretchInRange, pose.Stretch >= low * (1f - 1e-4f) && pose.Stretch <= high * (1f + 1e-4f),
            () => $"{body} s = {pose.Stretch} outside [{low}, {high}] in {pose.Mode}");
        if (pose.Mode != BodyMode.Collision)
        {
            track.LowStretch = style.MinSquash;
            track.HighStretch = style.MaxStretch;
        }

        if (spec.Deformation == DeformationMode.Planar)
        {
            Vector3 z = Vector3.Transform(Vector3.UnitZ, pose.Orientation);
            report.Check(Invariant.Planar, center.Z == track.Z && motion.Velocity.Z == 0f && z.Z > 1f - 1e-4f,
                () => $"{body} z = {center.Z} (was {track.Z}), vz = {motion.Velocity.Z}, local z = {z}");
        }

        bool clear = true;
        // A colliding body whose squash does not give way, or one at rest between surfaces closer than its own width.
        bool squeezed = (pose.Mode is BodyMode.Collision or BodyMode.Rest) && Squeezed(world, body, colliders);
        report.Wedged += track.Wedged ? 1 : 0;
        report.Squeezed += squeezed && !track.Wedged ? 1 : 0;
        foreach (ColliderId collider in colliders)
        {
            float d = world.SignedDistance(body, collider, out Vector3 normal);
            clear &= d >= -PenetrationTolerance;
            if (track.Wedged || squeezed)
            {
                continue;
            }

            report.Check(Invariant.NoPenetration, d >= -PenetrationTolerance,
                () => string.Create(CultureInfo.InvariantCulture, $"{body} {pose.Mode} penetrates {collider} ({world.GetColliderKind(collider)}) by {-d} m, normal {normal}, at t = {world.Time}, centre {center}"));
        }

        if (clear && pose.Mode != BodyMode.Collision)
        {
            // Clear, and out of any collision begun while wedged (its contact point lay inside a collider).
            track.Wedged = false;
        }

        if (spec.Closed)
        {
            Vector3 local = (center - new Double3(spec.Offset)).ToVector3();
            Vector3 min = spec.ContainerMin - new Vector3(1e-3f);
            Vector3 max = spec.ContainerMax + new Vector3(1e-3f);
            bool inside = local.X >= min.X && local.X <= max.X && local.Y >= min.Y && local.Y <= max.Y &&
                (spec.Deformation == DeformationMode.Planar || (local.Z >= min.Z && local.Z <= max.Z));
            report.Check(Invariant.NoEscape, inside, () => $"{body} at {local} outside [{spec.ContainerMin}, {spec.ContainerMax}] at t = {world.Time}");
        }

        if (pose.Mode == BodyMode.Rest)
        {
            ColliderId support = world.SupportOf(body);
            bool supported = !support.IsNull && world.IsValid(support);
            Vector3 supportNormal = Vector3.Zero;
            float gap = supported ? world.SignedDistance(body, support, out supportNormal) : float.NaN;
            bool presses = Vector3.Dot(world.Gravity, supportNormal) < 0f;
            report.Check(Invariant.RestSupported, supported && gap <= 1e-3f && presses && pose.Stretch == 1f,
                () => $"{body} rests on {support} with gap {gap}, normal {supportNormal}, gravity {world.Gravity}, s = {pose.Stretch}");
        }

        // While its take-off lift holds a body off the plane it left, its centre is off its ballistic path by design (by
        // as much as its stretch grows toward the plane): energy is checked on the path itself.
        if (conservative && world.Gravity == spec.Gravity && (pose.Mode == BodyMode.FreeSpace || pose.Mode == BodyMode.Rest || pose.Mode == BodyMode.Slide) &&
            !world.IsLifted(body))
        {
            Vector3 local = (center - new Double3(spec.Offset)).ToVector3();
            double energy = 0.5 * motion.Velocity.LengthSquared() - Vector3.Dot(spec.Gravity, local);
            // A few per cent of the body's size: the centre's rise through a collision and its push out of pending surfaces.
            double slack = spec.Gravity.Length() * (0.05 * world.GetShape(body).Radius + 0.02 * MathF.Max(MathF.Max(world.GetShape(body).HalfExtents.X, world.GetShape(body).HalfLength), 0.05f)) + 1e-4 * Math.Abs(energy) + 1e-4;
            if (pose.Mode == BodyMode.Slide)
            {
                // A slide keeps the body's lowest point on the surface: as it slows and un-stretches it widens across its
                // axis, and on a slope that raises its centre by up to its bounding radius times (1 - 1/s_max).
                slack += spec.Gravity.Length() * CartoonSim.Geometry.ShapeSupport.BoundingRadius(world.GetShape(body)) * (1.0 - 1.0 / world.GetStyle(body).MaxStretch);
            }

            double? previous = track.Energy;
            report.Check(Invariant.Energy, previous is null || energy <= previous.Value + slack,
                () => string.Create(CultureInfo.InvariantCulture, $"{body} {pose.Mode} energy {energy} after {previous} (+{energy - previous}) at t = {world.Time}"));
            if (pose.Mode != BodyMode.Slide)
            {
                // (A slide's energy reads low by the lift its un-stretching has still to give: not a reference.)
                track.Energy = previous is null ? energy : Math.Min(previous.Value, energy);
            }
        }
    }

    /// <summary>A one-line summary of what a set of runs checked (for docs/reliability.md and the soak).</summary>
    public static string Summary(RunReport report, int worlds)
    {
        var s = new StringBuilder();
        s.Append(CultureInfo.InvariantCulture, $"{worlds} worlds, {report.Steps} steps, {report.Events} events");
        foreach (Invariant invariant in Enum.GetValues<Invariant>())
        {
            s.Append(CultureInfo.InvariantCulture, $"; {invariant} {report.Checks[(int)invariant]}");
        }

        s.Append(CultureInfo.InvariantCulture, $"; exempt from NoPenetration: wedged {report.Wedged}, squeezed {report.Squeezed} body-steps");
        s.Append(CultureInfo.InvariantCulture, $"; violations {report.Violations.Count}");
        return s.ToString();
    }
}
