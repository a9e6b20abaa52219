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
        return def;
    }

    /// <inheritdoc />
    public bool Equals(SceneCollider? other) =>
        other is not null && Kind == other.Kind && Position == other.Position && Normal == other.Normal &&
        HalfExtents == other.HalfExtents && Orientation == other.Orientation && IsKinematic == other.IsKinematic &&
        UserTag == other.UserTag && _points.AsSpan().SequenceEqual(other._points);

    /// <inheritdoc />
    public override bool Equals(object? obj) => Equals(obj as SceneCollider);

    /// <inheritdoc />
    public override int GetHashCode() => HashCode.Combine(Kind, Position, Normal, HalfExtents, Orientation, IsKinematic, UserTag);
}
