using System.Numerics;

namespace CartoonSim;

/// <summary>
/// Lets the game shape a bounce at the moment it starts, inside <see cref="CartoonWorld.Step(float)"/> (for example a
/// Breakout paddle that steers the ball by where it was hit). Set it with <see cref="CartoonWorld.ImpactResponse"/>.
/// </summary>
public interface IImpactResponse
{
    /// <summary>
    /// Called once per bounce at the exact time of impact, before the collision interpolation is computed. Change
    /// <paramref name="velocityOut"/> (world frame, m/s) to send the body elsewhere after its squash; it must leave the
    /// surface (positive speed along the normal) and be finite, or the default <c>v_t - r v_n</c> is kept. The world is
    /// mid-step: read it, but create, destroy, move or push nothing here (those calls throw); do that after the step.
    /// </summary>
    void OnImpact(CartoonWorld world, in CartoonEvent impact, ref Vector3 velocityOut);
}
