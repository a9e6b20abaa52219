using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The take-off stretch: a collision hands the body to free flight at the free stretch of its take-off speed, which is
/// not the collision's last stretch where that speed is not the one the collision planned (the energy rule cut it for
/// the height the centre gained, or a pinch or a moving surface changed it): the shape changes at once. The take-off
/// lift holds that change out of the plane the body leaves; where it would reach into another collider further than
/// the collision's pose did, the stretch relaxes from the collision's to the free one instead, as a freed squash's
/// does (model.md, "Decision (the take-off stretch)").
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// Free body <paramref name="i"/>, just handed to free flight at <paramref name="time"/> by a collision, its stretch
    /// still the collision's: where the free stretch of its speed, at its axis now, reaches into a collider other than
    /// <paramref name="left"/> (the one it leaves, or -1) further than its pose now does (by more than
    /// <see cref="JumpReach"/>), its flight starts a relax from the collision's stretch (<see cref="StartRelax"/>).
    /// Elsewhere nothing changes.
    /// </summary>
    private void RelaxTakeOffStretch(StepLane lane, int i, double time, int left)
    {
        float squash = _stretch[i];
        float free = Stretch.FreeSpace(VelocityOf(i).Length(), _body[i].Style);
        if (_colliderCount == 0 || squash == free || _body[i].Mode != BodyMode.FreeSpace)
        {
            return;
        }

        var held = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        _stretch[i] = free;
        bool deeper = ReachesDeeperIntoCollider(lane, i, time, held, left);
        _stretch[i] = squash;
        if (deeper)
        {
            // Stretched at once, a ball leaving a wall beside the floor its collision had pushed it out of, its take-off
            // speed cut from 1.46 to 1.29 m/s for the 2.3 cm its centre gained, stood at s = 1.057 from 1.064, widened
            // 0.56 mm into that floor, and flew on inside it (the 300-body ball pit, body 36 at step 75).
            StartRelax(i, time, squash, 0f);
        }
    }
}
