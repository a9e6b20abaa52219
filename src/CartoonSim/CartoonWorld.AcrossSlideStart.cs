using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// A slide's start turn from an axis lying across the slide's line: the nearer end of the line is round-off's choice
/// there, and for a body not symmetric under the half turn between the two ends (a prism of odd sides) the two are
/// different poses at different heights. The turn goes onto the end whose pose is lower: above the support, or, level
/// there, toward a crease surface (model.md, "Decision (an axis across the slide's line)").
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// Turns sliding body <paramref name="i"/>'s start axis <paramref name="turned"/> (frame coordinates, the forward sign
    /// <paramref name="turnedSign"/>) onto the line of <paramref name="v"/> (frame coordinates, at least
    /// <see cref="Alignment.HoldSpeed"/>) as <see cref="Alignment.Align"/> does, except that an axis across the line
    /// (cosine within <see cref="Alignment.AcrossCosine"/>) turns onto the end whose slide pose at <paramref name="time"/>
    /// has the centre lower above the support, by more than a tenth of the contact tolerance; where the two are
    /// level to that, onto the nearer end, as any other axis. True when it took the other end: the segment then starts
    /// in that pose even on a curving path (whose pose otherwise turns from the unturned axis onto the nearer end).
    /// </summary>
    private bool AlignSlideStart(int i, double time, Vector3 v, ref Quaternion turned, ref float turnedSign)
    {
        Quaternion from = turned;
        float fromSign = turnedSign;
        Alignment.Align(ref turned, ref turnedSign, v);
        float cos = Vector3.Dot(Alignment.PrincipalAxis(from), v) * (fromSign / v.Length());
        if (!(MathF.Abs(cos) < Alignment.AcrossCosine))
        {
            return false;
        }

        // The other end: the quarter turn the other way (about the line across both the axis and the slide's line), the
        // sign the other way too. A body landing with its axis on the normal (its extent along the normal peaks as the
        // axis passes it, and that is where it lands) has it across any line along the surface to round-off, and the
        // nearer end was round-off's: a heptagonal prism started its slide face down at 30, 60 and 144 Hz and on a vertex
        // at 240 Hz, 1.06 cm higher (steady soak world dL96PWqOIXz1). The lower end does not turn on round-off: the choice
        // changes only where the two heights cross, and there the centre does not jump. Two heights level to a tenth of
        // the tolerance (a box, a ball, a cylinder: symmetric under that half turn) keep the nearer end.
        Quaternion other = from;
        float otherSign = -turnedSign;
        Alignment.TurnOnto(ref other, otherSign, v);
        SlideStartExtents(i, time, other, out float otherHeight, out float otherCrease);
        SlideStartExtents(i, time, turned, out float height, out float crease);
        float lower = otherHeight - height;
        // Along a crease two ends level above the support can still be two poses: the segment moves the centre across
        // the crease by the pose's extent toward the crease surface, so the end reaching less far is the one whose
        // centre is nearer that surface, lower where gravity presses the body onto it (steady soak world boZUNVGgEeM2:
        // a nonagonal prism slid along a wall-ceiling crease face up at 30 Hz and vertex up at 60 Hz, 2.15 mm apart).
        if (!(lower < -0.1f * ContactTolerance) &&
            !(MathF.Abs(lower) <= 0.1f * ContactTolerance && _slide[i].HasCrease && otherCrease - crease < -0.1f * ContactTolerance))
        {
            return false;
        }

        turned = other;
        turnedSign = otherSign;
        return true;
    }

    /// <summary>
    /// The height of sliding body <paramref name="i"/>'s centre above its support (m, along the normal: its extent there,
    /// as <see cref="SlidePose"/> keeps the lowest point on the surface) at <paramref name="time"/> with its segment-start
    /// axis <paramref name="q"/> (frame coordinates) held, and its extent toward the crease surface (zero without a
    /// crease). Measured as extents, not from the pose's centre: far from the support's origin the centre's float offset
    /// would round the difference away.
    /// </summary>
    private void SlideStartExtents(int i, double time, Quaternion q, out float height, out float crease)
    {
        ref SlideState sl = ref _slide[i];
        Quaternion start = sl.Orientation;
        bool holdBefore = sl.HoldAxis;
        sl.Orientation = q;
        sl.HoldAxis = true;
        SlideShape(i, time, out SurfaceFrame frame, out Affine local, out _, out _, out _, out _);
        sl.Orientation = start;
        sl.HoldAxis = holdBefore;
        Vector3 n = frame.Rotate(sl.Normal);
        height = -Vector3.Dot(ShapeSupport.SupportWorld(_shape[i], local, -n), n);
        crease = sl.HasCrease ? CreaseExtentOf(i, local, frame.Rotate(sl.CreaseNormal)) : 0f;
    }
}
