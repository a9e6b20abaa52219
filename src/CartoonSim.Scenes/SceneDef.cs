using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Colliders;

namespace CartoonSim.Scenes;

/// <summary>
/// A complete scene: world settings, bodies and colliders, in order. Immutable and validated on creation (including
/// the planar-deformation rules the world would otherwise reject), so <see cref="CreateWorld()"/> cannot fail halfway.
/// Read one with <see cref="SceneReader"/>, write one with <see cref="SceneWriter"/>, build common ones with <see cref="SceneLibrary"/>.
/// </summary>
public sealed class SceneDef : IEquatable<SceneDef>
{
    private readonly SceneBody[] _bodies;
    private readonly SceneCollider[] _colliders;

    /// <summary>Creates a scene, validating it as a whole.</summary>
    /// <param name="name">Scene name (free text).</param>
    /// <param name="gravity">Gravity (m/s^2), finite.</param>
    /// <param name="deformation">3D volume or 2D (XY plane) area-preserving deformation.</param>
    /// <param name="bodies">Bodies, in creation order.</param>
    /// <param name="colliders">Colliders, in creation order.</param>
    /// <exception cref="ArgumentException">A value is invalid; the parameter name is the scene-file path (e.g. <c>bodies[2].velocity</c>).</exception>
    public SceneDef(string name, Vector3 gravity, DeformationMode deformation, IEnumerable<SceneBody> bodies, IEnumerable<SceneCollider> colliders)
        : this(name, gravity, deformation, bodies, colliders, bodyContacts: false)
    {
    }

    /// <summary>Creates a scene whose bodies also collide with each other when <paramref name="bodyContacts"/> is true.</summary>
    /// <param name="name">Scene name (free text).</param>
    /// <param name="gravity">Gravity (m/s^2), finite.</param>
    /// <param name="deformation">3D volume or 2D (XY plane) area-preserving deformation.</param>
    /// <param name="bodies">Bodies, in creation order.</param>
    /// <param name="colliders">Colliders, in creation order.</param>
    /// <param name="bodyContacts">The world's <see cref="WorldDef.BodyContacts"/> (the scene file's <c>bodyContacts</c>).</param>
    /// <exception cref="ArgumentException">A value is invalid; the parameter name is the scene-file path (e.g. <c>bodies[2].velocity</c>).</exception>
    public SceneDef(string name, Vector3 gravity, DeformationMode deformation, IEnumerable<SceneBody> bodies, IEnumerable<SceneCollider> colliders, bool bodyContacts)
    {
        ArgumentNullException.ThrowIfNull(name);
        ArgumentNullException.ThrowIfNull(bodies);
        ArgumentNullException.ThrowIfNull(colliders);
        ThrowIfLoneSurrogate(name, nameof(name));
        Validate.Finite(gravity, nameof(gravity));
        if (deformation != DeformationMode.Volume && deformation != DeformationMode.Planar)
        {
            throw new ArgumentOutOfRangeException(nameof(deformation), deformation, "deformation must be volume or planar.");
        }

        _bodies = [.. bodies];
        _colliders = [.. colliders];
        for (int i = 0; i < _bodies.Length; i++)
        {
            if (_bodies[i] is null)
            {
                throw new ArgumentNullException($"bodies[{i}]");
            }
        }

        for (int i = 0; i < _colliders.Length; i++)
        {
            if (_colliders[i] is null)
            {
                throw new ArgumentNullException($"colliders[{i}]");
            }
        }

        if (deformation == DeformationMode.Planar)
        {
            ValidatePlanar(gravity, _bodies);
            ValidatePlanar(_colliders);
        }

        Name = name;
        Gravity = gravity;
        Deformation = deformation;
        BodyContacts = bodyContacts;
    }

    /// <summary>Scene name.</summary>
    public string Name { get; }

    /// <summary>Gravity (m/s^2).</summary>
    public Vector3 Gravity { get; }

    /// <summary>How stretch maps to scale.</summary>
    public DeformationMode Deformation { get; }

    /// <summary>
    /// Whether the scene's bodies collide with each other (<see cref="WorldDef.BodyContacts"/>, an opt-in preview);
    /// false (the default) lets them meet colliders only.
    /// </summary>
    public bool BodyContacts { get; }

    /// <summary>Bodies, in creation order.</summary>
    public IReadOnlyList<SceneBody> Bodies => _bodies;

    /// <summary>Colliders, in creation order.</summary>
    public IReadOnlyList<SceneCollider> Colliders => _colliders;

    /// <summary>This scene with <see cref="BodyContacts"/> set to <paramref name="on"/> (same name, settings, bodies and colliders).</summary>
    public SceneDef WithBodyContacts(bool on) => on == BodyContacts ? this : new SceneDef(Name, Gravity, Deformation, _bodies, _colliders, on);

    /// <summary>
    /// Builds every body and collider def first (hulls included), then a world holding them, with capacities sized to
    /// the scene. Ids are returned in scene order.
    /// </summary>
    /// <exception cref="ArgumentException">A hull's points are degenerate (parameter name is its scene path); no world is created.</exception>
    public SceneInstance CreateWorld() => CreateWorld(workerCount: 1);

    /// <summary>Builds the world with <paramref name="workerCount"/> threads per step (see <see cref="WorldDef.WorkerCount"/>).</summary>
    public SceneInstance CreateWorld(int workerCount)
    {
        var bodyDefs = new BodyDef[_bodies.Length];
        for (int i = 0; i < bodyDefs.Length; i++)
        {
            bodyDefs[i] = Rethrow(() => _bodies[i].ToBodyDef(), $"bodies[{i}].shape");
        }

        var colliderDefs = new ColliderDef[_colliders.Length];
        for (int i = 0; i < colliderDefs.Length; i++)
        {
            colliderDefs[i] = Rethrow(() => _colliders[i].ToColliderDef(), $"colliders[{i}]");
        }

        var world = new CartoonWorld(new WorldDef
        {
            Gravity = Gravity,
            Deformation = Deformation,
            BodyCapacity = Math.Max(1, bodyDefs.Length),
            ColliderCapacity = Math.Max(1, colliderDefs.Length),
            EventCapacity = Math.Max(256, 4 * bodyDefs.Length),
            WorkerCount = workerCount,
            BodyContacts = BodyContacts,
        });
        var bodyIds = new BodyId[bodyDefs.Length];
        for (int i = 0; i < bodyDefs.Length; i++)
        {
            bodyIds[i] = world.CreateBody(bodyDefs[i]);
        }

        var colliderIds = new ColliderId[colliderDefs.Length];
        for (int i = 0; i < colliderDefs.Length; i++)
        {
            colliderIds[i] = world.AddCollider(colliderDefs[i]);
            if (_colliders[i].Motion is { Kind: KinematicMotionKind.Velocity } motion)
            {
                world.SetKinematicVelocity(colliderIds[i], motion.LinearVelocity, motion.AngularVelocity);
            }
        }

        return new SceneInstance(this, world, bodyIds, colliderIds);
    }

    /// <inheritdoc />
    public bool Equals(SceneDef? other) =>
        other is not null && Name == other.Name && Gravity == other.Gravity && Deformation == other.Deformation && BodyContacts == other.BodyContacts &&
        _bodies.AsSpan().SequenceEqual(other._bodies) && _colliders.AsSpan().SequenceEqual(other._colliders);

    /// <inheritdoc />
    public override bool Equals(object? obj) => Equals(obj as SceneDef);

    /// <inheritdoc />
    public override int GetHashCode() => HashCode.Combine(Name, Gravity, Deformation, BodyContacts, _bodies.Length, _colliders.Length);

    /// <inheritdoc />
    public override string ToString() => $"Scene '{Name}' ({_bodies.Length} bodies, {_colliders.Length} colliders)";

    private static void ValidatePlanar(Vector3 gravity, SceneBody[] bodies)
    {
        if (gravity.Z != 0f)
        {
            throw new ArgumentOutOfRangeException(nameof(gravity), gravity, "gravity must have z = 0 for planar deformation.");
        }

        for (int i = 0; i < bodies.Length; i++)
        {
            if (bodies[i].Velocity.Z != 0f)
            {
                throw new ArgumentOutOfRangeException($"bodies[{i}].velocity", bodies[i].Velocity, "velocity must have z = 0 for planar deformation (bodies move in the XY plane).");
            }

            // Same test as the world: the body's local z must stay world z.
            Vector3 z = Vector3.Transform(Vector3.UnitZ, Quaternion.Normalize(bodies[i].Orientation));
            if (z.Z < 0.999f)
            {
                throw new ArgumentOutOfRangeException($"bodies[{i}].orientation", bodies[i].Orientation, "orientation must be a rotation about z for planar deformation.");
            }
        }
    }

    /// <summary>Kinematic scripts of a planar scene move in the XY plane and turn about z; half-spaces stand upright.</summary>
    private static void ValidatePlanar(SceneCollider[] colliders)
    {
        for (int i = 0; i < colliders.Length; i++)
        {
            SceneCollider c = colliders[i];
            string path = $"colliders[{i}]";
            if (c.Kind == ColliderKind.HalfSpace && c.Normal.Z != 0f)
            {
                throw new ArgumentOutOfRangeException($"{path}.normal", c.Normal, "normal must have z = 0 for planar deformation (a tilted plane would push bodies out of the XY plane).");
            }

            if (c.Motion is not KinematicMotion motion)
            {
                continue;
            }

            if (motion.Kind == KinematicMotionKind.Velocity)
            {
                if (motion.LinearVelocity.Z != 0f)
                {
                    throw new ArgumentOutOfRangeException($"{path}.motion.linear", motion.LinearVelocity, "linear must have z = 0 for planar deformation (colliders move in the XY plane).");
                }

                if (motion.AngularVelocity.X != 0f || motion.AngularVelocity.Y != 0f)
                {
                    throw new ArgumentOutOfRangeException($"{path}.motion.angular", motion.AngularVelocity, "angular must have x = y = 0 for planar deformation (colliders turn about z).");
                }

                continue;
            }

            Quaternion start = Quaternion.Normalize(c.Orientation);
            WaypointTrack track = c.Track!;
            for (int k = 1; k < track.Count; k++)
            {
                string name = $"{path}.motion.waypoints[{k - 1}]";
                var (_, position, orientation) = track.Knot(k);
                if (position.Z != c.Position.Z)
                {
                    throw new ArgumentOutOfRangeException($"{name}.position", position, $"position must keep the collider's z ({c.Position.Z}) for planar deformation (colliders move in the XY plane).");
                }

                // The turn from the start pose, in the world frame, must be about z.
                Quaternion turn = Quaternion.Normalize(orientation * Quaternion.Conjugate(start));
                if (MathF.Abs(turn.X) > PlanarTurnTolerance || MathF.Abs(turn.Y) > PlanarTurnTolerance)
                {
                    throw new ArgumentOutOfRangeException($"{name}.orientation", orientation, "orientation must differ from the collider's by a rotation about z for planar deformation.");
                }
            }
        }
    }

    /// <summary>Largest x or y component of a planar collider's turn quaternion (about 0.01 degrees off the z axis).</summary>
    private const float PlanarTurnTolerance = 1e-4f;

    private static void ThrowIfLoneSurrogate(string text, string name)
    {
        for (int i = 0; i < text.Length; i++)
        {
            if (char.IsHighSurrogate(text[i]) && i + 1 < text.Length && char.IsLowSurrogate(text[i + 1]))
            {
                i++;
            }
            else if (char.IsSurrogate(text[i]))
            {
                throw new ArgumentException($"{name} must be valid UTF-16 text; it has a lone surrogate U+{(int)text[i]:X4} at index {i}.", name);
            }
        }
    }

    private static T Rethrow<T>(Func<T> build, string path)
    {
        try
        {
            return build();
        }
        catch (ArgumentException ex)
        {
            throw new ArgumentException($"{path}: {ex.Message}", path, ex);
        }
    }
}
