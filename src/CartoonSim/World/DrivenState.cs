using System.Numerics;
using CartoonSim.Geometry;

namespace CartoonSim.World;

/// <summary>
/// The driven component of a body whose motion belongs to the host engine: the host's state as last given to Drive and as
/// it was at the last step, the visual offset of the drawn centre from the host's, the planes active in the current step,
/// the running collision and the impact waiting for the next step. The drawn pose itself lives in the body's usual
/// storage (centre, deformation frame, stretch), so every pose query works unchanged.
/// </summary>
internal struct DrivenState
{
    public ContactSource Source;
    public bool FollowOrientation;

    /// <summary>True once Drive was called since the last step (the first call of a step saves the previous host state).</summary>
    public bool Driven;

    /// <summary>The host's centre, velocity and orientation as last given to Drive.</summary>
    public Double3 Host;
    public Vector3 HostVelocity;
    public Quaternion HostOrientation;

    /// <summary>The host's state at the end of the previous step (render interpolation, the velocity's turn).</summary>
    public Double3 PreviousHost;
    public Vector3 PreviousHostVelocity;
    public Quaternion PreviousHostOrientation;

    /// <summary>Drawn centre minus the host's at the last step: what blends back to zero.</summary>
    public Vector3 Offset;

    /// <summary>The rest shape's rotation inside the deformation frame now and at the previous step.</summary>
    public Quaternion ShapeRotation;
    public Quaternion PreviousShapeRotation;

    /// <summary>Planes active in the current step (host reports and colliders).</summary>
    public ContactPlanes Planes;

    /// <summary>The step the reported planes in <see cref="Planes"/> were given for (older ones are dropped).</summary>
    public long PlanesStep;

    /// <summary>The running collision (while the body is in collision mode).</summary>
    public DrivenCollision Collision;

    /// <summary>The strongest impact reported for the coming step, if any.</summary>
    public HostReport PendingImpact;
    public bool HasPendingImpact;

    /// <summary>How far (m) the host may move from <see cref="ClearFrom"/> before a collider can come within reach of the drawn shape.</summary>
    public float Clearance;
    public Double3 ClearFrom;

    /// <summary>The world's collider epoch the clearance was proved for (an added collider voids it).</summary>
    public int ClearEpoch;
}
