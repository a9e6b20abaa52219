using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The take-off turn: a collision that hands a body to free flight faster than the hold speed leaves its axis where the
/// collision's turn ended (off the velocity where that turn was cut, in a slot or for its rise), and the free path turns
/// it onto its velocity at its first instant, unchecked (paper §3.2). Where that turn swings the body into a collider
/// whose way out has a part against gravity, whatever pushes it out again (that collider's collision, or the take-off
/// lift, and then the pending planes of the crease it lies in) raises the centre, and nothing pays for that rise: such a
/// turn is cut back to the part that keeps the body out of every collider and the axis held there, as a start turn is
/// (model.md, "Decision (the take-off turn)").
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// Free body <paramref name="i"/> (its state at <paramref name="time"/>, just handed to free flight faster than the
    /// hold speed by a collision) is about to have its axis turned by its path's first instant
    /// (<see cref="Alignment.AlignAlongPath"/> at its velocity). Where that turn swings it more than the contact tolerance
    /// deeper than unturned into a collider whose separating normal there points against gravity, the turn is cut back
    /// to the largest part that keeps it out of every collider (<see cref="FreeTurnKept"/>) and the axis held there
    /// (retried on the grid, as a start turn is). Collider <paramref name="featureLeft"/> (the edge or corner the body
    /// leaves, or -1) is not counted. Any other turn is made whole at once (<see cref="TurnAtFirstInstant"/>).
    /// </summary>
    private void KeepTakeOffTurnFromRising(StepLane lane, int i, double time, int featureLeft)
    {
        if ((_body[i].Flags & BodyFlags.HoldAxis) != 0 || !TakeOffTurn(i, out Quaternion from, out Quaternion to, out float sign))
        {
            return;
        }

        // Without gravity a push out of a collider raises nothing.
        if (_colliderCount == 0 || !(_gravity.LengthSquared() > 0f) || !TurnDigsIntoRisingWayOut(lane, i, time, featureLeft, from, to))
        {
            TurnAtFirstInstant(i, to, sign);
            return;
        }

        float kept = FreeTurnKept(lane, i, time, from, to);
        if (kept >= 1f)
        {
            TurnAtFirstInstant(i, to, sign);
            return;
        }

        SetOrientation(i, TurnPart(from, to, kept));
        if (kept > 0f)
        {
            _sign[i] = sign;
        }

        _body[i].Flags |= BodyFlags.HoldAxis;
    }

    /// <summary>
    /// True when free body <paramref name="i"/>, turned from <paramref name="from"/> to <paramref name="to"/> about its
    /// centre at <paramref name="time"/>, lies more than the contact tolerance deeper than unturned in a collider other
    /// than <paramref name="featureLeft"/> whose separating normal at the turned pose has a part against gravity.
    /// </summary>
    private bool TurnDigsIntoRisingWayOut(StepLane lane, int i, double time, int featureLeft, Quaternion from, Quaternion to)
    {
        float reach = _body[i].BoundingRadius * MathF.Max(1f, _stretch[i]);
        Double3 center = CenterOf(i);
        Vector3 p = center.ToVector3();
        float extent = reach + 4f * ContactTolerance + BoundsSlack(p);
        int candidates = GatherCandidates(lane, new Aabb(p - new Vector3(extent), p + new Vector3(extent)));
        Vector3 scale = Stretch.Scale(_stretch[i], _deformation);
        var turned = new TrajectoryPose { Center = center, Local = Affine.FromRotationScale(to, scale, Vector3.Zero) };
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (c == featureLeft || !Touches(i, c) || OutOfReach(c, center, reach, 2f * ContactTolerance))
            {
                continue;
            }

            float d = ColliderDistance(i, turned, c, time, out _, out Vector3 normal);
            if (!(d < -ContactTolerance) || !(Vector3.Dot(normal, _gravity) < 0f))
            {
                continue;
            }

            // Deeper than the unturned pose by more than the contact tolerance (a turn of under 0.005 degrees off a hull's
            // vertex dug 1.1 um into the hull, and held there the body met it again 8 ms later at 8 cm/s: SlotTests).
            if (d < MathF.Min(FreeTurnDistance(i, time, c, center, scale, from), 0f) - ContactTolerance)
            {
                return true;
            }
        }

        return false;
    }

    /// <summary>
    /// Free body <paramref name="i"/> (its state at <paramref name="time"/>, just handed to free flight faster than the
    /// hold speed by a collision against body <paramref name="j"/>) is about to have its axis turned by its path's first
    /// instant onto its velocity, which is the world velocity of the body it leaves plus its bounce: a box bouncing off a
    /// ball carried by a platform turns toward the carry. Where that turn swings it deeper into <paramref name="j"/>
    /// (as <paramref name="j"/> is posed there now) than unturned, the turn is cut back to the part that keeps it out
    /// and the axis held, as a start turn beside a pair's other body is: turned whole, the pair's search met the swing
    /// at once and its push apart read the turn as a closing and threw the body off (model.md, "Decision (the take-off
    /// turn)"). Any other turn is left to the path, unchanged (made whole at once, as off a collider, the 300-body ball
    /// pit's chaotic run threw a body at 28.9 m/s, over twice its fall speed: not traced).
    /// </summary>
    private void KeepTakeOffTurnOutOfBody(int i, int j, double time)
    {
        if ((_body[i].Flags & BodyFlags.HoldAxis) != 0)
        {
            return;
        }

        if (!TakeOffTurn(i, out Quaternion from, out Quaternion to, out float sign))
        {
            return;
        }

        BodySupportPose(j, time, out Double3 center, out _, out Affine local);
        float kept = BodyTurnKept(i, j, new TrajectoryPose { Center = center, Local = local }, from, to);
        if (kept >= 1f)
        {
            return;
        }

        SetOrientation(i, TurnPart(from, to, kept));
        if (kept > 0f)
        {
            _sign[i] = sign;
        }

        _body[i].Flags |= BodyFlags.HoldAxis | BodyFlags.HeldOffBody;
    }

    /// <summary>
    /// Turns free body <paramref name="i"/>'s axis now, at its take-off, onto <paramref name="to"/> and
    /// <paramref name="sign"/> (its path's first instant, <see cref="TakeOffTurn"/>), rather than leaving the turn to the
    /// end of its first step.
    /// </summary>
    private void TurnAtFirstInstant(int i, Quaternion to, float sign)
    {
        // A free step turns the axis by minimal rotation onto the velocity at the step's end. Once the axis lies on the
        // velocity, every later turn is about the normal of the plane gravity keeps the velocity in, and the steps compose
        // to the same orientation however the flight is cut; an axis left off that plane by the collision's turn is turned
        // onto whichever velocity the first step ends at, and the roll about it follows the step length. A box leaving a
        // wall 62 km out, its axis about 50 degrees off its path's plane, was rolled 1.24 degrees apart at 30 and 240 Hz,
        // and the take-off lift, holding its lowest corner out of the wall, left its centre 5 mm apart (steady soak
        // world fK0jADfz7s91).
        SetOrientation(i, to);
        _sign[i] = sign;
    }

    /// <summary>
    /// The turn free body <paramref name="i"/>'s path gives its axis at once as it takes off (<paramref name="from"/> its
    /// orientation now, <paramref name="to"/> and <paramref name="sign"/> aligned along the path); false when the path
    /// re-aligns an aligned axis to within round-off, so there is no turn to check.
    /// </summary>
    private bool TakeOffTurn(int i, out Quaternion from, out Quaternion to, out float sign)
    {
        from = OrientationOf(i);
        to = from;
        sign = _sign[i];
        Vector3 v = VelocityOf(i);
        Alignment.AlignAlongPath(ref to, ref sign, v, v, _gravity);
        return Vector3.Dot(Alignment.PrincipalAxis(to), Alignment.PrincipalAxis(from)) < StartSnapCosine;
    }
}
