using System.Numerics;
using CartoonSim.Geometry;

namespace CartoonSim.World;

/// <summary>
/// The driven component of a body whose motion belongs to the host engine: the host's state as last given to Drive, its
/// velocity at the last step, the visual offset of the drawn centre from the host's, the planes active in the current
/// step, the running collision and the impact waiting for the next step. The drawn pose itself lives in the body's usual
/// storage (centre, deformation frame, stretch), so every pose query works unchanged. What a step in steady flight reads
/// and writes comes first (two cache lines); the rest is only touched near contacts.
/// </summary>
internal struct DrivenState
{
    /// <summary>The host's centre, velocity and orientation as last given to Drive.</summary>
    public Double3 Host;
    public Vector3 HostVelocity;
    public Quaternion HostOrientation;

    /// <summary>The host's velocity at the end of the previous step (the velocity's turn, impacts against colliders).</summary>
    public Vector3 PreviousHostVelocity;

    /// <summary>Drawn centre minus the host's at the last step: what blends back to zero.</summary>
    public Vector3 Offset;

    /// <summary>The rest shape's rotation inside the deformation frame now and at the previous step.</summary>
    public Quaternion ShapeRotation;
    public Quaternion PreviousShapeRotation;

    /// <summary>The step the reported planes in <see cref="Planes"/> were given for (older ones are dropped).</summary>
    public long PlanesStep;

    /// <summary>The slot generation the component was made for: a reused slot of a plain body never reads as driven.</summary>
    public int Generation;

    /// <summary>How far (m) the host may move from <see cref="ClearFrom"/> before a collider can come within reach of the drawn shape.</summary>
    public float Clearance;

    public ContactSource Source;
    public bool FollowOrientation;

    /// <summary>True once Drive was called since the last step (the first call of a step saves the previous velocity).</summary>
    public bool DrivenSinceStep;

    /// <summary>True while an impact waits in <see cref="PendingImpact"/>.</summary>
    public bool HasPendingImpact;

    /// <summary>Planes active in the current step (host reports and colliders).</summary>
    public ContactPlanes Planes;

    /// <summary>Where the clearance was proved from, and the world's collider epoch it was proved for (an added collider voids it).</summary>
    public Double3 ClearFrom;
    public int ClearEpoch;

    /// <summary>The running collision (while the body is in collision mode).</summary>
    public DrivenCollision Collision;

    /// <summary>The strongest impact reported for the coming step.</summary>
    public HostReport PendingImpact;
}
