using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The stretch of a free body whose axis is held, when a pair contact changes its speed: the free stretch follows the
/// speed at once, and along a held axis that is a jump of the shape about the same centre that no search sees (a tilted
/// axis stretched into the floor below it). The body keeps the stretch it had and relaxes to the new one, as a freed
/// squash does, so the time-of-impact search, whose motion bound covers the relax, meets whatever the growing shape
/// reaches.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// The stretch free body <paramref name="i"/> has before a pair contact changes its speed, when a held axis would keep
    /// it from relaxing on its own (free, not relaxing already); NaN otherwise.
    /// </summary>
    private float StretchBeforePairContact(int i) =>
        _body[i].Mode == BodyMode.FreeSpace && !_relax[i].Active ? _stretch[i] : float.NaN;

    /// <summary>
    /// Free body <paramref name="i"/>, whose speed a pair contact has just set at <paramref name="time"/>, with its axis
    /// held, relaxes from <paramref name="before"/> (<see cref="StretchBeforePairContact"/>) to the free stretch of its
    /// new speed instead of jumping to it, where the new stretch would reach deeper into a collider; nothing when its axis
    /// turns freely (its path turns and stretches it along the new velocity) or when it had no stretch to keep.
    /// </summary>
    private void RelaxHeldStretch(StepLane lane, int i, double time, float before)
    {
        if (float.IsNaN(before) || _body[i].Mode != BodyMode.FreeSpace || (_body[i].Flags & BodyFlags.HoldAxis) == 0 || _relax[i].Active)
        {
            return;
        }

        float free = Stretch.FreeSpace(VelocityOf(i).Length(), _body[i].Style);
        if (before == free)
        {
            return;
        }

        // Only a stretch that would reach deeper into a collider relaxes (ReachesDeeperIntoCollider, as a freed squash's
        // jump is judged): elsewhere the new stretch is taken at once, as the pair's own search sees it.
        _stretch[i] = before;
        var kept = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        _stretch[i] = free;
        bool deeper = ReachesDeeperIntoCollider(lane, i, time, kept);
        _stretch[i] = before;
        if (!deeper)
        {
            return;
        }

        StartRelax(i, time, before, 0f);
        RebaseFree(i, time);
    }
}
