using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;

namespace CartoonSim.World;

/// <summary>
/// The running collision of a driven body (paper §3.4 on top of the host's motion): the interpolation computed once at the
/// reported impact and the drawn pose it started from. The surface is taken as still during the collision.
/// </summary>
internal struct DrivenCollision
{
    public CollisionInterpolation Interpolation;

    /// <summary>World time of the impact (the start of the step it was applied in).</summary>
    public double StartTime;

    /// <summary>How long the collision lasts (s): t_out, or longer when the turn about the contact point needs it.</summary>
    public float Duration;

    /// <summary>When the squash turn ends and the drawn centre starts back toward the host's (s after impact).</summary>
    public float TurnMid;

    /// <summary>The contact plane: a point on the surface (the contact point) and the unit normal away from it.</summary>
    public ContactPlane Plane;

    /// <summary>Drawn centre at impact (the host's tangential motion is followed from there).</summary>
    public Double3 CenterIn;

    /// <summary>Deformation frame and stretch at impact.</summary>
    public Quaternion OrientationIn;
    public float StretchIn;

    /// <summary>Unit axis and angle of the squash turn (the axis of travel from +v_in onto the normal line).</summary>
    public Vector3 SquashTurnAxis;
    public float SquashTurnAngle;

    /// <summary>The normal line the squash turn ends on (+n or -n) and the stretch turn starts from.</summary>
    public Vector3 AxisMid;

    /// <summary>The end of the stretch turn when the host moves too slowly to give one (-v̂_out at impact, or the normal line).</summary>
    public Vector3 AxisOut;

    /// <summary>Contact point minus the drawn centre at impact, pulled back through the impact deformation (S_in⁻¹ D_inᵀ): the touching material point.</summary>
    public Vector3 LocalContact;

    /// <summary>How far (m) the drawn shape's deepest point was above the plane at impact; it closes smoothly over the squash.</summary>
    public float GapIn;

    /// <summary>Forward sign before and after the collision (switched at impact, kept when it ends at rest).</summary>
    public float ForwardSignIn;
    public float ForwardSignOut;

    /// <summary>True when the collision does not turn the axis (a head-on bounce): the stick correction is skipped.</summary>
    public bool Straight;

    /// <summary>True once the max-squash event has been reported.</summary>
    public bool MaxSquashReported;

    public readonly double EndTime => StartTime + Duration;
}
