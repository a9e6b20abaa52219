using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The rise of a slide's start turn: a slide keeps the body's lowest point on its surface, so turning the axis at once
/// where a segment starts moves the centre along the normal by the change of the body's extent there, and on a slope
/// that can lift it against gravity with nothing to pay for it (a rigid body has no stretch to give back). The turn is
/// cut back to the largest part that does not raise the centre, and the axis held there (model.md, "Decision (the rise
/// of a slide's start turn)").
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// Cuts the turn that takes sliding body <paramref name="i"/>'s axis from the segment's start orientation
    /// (<see cref="SlideState.Orientation"/>) to <paramref name="turned"/> (frame coordinates) back to the largest part
    /// (bisected to 1/4096) whose slide pose at <paramref name="time"/> has the centre no higher against gravity than the
    /// unturned pose (within a tenth of the contact tolerance), and sets <see cref="SlideState.HoldAxis"/> when it cuts
    /// anything. A turn that lowers the centre is kept whole.
    /// </summary>
    private void CutRisingSlideTurn(int i, double time, ref Quaternion turned, ref float turnedSign)
    {
        ref SlideState sl = ref _slide[i];
        float g = _gravity.Length();
        Quaternion from = sl.Orientation;
        if (!(g > 0f) || SlidesRigid(sl) || turned == from)
        {
            return;
        }

        Vector3 up = -_gravity / g;
        bool holdBefore = sl.HoldAxis;
        float creaseBefore = sl.CreaseExtent;
        Double3 start = TurnedCenter(i, time, from, from, 0f);
        float ceiling = 0.1f * ContactTolerance;
        float kept = 1f;
        if ((float)Double3.Dot(TurnedCenter(i, time, from, turned, 1f) - start, up) > ceiling)
        {
            float lo = 0f, hi = 1f;
            for (int h = 0; h < ClearTurnHalvings; h++)
            {
                float mid = 0.5f * (lo + hi);
                if ((float)Double3.Dot(TurnedCenter(i, time, from, turned, mid) - start, up) > ceiling)
                {
                    hi = mid;
                }
                else
                {
                    lo = mid;
                }
            }

            kept = lo;
        }

        KeepSlideTurnPart(i, from, holdBefore, creaseBefore, kept, ref turned, ref turnedSign);
    }

    /// <summary>The centre of <see cref="TurnedSlidePose"/>.</summary>
    private Double3 TurnedCenter(int i, double time, Quaternion from, Quaternion to, float part) => TurnedSlidePose(i, time, from, to, part).Center;
}
