using System;
using System.Numerics;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// A slide that starts beside a second surface it is leaving: gravity does not press the body into that surface and the
/// slide accelerates it away, but its stretch grows with its speed about its centre, so at first its trailing end
/// reaches back toward that surface faster than the centre leaves it. Met as an impact at no speed, that touch was
/// collided with, left at the bounce floor, and the slide started from still again (the bounce floor's speed dropped):
/// the body never got away. The stretch eases in instead, as a freed squash's relaxes, slowly enough for the centre to
/// outrun it.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// True when sliding body <paramref name="i"/>, meeting the surface of <paramref name="e"/> (unit normal
    /// <paramref name="n2"/>, world; <paramref name="relative"/> its velocity against it, world; <paramref name="frame"/>
    /// its support's frame) that gravity does not press it into, its centre not closing on it and its slide accelerating
    /// it away, is met only by its growing stretch: the slide goes on from here with its stretch easing from the one it
    /// has to its speed's over a time its centre's departure outruns (see the type's summary). False when any of that
    /// does not hold, or the stretch already eases (a relax, or a rigid slide).
    /// </summary>
    private bool EasesStretchAwayFrom(StepLane lane, int i, in BodyEvent e, in SurfaceFrame frame, Vector3 n2, Vector3 relative)
    {
        ref readonly SlideState sl = ref _slide[i];
        ref readonly BodyState b = ref _body[i];
        Vector3 a = frame.Rotate(sl.Acceleration);
        float leaving = Vector3.Dot(a, n2);
        float growth = b.Style.StretchRate * (b.Style.MaxStretch - 1f);
        if (Vector3.Dot(_gravity, n2) < 0f || !(Vector3.Dot(relative, n2) >= 0f) || !(leaving > 0f) || !(growth > 0f) ||
            _relax[i].Active || SlidesRigid(sl))
        {
            return false;
        }

        // Over the ease's smoothstep the trailing end comes back by at most its reach times the stretch gained, about
        // reach * growth * |a| * t * weight(t) (the stretch's slope at rest is growth per m/s), while the centre leaves
        // by leaving * t^2 / 2: the ease outruns it at every instant when it lasts at least 2.25 * reach * growth *
        // |a| / leaving (the smoothstep's 3u - 2u^2 peaks at 1.125). And no shorter than the slide takes to reach the slide
        // speed: the segment ends with the ease, and one starting slower starts from still (its speed dropped), beside
        // the surface again.
        float needed = MathF.Max(2.25f * b.BoundingRadius * growth * a.Length() / leaving, SlideSpeed / a.Length());
        ref RelaxState relax = ref _relax[i];
        relax.Active = true;
        relax.Start = e.Time;
        relax.From = _stretch[i];
        relax.Duration = Math.Clamp(needed, MinRelaxSeconds, MaxRelaxSeconds);
        if (!StartSlideSegment(lane, i, e.Time))
        {
            EndSlideAtRest(lane, i, e.Time);
        }

        return true;
    }
}
