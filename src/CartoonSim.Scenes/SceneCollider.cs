using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;

namespace CartoonSim.Scenes;

/// <summary>
/// One static or kinematic collider of a scene, as written in a scene file: a half-space, an oriented box or a
/// convex hull. Immutable; validated by the factories. Values are kept as given (normals and quaternions are
/// normalised only when the world is created), so a scene writes back exactly what was read.
/// </summary>
public sealed class SceneCollider : IEquatable<SceneCollider>
{
    private readonly Vector3[] _points;

    private SceneCollider(ColliderKind kind, Vector3 position, Vector3 normal, Vector3 halfExtents, Quaternion orientation, Vector3[] points, bool isKinematic, int userTag)
    {
        Kind = kind;
        Position = position;
        Normal = normal;
        HalfExtents = halfExtents;
        Orientation = orientation;
        _points = points;
        IsKinematic = isKinematic;
        UserTag = userTag;
        Filter = CollisionFilter.Default;
    }

    private SceneCollider(SceneCollider source, KinematicMotion? motion, CollisionFilter filter)
        : this(source.Kind, source.Position, source.Normal, source.HalfExtents, source.Orientation, source._points, source.IsKinematic, source.UserTag)
    {
        Motion = motion;
        Filter = filter;
        Track = motion is { Kind: KinematicMotionKind.Path } ? new WaypointTrack(motion, Position, Orientation) : null;
    }

    /// <summary>Collider kind.</summary>
    public ColliderKind Kind { get; }

    /// <summary>Half-space: a point on the plane; box: the centre; hull: the position of the local origin (m).</summary>
    public Vector3 Position { get; }

    /// <summary>Half-space outward normal as given (non-zero; normalised by the world); zero for other kinds.</summary>
    public Vector3 Normal { get; }

    /// <summary>Box half extents (m); zero for other kinds.</summary>
    public Vector3 HalfExtents { get; }

    /// <summary>Box and hull orientation; identity for half-spaces.</summary>
    public Quaternion Orientation { get; }

    /// <summary>Hull points (local, m); empty for other kinds.</summary>
    public IReadOnlyList<Vector3> Points => _points;

    /// <summary>True for a collider the game moves (<see cref="CartoonWorld.MoveKinematic(ColliderId, System.Numerics.Vector3)"/>).</summary>
    public bool IsKinematic { get; }

    /// <summary>The game's tag for the collider.</summary>
    public int UserTag { get; }

    /// <summary>The scripted motion of a kinematic collider (played by <see cref="SceneInstance"/>), or null when the game moves it or it is static.</summary>
    public KinematicMotion? Motion { get; }

    /// <summary>Which bodies the collider touches (default <see cref="CollisionFilter.Default"/>: every body).</summary>
    public CollisionFilter Filter { get; }

    /// <summary>The path motion resolved against this collider's pose (null unless <see cref="Motion"/> is a path).</summary>
    internal WaypointTrack? Track { get; }

    /// <summary>A half-space through <paramref name="point"/> whose solid lies against <paramref name="normal"/>.</summary>
    public static SceneCollider HalfSpace(Vector3 normal, Vector3 point, bool isKinematic = false, int userTag = 0)
    {
        _ = ColliderDef.HalfSpace(normal, point);
        return new SceneCollider(ColliderKind.HalfSpace, point, normal, Vector3.Zero, Quaternion.Identity, [], isKinematic, userTag);
    }

    /// <summary>An axis-aligned box.</summary>
    public static SceneCollider Box(Vector3 center, Vector3 halfExtents, bool isKinematic = false, int userTag = 0) =>
        Box(center, halfExtents, Quaternion.Identity, isKinematic, userTag);

    /// <summary>An oriented box.</summary>
    public static SceneCollider Box(Vector3 center, Vector3 halfExtents, Quaternion orientation, bool isKinematic = false, int userTag = 0)
    {
        _ = ColliderDef.Box(center, halfExtents, orientation);
        return new SceneCollider(ColliderKind.Box, center, Vector3.Zero, halfExtents, orientation, [], isKinematic, userTag);
    }

    /// <summary>The convex hull of at least 4 local points, placed at <paramref name="position"/> (degenerate point sets are detected when the hull is built).</summary>
    public static SceneCollider Hull(ReadOnlySpan<Vector3> points, Vector3 position, Quaternion orientation, bool isKinematic = false, int userTag = 0)
    {
        SceneShape.ValidateHullPoints(points, nameof(points));
        Validate.Finite(position, nameof(position));
        Validate.UnitQuaternion(orientation, nameof(orientation));
        return new SceneCollider(ColliderKind.Hull, position, Vector3.Zero, Vector3.Zero, orientation, points.ToArray(), isKinematic, userTag);
    }

    /// <summary>
    /// A copy that follows <paramref name="motion"/> (null: none). The collider must be kinematic; a half-space may move
    /// but not turn (zero angular velocity, no waypoint orientation); every leg of a path must stay within
    /// <see cref="CartoonWorld.MaxSpeed"/> and <see cref="CartoonWorld.MaxAngularSpeed"/>. Planar rules are checked by <see cref="SceneDef"/>.
    /// </summary>
    /// <exception cref="ArgumentException">The motion does not fit this collider; the parameter name is its path (e.g. <c>motion.angular</c>, <c>motion.waypoints[1]</c>).</exception>
    public SceneCollider WithMotion(KinematicMotion? motion)
    {
        if (motion is not null)
        {
            CheckMotion(motion);
        }

        return new SceneCollider(this, motion, Filter);
    }

    /// <summary>A copy with a different collision filter.</summary>
    public SceneCollider WithFilter(CollisionFilter filter) => new(this, Motion, filter);

    /// <summary>Where the collider is at world <paramref name="time"/> in a world built from the scene: its script's pose, or its own pose when it has none.</summary>
    public ColliderPose PoseAt(double time)
    {
        if (Track is WaypointTrack track)
        {
            int cursor = 0;
            track.Sample(time, ref cursor, out Vector3 p, out Quaternion q);
            return new ColliderPose(p, q);
        }

        return Motion is KinematicMotion m ? m.PoseAt(time, Position, Orientation) : new ColliderPose(Position, Quaternion.Normalize(Orientation));
    }

    /// <summary>The core def; builds the hull for hull colliders.</summary>
    /// <exception cref="ArgumentException">The hull points are degenerate.</exception>
    public ColliderDef ToColliderDef()
    {
        ColliderDef def = Kind switch
        {
            ColliderKind.HalfSpace => ColliderDef.HalfSpace(Normal, Position),
            ColliderKind.Box => ColliderDef.Box(Position, HalfExtents, Orientation),
            _ => ColliderDef.ConvexHull(_points, Position, Orientation),
        };
        def.IsKinematic = IsKinematic;
        def.UserTag = UserTag;
        def.Filter = Filter;
        return def;
    }

    /// <inheritdoc />
    public bool Equals(SceneCollider? other) =>
        other is not null && Kind == other.Kind && Position == other.Position && Normal == other.Normal &&
        HalfExtents == other.HalfExtents && Orientation == other.Orientation && IsKinematic == other.IsKinematic &&
        UserTag == other.UserTag && _points.AsSpan().SequenceEqual(other._points) && Equals(Motion, other.Motion) && Filter == other.Filter;

    /// <inheritdoc />
    public override bool Equals(object? obj) => Equals(obj as SceneCollider);

    /// <inheritdoc />
    public override int GetHashCode() => HashCode.Combine(Kind, Position, Normal, HalfExtents, Orientation, IsKinematic, UserTag, Filter);

    private void CheckMotion(KinematicMotion motion)
    {
        if (!IsKinematic)
        {
            throw new ArgumentException("motion needs a kinematic collider (kinematic: true): a static collider never moves.", "motion");
        }

        bool halfSpace = Kind == ColliderKind.HalfSpace;
        if (motion.Kind == KinematicMotionKind.Velocity)
        {
            if (halfSpace && motion.AngularVelocity != Vector3.Zero)
            {
                throw new ArgumentException($"angular must be [0, 0, 0] for a half-space (half-spaces move but do not turn); got {motion.AngularVelocity}.", "motion.angular");
            }

            return;
        }

        var track = new WaypointTrack(motion, Position, Orientation);
        for (int k = 1; k < track.Count; k++)
        {
            string name = $"motion.waypoints[{k - 1}]";
            if (halfSpace && motion.Waypoints[k - 1].Orientation is not null)
            {
                throw new ArgumentException("orientation is not allowed for a half-space (half-spaces move but do not turn); leave it out.", name + ".orientation");
            }

            var (t0, p0, q0) = track.Knot(k - 1);
            var (t1, p1, q1) = track.Knot(k);
            double dt = t1 - t0;
            double speed = Vector3.Distance(p0, p1) / dt;
            float dot = MathF.Min(1f, MathF.Abs(Quaternion.Dot(q0, q1)));
            double rate = 2.0 * Math.Acos(dot) / dt;
            if (!(speed <= CartoonWorld.MaxSpeed) || !(rate <= CartoonWorld.MaxAngularSpeed))
            {
                throw new ArgumentOutOfRangeException(name, motion.Waypoints[k - 1].Time,
                    $"the leg to this waypoint moves at {speed:G4} m/s and turns at {rate:G4} rad/s; the limits are {CartoonWorld.MaxSpeed} m/s and {CartoonWorld.MaxAngularSpeed} rad/s (give it more time).");
            }
        }
    }
}
