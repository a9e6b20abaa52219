using System;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The rise of a collision's turn: gravity is off while a collision turns the body about its contact point, so the turn
/// can carry the centre up against gravity. The energy rule pays such a rise out of the take-off (or slide) speed, but a
/// rise above what the impact speed reaches cannot be paid (that speed is at most the impact speed for r &lt;= 1): there
/// the turn is cut back, when the collision starts, to the largest part whose pose at its end has the centre no higher
/// above its impact height than |v_in|^2 / 2|g|, and the collision rebuilt for the part kept (model.md, "Decision (the
/// rise of a turn)"). A rest is not cut: it turns onto the normal line, the paper's.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// The largest part (bisected to 1/4096) of colliding body <paramref name="i"/>'s turn (its take-off or slide collision
    /// just built at <paramref name="time"/>, a slide's level decision made) whose centre at the collision's end has risen
    /// no more than its impact speed reaches: 1 for the whole turn (and for a rest). The collision is left as built.
    /// </summary>
    private float RisingTurnPart(int i, double time)
    {
        ref CollisionState c = ref _collision[i];
        float g = _gravity.Length();
        if (c.Straight || c.Outcome == CollisionOutcome.Rest || !(g > 0f))
        {
            // A rest turns onto the normal line (the paper's) and keeps its height on a slope (LevelOnSlope); a straight
            // collision does not turn.
            return 1f;
        }

        double end = time + c.Duration;
        float reach = c.VelocityIn.LengthSquared() / (2f * g);
        if (!(RiseAt(i, end, g) > reach))
        {
            return 1f;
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
        c.SquashTurnAngle = squash;
        c.StretchTurnAngle = stretch;
        return lo;
    }
}
