using System.Numerics;
using CartoonSim.Model;

namespace CartoonSim.World;

/// <summary>
/// The collision component (paper §3.4): the interpolation of the running collision and the pose it started from,
/// in the frame of the surface it touches (<see cref="Surface"/>, anchored at the contact point). Every vector is given
/// in that frame as it was at impact.
/// </summary>
internal struct CollisionState
{
    public CollisionInterpolation Interpolation;

    /// <summary>World time of impact.</summary>
    public double StartTime;

    /// <summary>How long the body stays in collision mode (s): the interpolation's t_out, or longer when the turn needs it.</summary>
    public float Duration;

    /// <summary>How long the squash turn takes (s): t_mid, scaled with <see cref="Duration"/> when the turn is spread.</summary>
    public float TurnMid;

    /// <summary>The surface touched; its anchor is the contact point.</summary>
    public Surface Surface;

    /// <summary>Unit contact normal, away from the surface.</summary>
    public Vector3 Normal;

    /// <summary>Centre at impact minus the contact point.</summary>
    public Vector3 CenterOffset;

    /// <summary>Orientation at impact.</summary>
    public Quaternion OrientationAtImpact;

    /// <summary>Unit axis and angle of the squash turn (principal axis from +v_in onto the normal line).</summary>
    public Vector3 SquashTurnAxis;
    public float SquashTurnAngle;

    /// <summary>Unit axis and angle of the stretch turn (from the normal line onto -v_out).</summary>
    public Vector3 StretchTurnAxis;
    public float StretchTurnAngle;

    /// <summary>The body-local point that touched at impact: it sticks to the contact point (no sliding).</summary>
    public Vector3 LocalContact;

    /// <summary>Forward sign after the collision (switched at impact).</summary>
    public float ForwardSignOut;

    /// <summary>Velocity relative to the surface at impact (frame at impact).</summary>
    public Vector3 VelocityIn;

    /// <summary>True once the max-squash event has been reported.</summary>
    public bool MaxSquashReported;

    /// <summary>True when the collision does not turn the body (a head-on bounce): no stick correction is needed.</summary>
    public bool Straight;

    /// <summary>What the body does when the collision ends.</summary>
    public CollisionOutcome Outcome;

    /// <summary>Height (m) the centre was planned to gain by the end (the take-off speed already pays for it).</summary>
    public float PlannedRise;

    /// <summary>
    /// True when a contact settling on a slope (rest or slide) keeps its centre's height along the downhill direction, as
    /// against a wall: its turn about the contact point would lift the centre higher than its impact speed reaches.
    /// </summary>
    public bool LevelOnSlope;

    /// <summary>
    /// True when the surface turned at impact (a kinematic collider with an angular velocity): the collision pose holds no
    /// height. Decided once, so a collider set turning or stopped mid-collision (SetKinematicVelocity) does not make the
    /// held height come or go in one step.
    /// </summary>
    public bool TurningAtImpact;

    /// <summary>
    /// True when the collision pose holds the centre no higher above its impact height than its impact speed reaches,
    /// |v_in|^2 / 2|g| (<see cref="VelocityIn"/>, <see cref="GravityAtImpact"/>), by dropping it along gravity: a take-off
    /// off a surface gravity pulls the body away from (a ceiling) whose pose at its end would lift the centre higher
    /// (CartoonWorld.OverheadRise.cs). Decided when the collision starts.
    /// </summary>
    public bool HoldsUnderReach;

    /// <summary>
    /// Gravity at impact, in the surface's frame at impact: the collision pose holds the centre level along its downhill
    /// direction. Gravity turned during the collision takes effect when it ends, and a surface turning since the impact
    /// carries the held direction with it, so the pose does not jump when the held direction would change.
    /// </summary>
    public Vector3 GravityAtImpact;

    /// <summary>World time the collision ends.</summary>
    public readonly double EndTime => StartTime + Duration;
}

/// <summary>What a body does when its collision interpolation ends.</summary>
internal enum CollisionOutcome : byte
{
    /// <summary>Take off into free space with the outgoing velocity.</summary>
    TakeOff = 0,
    /// <summary>Rest on the surface (paper §3.5).</summary>
    Rest = 1,
    /// <summary>Slide along the surface (a small-angle contact).</summary>
    Slide = 2,
}
