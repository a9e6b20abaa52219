using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.Shapes;

namespace CartoonSim.World;

/// <summary>One static or kinematic collider: its shape, its pose at the start of the step and its velocity over the step.</summary>
internal struct ColliderState
{
    public ColliderKind Kind;
    public bool IsKinematic;
    public bool HasTarget;

    /// <summary>Pose at the start of the current step (half-space: a point on the plane).</summary>
    public Vector3 Position;
    public Quaternion Orientation;

    /// <summary>Half-space outward normal.</summary>
    public Vector3 Normal;
    public Vector3 HalfExtents;
    public ConvexHull? Hull;

    /// <summary>Box or hull as a rest shape for the narrow phase (unused for half-spaces).</summary>
    public ShapeDef Shape;

    /// <summary>Linear velocity over the current step (kinematic only; zero for static).</summary>
    public Vector3 Velocity;

    /// <summary>Where the game asked a kinematic collider to be at the end of the step.</summary>
    public Vector3 TargetPosition;

    /// <summary>Tight world bounds at the start of the step, covering a kinematic collider's travel over it (not for half-spaces).</summary>
    public Aabb Bounds;

    /// <summary>Broadphase proxy (-1 for half-spaces, which are always tested).</summary>
    public int Proxy;
    public int UserTag;
}
