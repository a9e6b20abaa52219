using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

public sealed partial class CartoonWorld
{
    /// <summary>
    /// Lowers body <paramref name="i"/> (undeformed, its pose at <paramref name="time"/>) along <paramref name="n"/>, its
    /// rest normal, until it touches collider surface <paramref name="support"/> again.
    /// </summary>
    /// <remarks>
    /// A rest keeps the body's lowest point along its normal on the normal's plane; where the normal is no face's (a
    /// contact on a vertex or an edge, its normal anywhere in the feature's cone), that plane only touches the collider at
    /// the feature, and rounding up from a squash spread across the plane leaves the body hanging off the feature. A
    /// sphere squashed flat on a diamond's top vertex came to rest 2.4 cm above the face beside it (soak world
    /// 8-oK8K_d0AV1). Each drop closes the measured gap along that gap's own normal; a face contact is touching already.
    /// </remarks>
    private void DropOntoSupport(int i, double time, in Surface support, Vector3 n)
    {
        if (support.Kind != SurfaceKind.Collider || !SurfaceAlive(support))
        {
            return;
        }

        for (int k = 0; k < 4; k++)
        {
            var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
            float gap = ColliderDistance(i, pose, support.Index, time, out _, out Vector3 m);
            float along = Vector3.Dot(n, m);
            // Touching within the contact slack, or a gap the normal does not close (a side the body stands beside).
            if (!(gap > ContactTolerance) || !(along > 0.1f))
            {
                return;
            }

            SetCenter(i, CenterOf(i) - (gap / along) * n);
        }
    }
}
