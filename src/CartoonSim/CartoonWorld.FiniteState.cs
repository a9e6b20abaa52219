using System.Diagnostics;
using System.Numerics;

namespace CartoonSim;

/// <summary>
/// A body's state stays finite: no public call can make it otherwise (every position, velocity, orientation, gravity and
/// hook velocity is checked where it enters), so a non-finite state is a defect of the step. Debug builds check every
/// live body at the end of each step and name the first that is not; the body-pair sweep leaves such a body out.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// The first live body (in slot order) whose centre, velocity, orientation or stretch is not finite, or the null
    /// handle when every body's is (the debug end-of-step check; tests).
    /// </summary>
    internal BodyId FirstNonFiniteBody()
    {
        for (int i = 0; i < _bodyHighWater; i++)
        {
            if (_bodySlots[i].Alive && !HasFiniteState(i))
            {
                return Handle(i);
            }
        }

        return default;
    }

    private bool HasFiniteState(int i) =>
        double.IsFinite(_cx[i]) && double.IsFinite(_cy[i]) && double.IsFinite(_cz[i]) &&
        float.IsFinite(_vx[i]) && float.IsFinite(_vy[i]) && float.IsFinite(_vz[i]) &&
        float.IsFinite(_qx[i]) && float.IsFinite(_qy[i]) && float.IsFinite(_qz[i]) && float.IsFinite(_qw[i]) &&
        float.IsFinite(_stretch[i]);

    /// <summary>
    /// Tests only: whether Debug builds fail the step on a body whose state is not finite (the per-body invariant check in
    /// the step and the end-of-step check); on by default, off only where a test makes a non-finite body on purpose to see
    /// what the step does with the others, which are still checked in full. Release builds check neither way.
    /// </summary>
    internal bool ChecksFiniteState { get; set; } = true;

    /// <summary>Debug builds only: at the end of a step every live body's state is finite (the clear free runs skip the per-body check).</summary>
    [Conditional("DEBUG")]
    private void AssertFiniteBodies()
    {
        if (!ChecksFiniteState)
        {
            return;
        }

        BodyId body = FirstNonFiniteBody();
        if (!body.IsNull)
        {
            Debug.Fail($"{body} has a non-finite state after step {_stepCount} (t = {_time} s): centre {CenterOf(body.Index)}, velocity {VelocityOf(body.Index)}, orientation {OrientationOf(body.Index)}, stretch {_stretch[body.Index]}");
        }
    }

    /// <summary>
    /// Tests only: gives body <paramref name="body"/> velocity <paramref name="velocity"/> unchecked (a non-finite one, as
    /// a defect of the step would leave it), in free space from its current pose.
    /// </summary>
    internal void SetVelocityUnchecked(BodyId body, Vector3 velocity)
    {
        int i = Resolve(body, nameof(body));
        SetVelocityState(i, velocity);
        RebaseFree(i, _time);
    }
}
