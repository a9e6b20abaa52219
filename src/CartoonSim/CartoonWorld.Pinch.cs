using System.Numerics;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// A pinch: a body settling on an edge or a corner while another collider touches it on the far side, so that skimming
/// off the edge at the bounce floor would close on that collider at once (model.md, "Decision (a pinch)"). Where no
/// crease of the two holds the body, it leaves along the surface only and falls between them.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// True when body <paramref name="i"/> (its state at <paramref name="time"/>), settling on an edge or a corner of
    /// <paramref name="support"/>, touches within <see cref="PendingTouchDistance"/> (the reach at which a collision's end
    /// hands the body to a queued surface) another collider that leaving at <paramref name="skim"/> (world) would close on
    /// at once: pinched between the two. <paramref name="farNormal"/> is that collider's normal toward the body.
    /// </summary>
    private bool PinchedAcross(StepLane lane, int i, double time, in Surface support, Vector3 skim, out Vector3 farNormal)
    {
        farNormal = Vector3.Zero;
        int supportCollider = support.Kind == SurfaceKind.Collider && !support.IsBody ? support.Index : -1;
        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        int candidates = GatherCandidates(lane, LocalBounds(i, pose).Expand(PendingTouchDistance + 4f * ContactTolerance));
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (c == supportCollider || !Touches(i, c))
            {
                continue;
            }

            float d = ColliderDistance(i, pose, c, time, out _, out Vector3 m);
            if (d <= PendingTouchDistance && m.LengthSquared() > 0.5f && Vector3.Dot(skim - ColliderPointVelocity(c, pose.Center, time), m) < 0f)
            {
                farNormal = Vector3.Normalize(m);
                return true;
            }
        }

        return false;
    }
}
