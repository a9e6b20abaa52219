using System.Numerics;
using CartoonSim.Model;

namespace CartoonSim.World;

/// <summary>The collision component: the interpolation of the running collision and the pose it started from.</summary>
internal struct CollisionState
{
    public CollisionInterpolation Interpolation;

    /// <summary>World time of impact.</summary>
    public double StartTime;

    /// <summary>Contact point at impact (m).</summary>
    public Vector3 Point;

    /// <summary>Unit contact normal, away from the collider.</summary>
    public Vector3 Normal;

    /// <summary>Centre at impact.</summary>
    public Vector3 CenterAtImpact;

    /// <summary>Orientation at impact.</summary>
    public Quaternion OrientationAtImpact;

    /// <summary>Unit axis of the squash turn (principal axis from +v_in onto the normal line).</summary>
    public Vector3 SquashTurnAxis;

    /// <summary>Angle of the squash turn (rad).</summary>
    public float SquashTurnAngle;

    /// <summary>Unit axis of the stretch turn (from the normal line onto -v_out).</summary>
    public Vector3 StretchTurnAxis;

    /// <summary>Angle of the stretch turn (rad).</summary>
    public float StretchTurnAngle;

    /// <summary>The body-local point that touched at impact: it sticks to the contact point (no sliding).</summary>
    public Vector3 LocalContact;

    /// <summary>Forward sign after the collision (switched at impact).</summary>
    public float ForwardSignOut;

    /// <summary>The collider hit.</summary>
    public ColliderId Collider;

    /// <summary>The collider's velocity at impact (kinematic colliders carry the body with them).</summary>
    public Vector3 ColliderVelocity;

    /// <summary>Upper bound on the speed of any point of the body during this collision (m/s).</summary>
    public float PointSpeed;

    /// <summary>True once <see cref="PointSpeed"/> has been tightened from the analytic bound by sampling the collision.</summary>
    public bool PointSpeedMeasured;

    /// <summary>True once the max-squash event has been reported.</summary>
    public bool MaxSquashReported;
}
