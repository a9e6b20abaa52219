using System;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The rise of a collision's turn: gravity is off while a collision turns the body about its contact point, so the turn
/// can carry the centre up against gravity. The energy rule pays such a rise out of the take-off speed, but a rise above
/// what the impact speed reaches cannot be paid (the take-off speed is at most the impact speed for r &lt;= 1): there the
/// turn is cut back, when the collision starts, to the largest part whose pose at take-off has the centre no higher
/// above its impact height than |v_in|^2 / 2|g| (model.md, "Decision (the rise of a turn)").
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// Cuts colliding body <paramref name="i"/>'s turn (its take-off collision just built at <paramref name="time"/>) back to
    /// the largest part (bisected to 1/4096) whose centre at take-off has risen no more than its impact speed reaches.
    /// </summary>
    private void CutRisingTurn(int i, double time)
    {
        ref CollisionState c = ref _collision[i];
        float g = _gravity.Length();
        if (c.Straight || c.Outcome != CollisionOutcome.TakeOff || !(g > 0f))
        {
            // A settling contact on a slope keeps its height instead (LevelOnSlope); a straight one does not turn.
            return;
        }

        double end = time + c.Duration;
        float reach = c.VelocityIn.LengthSquared() / (2f * g);
        if (!(RiseAt(i, end, g) > reach))
        {
            return;
        }

        float squash = c.SquashTurnAngle, stretch = c.StretchTurnAngle;
        float lo = 0f, hi = 1f;
        for (int h = 0; h < ClearTurnHalvings; h++)
        {
            float mid = 0.5f * (lo + hi);
            c.SquashTurnAngle = squash * mid;
            c.StretchTurnAngle = stretch * mid;
            bool above = RiseAt(i, end, g) > reach;
            if (above)
            {
                hi = mid;
            }
            else
            {
                lo = mid;
            }
        }

        // What the turn cannot help (the push along n as the body's extent along it changes) stays for the energy rule.
        c.SquashTurnAngle = squash * lo;
        c.StretchTurnAngle = stretch * lo;
        // The squash is cut with the turn, as in a slot: the axis meets the normal only by the part kept.
        c.Interpolation = c.Interpolation.SquashCutTo(lo);
        c.Straight = c.SquashTurnAngle == 0f && c.StretchTurnAngle == 0f;
    }
}
