using System;
using System.Numerics;
using CartoonSim.Geometry;

namespace CartoonSim.World;

/// <summary>What a contact is attached to.</summary>
internal enum SurfaceKind : byte
{
    /// <summary>Nothing (a null surface).</summary>
    None = 0,
    /// <summary>A collider: the contact follows the collider's actual motion (translation and rotation).</summary>
    Collider = 1,
    /// <summary>A frame moving at a constant velocity without turning (another body's contact, or a removed collider).</summary>
    Frame = 2,
    /// <summary>
    /// Another cartoon body that supports a resting one: the anchor is a material point of that body, carried by its
    /// pose (centre, turn and squash) at any time, so a body resting on a body is carried by it.
    /// </summary>
    Body = 3,
}

/// <summary>
/// A contact's frame: a material point of the surface (the anchor, where it was at <see cref="ReferenceTime"/>) and how it
/// moves since. A collision, a pending contact, a resting support and a take-off plane all live in such a frame, so a
/// kinematic collider that speeds up, stops or turns carries whatever touches it with its actual motion.
/// </summary>
internal struct Surface
{
    public SurfaceKind Kind;

    /// <summary>The collider (for <see cref="SurfaceKind.Collider"/>), or the other body (for a body contact frame).</summary>
    public int Index;
    public int Generation;

    /// <summary>True when <see cref="Index"/> names a body rather than a collider.</summary>
    public bool IsBody;

    /// <summary>The anchor: a material point of the surface at <see cref="ReferenceTime"/>.</summary>
    public Double3 Anchor;
    public double ReferenceTime;

    /// <summary>The collider's pose at <see cref="ReferenceTime"/> (collider surfaces; for a body surface, the supporting body's centre and orientation).</summary>
    public Double3 ColliderPosition;
    public Quaternion ColliderOrientation;

    /// <summary>For <see cref="SurfaceKind.Body"/>: the anchor in the supporting body's own frame (undeformed and unturned, about its centre).</summary>
    public Vector3 BodyPoint;

    /// <summary>
    /// For <see cref="SurfaceKind.Body"/> with a contact plane: the plane's normal at <see cref="ReferenceTime"/> (world,
    /// <see cref="ReferenceNormal"/>) and as a normal of the supporting body's rest shape (<see cref="BodyNormal"/>, not
    /// unit), so the frame turns with the body's surface there as its squash changes; zero without a plane.
    /// </summary>
    public Vector3 ReferenceNormal;
    public Vector3 BodyNormal;

    /// <summary>Velocity of a <see cref="SurfaceKind.Frame"/> surface.</summary>
    public Vector3 FrameVelocity;

    /// <summary>
    /// Acceleration of a <see cref="SurfaceKind.Frame"/> surface until <see cref="FrameFallTime"/> after the reference
    /// time (the plane of two free bodies' contact falls with their centre of mass), constant velocity after.
    /// </summary>
    public Vector3 FrameAcceleration;

    /// <summary>How long after the reference time <see cref="FrameAcceleration"/> acts (s).</summary>
    public float FrameFallTime;

    /// <summary>Constant rotation of a <see cref="SurfaceKind.Frame"/> surface relative to the reference (a removed collider keeps the turn it had).</summary>
    public Quaternion FrameRotation;

    public readonly bool IsNull => Kind == SurfaceKind.None;

    /// <summary>A frame at <paramref name="anchor"/> moving at <paramref name="velocity"/> from <paramref name="time"/>.</summary>
    public static Surface Moving(Double3 anchor, Vector3 velocity, double time) =>
        new() { Kind = SurfaceKind.Frame, Index = -1, Anchor = anchor, FrameVelocity = velocity, ReferenceTime = time, ColliderOrientation = Quaternion.Identity, FrameRotation = Quaternion.Identity };
}

/// <summary>A surface frame evaluated at one instant: where the anchor is, how the surface has turned, and how it moves.</summary>
internal struct SurfaceFrame
{
    /// <summary>Where the anchor material point is now.</summary>
    public Double3 Origin;

    /// <summary>The surface's rotation since the reference time.</summary>
    public Quaternion Rotation;

    /// <summary>Linear velocity of the surface's reference point (collider centre, or the frame).</summary>
    public Vector3 Velocity;

    /// <summary>Angular velocity (rad/s, world).</summary>
    public Vector3 AngularVelocity;

    /// <summary>Offset from the anchor to the point the angular velocity turns about (the collider centre).</summary>
    public Vector3 PivotOffset;

    /// <summary>True when the frame has not turned (every mapping is a translation).</summary>
    public bool Unrotated;

    /// <summary>Maps an offset given in the frame at the reference time to the world now.</summary>
    public readonly Vector3 Rotate(Vector3 v) => Unrotated ? v : Vector3.Transform(v, Rotation);

    /// <summary>Maps a world offset now back to the frame at the reference time.</summary>
    public readonly Vector3 Unrotate(Vector3 v) => Unrotated ? v : Vector3.Transform(v, Quaternion.Conjugate(Rotation));

    /// <summary>Velocity of the surface's material point at <paramref name="offset"/> from the anchor (world).</summary>
    public readonly Vector3 PointVelocity(Vector3 offset) =>
        AngularVelocity == Vector3.Zero ? Velocity : Velocity + Vector3.Cross(AngularVelocity, offset - PivotOffset);

    /// <summary>The frame of something that does not move.</summary>
    public static SurfaceFrame Fixed(Double3 origin) => new() { Origin = origin, Rotation = Quaternion.Identity, Unrotated = true };
}
