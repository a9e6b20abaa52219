using System.Numerics;

namespace CartoonSim;

/// <summary>
/// Lets the game shape a bounce at the moment it starts, inside <see cref="CartoonWorld.Step(float)"/> (for example a
/// Breakout paddle that steers the ball by where it was hit). Set it with <see cref="CartoonWorld.ImpactResponse"/>.
/// </summary>
/// <remarks>
/// The world is mid-step during the call. Read the impacting body (<see cref="CartoonEvent.Body"/>: its pose and motion
/// are at the impact) and the collider, and anything the step does not change (styles, shapes, colliders, tags); create,
/// destroy, move or push nothing (those calls throw), do that after the step. With <see cref="WorldDef.WorkerCount"/>
/// above 1, calls run on several threads at once: <c>worker</c> (in [0, WorkerCount)) tells them apart, so per-worker
/// scratch can be indexed by it, and other bodies may be mid-step on other threads (reading them is unspecified). An
/// exception keeps the default bounce for that impact; the step still steps every body, then throws them all together.
/// </remarks>
public interface IImpactResponse
{
    /// <summary>
    /// Called once per bounce at the exact time of impact, before the collision interpolation is computed. Change
    /// <paramref name="velocityOut"/> (world frame, m/s) to send the body elsewhere after its squash; it must leave the
    /// surface (positive speed along the normal), be finite and at most <see cref="CartoonWorld.MaxSpeed"/>, or the
    /// default <c>v_t - r v_n</c> is kept.
    /// </summary>
    void OnImpact(CartoonWorld world, in CartoonEvent impact, int worker, ref Vector3 velocityOut);
}
