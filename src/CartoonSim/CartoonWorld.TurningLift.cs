namespace CartoonSim;

/// <summary>
/// The take-off lift off a turning collider. The free trajectory carries the lift's plane through one prediction moved
/// with the collider but not turned, so off a turning collider it is off the plane the collider carries by up to the turn
/// times the distance across it. The lift holds off a collider whose turn keeps that within
/// <see cref="LiftTurnSlack"/> for at least <see cref="MinLiftTurnSpan"/>, each prediction going no further than that
/// (the next one reads the turned plane); off a collider turning faster there is no lift, and the time of impact alone
/// keeps the body out (docs/model.md, "Decision (take-off lift)").
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>How far (m) the lift's unturned plane may be from the turned one over one prediction: a tenth of a contact tolerance.</summary>
    private const float LiftTurnSlack = 0.1f * ContactTolerance;

    /// <summary>The shortest prediction (s) a turning collider's lift may be held for: one 60 Hz frame, so the re-reads stay a few events a second.</summary>
    private const double MinLiftTurnSpan = 1.0 / 60.0;

    /// <summary>
    /// How long (s) the lift of body <paramref name="i"/> off collider <paramref name="c"/>, its plane carried unturned,
    /// stays within <see cref="LiftTurnSlack"/> of the plane as the collider turns it (+inf for a collider that does not
    /// turn). A turn by angle a moves the normal, and the anchor about the collider's centre, by at most a times their
    /// length (the chord under the arc): the plane's height is off by at most a times the distance from the collider's
    /// centre to the lifted body's points, bounded by the collider's bounding radius plus four of the body's reaches (the
    /// anchor is within one of the unlifted centre, the lifted pose's points within three).
    /// </summary>
    private double LiftTurnSpan(int i, int c)
    {
        float w = _colliders[c].AngularVelocity.Length();
        if (!(w > 0f))
        {
            return double.PositiveInfinity;
        }

        double across = _colliders[c].BoundingRadius + (4.0 * _body[i].BoundingRadius * _body[i].MaxScale(_deformation));
        return LiftTurnSlack / (w * across);
    }

    /// <summary>
    /// True when collider <paramref name="c"/> turns too fast for a take-off lift of body <paramref name="i"/> off it: its
    /// plane, carried unturned, leaves <see cref="LiftTurnSlack"/> within <see cref="MinLiftTurnSpan"/>. Refused for any
    /// turn at all, a planar cylinder hanging under a kinematic box turning at 5.8e-39 rad/s (a plane 1e-38 m off in a
    /// second) was met again by its growing stretch the instant it left, over and over, and never fell (soak world
    /// eh_eM9yXrZD2).
    /// </summary>
    private bool TurnsTooFastForLift(int i, int c) => !(LiftTurnSpan(i, c) >= MinLiftTurnSpan);
}
