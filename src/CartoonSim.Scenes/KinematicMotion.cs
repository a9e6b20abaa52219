using System;
using System.Collections.Generic;
using System.Numerics;

namespace CartoonSim.Scenes;

/// <summary>
/// A kinematic collider's scripted motion, as written in a scene file: either a constant linear and angular velocity
/// or timed waypoints. Immutable; the factories check what can be checked without the collider (finite values, speed
/// limits, increasing times); <see cref="SceneCollider.WithMotion"/> checks the rest (kinematic, half-spaces do not
/// turn, speed of each leg) and <see cref="SceneDef"/> the planar rules. <see cref="SceneInstance"/> plays it.
/// </summary>
public sealed class KinematicMotion : IEquatable<KinematicMotion>
{
    private readonly KinematicWaypoint[] _waypoints;

    private KinematicMotion(KinematicMotionKind kind, Vector3 linear, Vector3 angular, KinematicWaypoint[] waypoints)
    {
        Kind = kind;
        LinearVelocity = linear;
        AngularVelocity = angular;
        _waypoints = waypoints;
    }

    /// <summary>Velocity or waypoints.</summary>
    public KinematicMotionKind Kind { get; }

    /// <summary>Velocity motion: the linear velocity (m/s, world); zero for a path.</summary>
    public Vector3 LinearVelocity { get; }

    /// <summary>Velocity motion: the angular velocity (rad/s, world axis times rate, about the collider's position); zero for a path.</summary>
    public Vector3 AngularVelocity { get; }

    /// <summary>Path motion: the waypoints in time order; empty for a velocity motion.</summary>
    public IReadOnlyList<KinematicWaypoint> Waypoints => _waypoints;

    /// <summary>A constant velocity from time 0 on, kept until the game changes it.</summary>
    /// <param name="linear">Linear velocity (m/s), magnitude up to <see cref="CartoonWorld.MaxSpeed"/>.</param>
    /// <param name="angular">Angular velocity (rad/s, world axis times rate), magnitude up to <see cref="CartoonWorld.MaxAngularSpeed"/>.</param>
    /// <exception cref="ArgumentOutOfRangeException">A value is not finite or over its limit.</exception>
    public static KinematicMotion Velocity(Vector3 linear, Vector3 angular)
    {
        CheckMagnitude(linear, CartoonWorld.MaxSpeed, "m/s", nameof(linear));
        CheckMagnitude(angular, CartoonWorld.MaxAngularSpeed, "rad/s", nameof(angular));
        return new KinematicMotion(KinematicMotionKind.Velocity, linear, angular, []);
    }

    /// <summary>
    /// Timed waypoints. The collider's own pose is the path at time 0; it then moves to each waypoint in turn,
    /// straight and at constant speed and turn rate, and holds the last one.
    /// </summary>
    /// <param name="waypoints">At least one; times finite, &gt; 0 and strictly increasing; positions within <see cref="CartoonWorld.MaxCoordinate"/>; orientations unit quaternions (or null: keep the previous).</param>
    /// <exception cref="ArgumentException">A waypoint is invalid; the parameter name is its path, e.g. <c>waypoints[2].time</c>.</exception>
    public static KinematicMotion Path(ReadOnlySpan<KinematicWaypoint> waypoints)
    {
        if (waypoints.Length == 0)
        {
            throw new ArgumentException("waypoints must hold at least one waypoint.", nameof(waypoints));
        }

        double previous = 0.0;
        for (int i = 0; i < waypoints.Length; i++)
        {
            KinematicWaypoint w = waypoints[i];
            string name = $"waypoints[{i}]";
            if (!double.IsFinite(w.Time) || !(w.Time > previous))
            {
                string rule = i == 0
                    ? "time must be finite and > 0 (time 0 is the collider's own pose)"
                    : $"time must be finite and greater than the previous waypoint's ({previous.ToString(System.Globalization.CultureInfo.InvariantCulture)}): times increase strictly";
                throw new ArgumentOutOfRangeException($"{name}.time", w.Time, $"{rule}; got {w.Time.ToString(System.Globalization.CultureInfo.InvariantCulture)}.");
            }

            CheckPosition(w.Position, $"{name}.position");
            if (w.Orientation is Quaternion q)
            {
                Validate.UnitQuaternion(q, $"{name}.orientation");
            }

            previous = w.Time;
        }

        return new KinematicMotion(KinematicMotionKind.Path, Vector3.Zero, Vector3.Zero, waypoints.ToArray());
    }

    /// <summary>Where this motion puts a collider that starts at <paramref name="position"/> and <paramref name="orientation"/> at time 0, at world <paramref name="time"/> (&gt;= 0).</summary>
    public ColliderPose PoseAt(double time, Vector3 position, Quaternion orientation)
    {
        Quaternion start = Quaternion.Normalize(orientation);
        if (Kind == KinematicMotionKind.Velocity)
        {
            double t = Math.Max(0.0, time);
            var moved = new Vector3((float)(position.X + LinearVelocity.X * t), (float)(position.Y + LinearVelocity.Y * t), (float)(position.Z + LinearVelocity.Z * t));
            float rate = AngularVelocity.Length();
            Quaternion turned = rate > 0f ? Quaternion.Normalize(Quaternion.CreateFromAxisAngle(AngularVelocity / rate, (float)(rate * t)) * start) : start;
            return new ColliderPose(moved, turned);
        }

        var track = new WaypointTrack(this, position, start);
        int cursor = 0;
        track.Sample(time, ref cursor, out Vector3 p, out Quaternion r);
        return new ColliderPose(p, r);
    }

    /// <inheritdoc />
    public bool Equals(KinematicMotion? other) =>
        other is not null && Kind == other.Kind && LinearVelocity == other.LinearVelocity && AngularVelocity == other.AngularVelocity &&
        _waypoints.AsSpan().SequenceEqual(other._waypoints);

    /// <inheritdoc />
    public override bool Equals(object? obj) => Equals(obj as KinematicMotion);

    /// <inheritdoc />
    public override int GetHashCode() => HashCode.Combine(Kind, LinearVelocity, AngularVelocity, _waypoints.Length);

    internal static void CheckPosition(Vector3 p, string name)
    {
        Validate.Finite(p, name);
        const float max = CartoonWorld.MaxCoordinate;
        if (!(MathF.Abs(p.X) <= max && MathF.Abs(p.Y) <= max && MathF.Abs(p.Z) <= max))
        {
            throw new ArgumentOutOfRangeException(name, p, $"{name} must have every coordinate within +-{max} m; got {p}.");
        }
    }

    private static void CheckMagnitude(Vector3 v, float max, string unit, string name)
    {
        Validate.Finite(v, name);
        if (!(v.Length() <= max))
        {
            throw new ArgumentOutOfRangeException(name, v, $"{name} must have a magnitude of at most {max} {unit}; got {v.Length()}.");
        }
    }
}
