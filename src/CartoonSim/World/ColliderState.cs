using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;

namespace CartoonSim.World;

/// <summary>How a kinematic collider is moved: not at all, to a target by the end of the next step, or at a set velocity.</summary>
internal enum KinematicDrive : byte
{
    None = 0,
    Target = 1,
    Velocity = 2,
}

/// <summary>
/// One static or kinematic collider. Its pose is kept at the start of the current step (absolute position in double);
/// over the step it moves with constant linear and angular velocity, so its pose at any time inside the step is
/// <c>P(u) = Position + v u</c>, <c>Q(u) = exp(w u) Orientation</c>. Blittable (the shape lives beside it).
/// </summary>
internal struct ColliderState
{
    public ColliderKind Kind;
    public bool IsKinematic;
    public KinematicDrive Drive;

    /// <summary>Pose at the start of the current step (half-space: a point on the plane).</summary>
    public Double3 Position;
    public Quaternion Orientation;

    /// <summary>Pose at the start of the previous step (render interpolation of the last step).</summary>
    public Double3 PreviousPosition;
    public Quaternion PreviousOrientation;

    /// <summary>Half-space outward normal (half-spaces never rotate).</summary>
    public Vector3 Normal;

    /// <summary>Largest distance of a point of a box or hull from <see cref="Position"/> (0 for half-spaces).</summary>
    public float BoundingRadius;

    /// <summary>Velocities over the current step (zero for static colliders).</summary>
    public Vector3 LinearVelocity;
    public Vector3 AngularVelocity;

    /// <summary>Velocities over the previous step (a support that brakes harder than gravity lets a resting body go).</summary>
    public Vector3 PreviousLinearVelocity;

    /// <summary>Where a target-driven collider must be at the end of the next step.</summary>
    public Double3 TargetPosition;
    public Quaternion TargetOrientation;

    /// <summary>Velocities of a velocity-driven collider (kept until changed).</summary>
    public Vector3 DriveLinearVelocity;
    public Vector3 DriveAngularVelocity;

    /// <summary>Tight world bounds covering the collider's sweep over the current step (not for half-spaces).</summary>
    public Aabb Bounds;

    /// <summary>Broadphase proxy (-1 for half-spaces, which are always tested).</summary>
    public int Proxy;
    public int UserTag;
    public CollisionFilter Filter;

    /// <summary>True when the collider moves or turns during the current step.</summary>
    public readonly bool IsMoving => LinearVelocity != Vector3.Zero || AngularVelocity != Vector3.Zero;
}
