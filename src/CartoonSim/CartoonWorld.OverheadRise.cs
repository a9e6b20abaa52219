using System.Numerics;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The rise of a collision under a surface gravity pulls the body away from (a ceiling, an overhang): the collision
/// holds the touching point on the contact point while the body un-stretches and squashes (paper §3.4), and against a
/// ceiling that carries the centre up toward it. A body that meets a ceiling slowly is still stretched by the speed it
/// had (the stretch follows the speed, the rise is linear in it where the speed's reach is quadratic): the energy rule
/// can only take that rise out of the take-off speed, at most the impact speed, and on a ceiling the level rules do not
/// act. Where the collision's pose at its end, its turn cut already (TurnRise.cs), would still have the centre higher
/// above its impact height than |v_in|^2 / 2|g|, the collision pose drops the centre along gravity to that height
/// wherever it would pass it (model.md, "Decision (the rise under a ceiling)"). Gravity has a part along the normal
/// there, so the drop moves the body off the collider's contact plane, never into it.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// True when colliding body <paramref name="i"/>'s collision, built (its turn cuts made), takes off from a surface
    /// that gravity at impact pulls the body away from (a collider, not a body, not turning) and its pose at the end would
    /// have the centre higher above its impact height than its impact speed reaches. A rigid box (s_min 1, s_max 2.5)
    /// meeting a box's underside at 0.97 m/s, stretched to 1.58 along the normal by that speed, un-stretched about the
    /// contact point: its centre rose 6.6 cm where the impact reached 4.8 cm, and it fell from the ceiling at the bounce
    /// floor 0.173 J/kg above its energy (soak world 0IBaeqv_OF_1).
    /// </summary>
    private bool RisesAboveReachOverhead(int i)
    {
        ref readonly CollisionState c = ref _collision[i];
        Vector3 g = c.GravityAtImpact;
        float length = g.Length();
        if (c.Outcome != CollisionOutcome.TakeOff || c.Surface.IsBody || c.TurningAtImpact || !(length > 0f) || !(Vector3.Dot(g, c.Normal) > 0f))
        {
            return false;
        }

        return RiseAt(i, c.EndTime, length) > c.VelocityIn.LengthSquared() / (2f * length);
    }

    /// <summary>
    /// Collision <paramref name="c"/>'s centre offset from the contact point, <paramref name="center"/> (surface frame),
    /// dropped along gravity at impact to no higher above the impact height than the impact speed reaches,
    /// |v_in|^2 / 2|g|, where <see cref="CollisionState.HoldsUnderReach"/> (unchanged below it). The projection onto a
    /// half-space: it never moves the centre further than the pose it holds moves, so the collision's motion bounds hold.
    /// </summary>
    private static Vector3 HeldUnderReach(in CollisionState c, Vector3 center)
    {
        Vector3 g = c.GravityAtImpact;
        float length = g.Length();
        float over = -Vector3.Dot(center - c.CenterOffset, g) / length - c.VelocityIn.LengthSquared() / (2f * length);
        return over > 0f ? center + (over / length) * g : center;
    }
}
