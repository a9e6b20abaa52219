using System.Numerics;
using CartoonSim.Geometry;

namespace CartoonSim.World;

/// <summary>
/// The cold part of the driven component of a body whose motion belongs to the host engine: the visual offset of the
/// drawn centre from the host's, the planes active in the current step, the running collision and the impact waiting for
/// the next step. What a step in steady flight reads and writes (the host's motion as last given to Drive, the rest
/// shape's rotation) lives in the world's structure-of-arrays storage (CartoonWorld.DrivenPass.cs) with the drawn pose
/// (centre, deformation frame, stretch), so every pose query works unchanged and the steady bodies are stepped in blocks.
/// The host's velocity at the last step is the body's velocity state: every driven step ends by storing the host's.
/// </summary>
internal struct DrivenState
{
    /// <summary>Drawn centre minus the host's at the last step: what blends back to zero.</summary>
    public Vector3 Offset;

    /// <summary>The step the reported planes in <see cref="Planes"/> were given for (older ones are dropped).</summary>
    public long PlanesStep;

    /// <summary>How far (m) the host may move from <see cref="ClearFrom"/> before a collider can come within reach of the drawn shape.</summary>
    public float Clearance;

    public ContactSource Source;
    public bool FollowOrientation;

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
