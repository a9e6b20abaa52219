using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// A body in a pair contact that touches, on the side it would be pushed to, another body a collider backs there (a
/// light ball between a box on a moving platform and a box landing on it) is squeezed: it does not give way, and if the
/// hit would drive it into that body it stops against it, the other bouncing off it as off its backing (docs/model.md,
/// "Decision (squeezed against a backed body)").
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// The body (its slot; -1 for none) that body <paramref name="i"/> (its state at <paramref name="time"/>) touches within a
    /// millimetre on its side facing <paramref name="direction"/>, other than <paramref name="other"/>, that a collider backs
    /// on that side: squeezed against it, <paramref name="i"/> cannot give way (a light ball between a box on a platform and
    /// a box landing on it).
    /// </summary>
    private int BackingBody(StepLane lane, int i, int other, double time, Vector3 direction)
    {
        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        for (int k = _adjStart[i]; k < _adjStart[i + 1]; k++)
        {
            long key = _islandPairs[_adjPairs[k]];
            int j = (int)(key >> 32) == i ? (int)(uint)key : (int)(key >> 32);
            if (j == other || _loopStatus[j] != Active || _loopClock[j] > time || (_body[j].Flags & BodyFlags.Driven) != 0)
            {
                continue;
            }

            EnsureAt(j, time);
            var pj = new TrajectoryPose { Center = CenterOf(j), Local = LocalPoseOf(j) };
            if (BodyDistance(i, pose, j, pj, out _, out Vector3 normal) < BackedDistance && Vector3.Dot(normal, direction) < -0.1f && Backed(lane, j, time, direction))
            {
                return j;
            }
        }

        return -1;
    }

    /// <summary>
    /// True when body velocity <paramref name="vi"/>, after a hit with velocity <paramref name="vo"/> shared as between free
    /// bodies (restitution <paramref name="e"/>, its share <paramref name="share"/> of the change, the push along
    /// <paramref name="direction"/>, from the other body toward it), would move it into body <paramref name="backer"/>
    /// faster than that body moves: then <paramref name="squeezed"/> is its velocity with its part along
    /// <paramref name="direction"/> brought to the backer's.
    /// </summary>
    private bool SqueezedInto(int backer, Vector3 vi, Vector3 vo, Vector3 direction, float e, float share, ref Vector3 squeezed)
    {
        float rate = Vector3.Dot(vi - vo, direction);
        float dv = MathF.Max(rate < 0f ? -e * rate : rate, MinPushSpeed) - rate;
        float backing = Vector3.Dot(VelocityOf(backer), direction);
        if (!(Vector3.Dot(vi, direction) + share * dv > backing))
        {
            return false;
        }

        squeezed = vi + (backing - Vector3.Dot(vi, direction)) * direction;
        return true;
    }
}
