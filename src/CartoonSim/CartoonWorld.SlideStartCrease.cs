using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// A collision that ends in a slide while its body still touches a queued collider that the slide closes on: the slide
/// starts in the crease the two surfaces make, and the crease rule decides there at once (model.md, "Decision (a slide
/// that starts in a crease)"), as it does for a slide that runs into a second surface. Left to the slide's search, the
/// body's own shape change could open the gap first: a body stretching as it speeds up narrows across its line, and
/// with its lowest point held on the surface it slid out of the touch and met the queued surface again a moment later,
/// faster than the crease takes.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// Hands sliding body <paramref name="i"/>, whose collision has just ended at <paramref name="time"/> in a slide, to
    /// the crease rule (<see cref="RestInCrease"/>) with the first collider of <paramref name="queued"/> (its collision's
    /// queue) that the slide's first pose touches (within <see cref="SupportReach"/>) and whose plane its velocity closes
    /// on. Does nothing where there is none, or the rule leaves the slide to its search.
    /// </summary>
    private void SlideIntoQueuedCrease(StepLane lane, int i, double time, in PendingContacts queued)
    {
        if (_body[i].Mode != BodyMode.Slide || queued.Count == 0)
        {
            return;
        }

        SlidePose(i, time, out TrajectoryPose pose, out _, out _, out _, out Vector3 velocity);
        for (int k = 0; k < queued.Count; k++)
        {
            PendingContact next = queued[k];
            if (!IsLiveCollider(next.Surface))
            {
                continue;
            }

            SurfaceFrame f = SurfaceFrameAt(next.Surface, time);
            Vector3 n2 = f.Rotate(next.Normal);
            // (A slide leaving the queued surface meets it, if at all, by its own search: no crease to start in.)
            if (!(Vector3.Dot(velocity - f.PointVelocity(Vector3.Zero), n2) < 0f))
            {
                continue;
            }

            float d = ColliderDistance(i, pose, next.Surface.Index, time, out Double3 point, out _);
            if (!(d <= SupportReach))
            {
                continue;
            }

            // The crease rule reads the body's state as the slide's search leaves it at a meeting: posed by the slide.
            AdvanceSlide(i, time);
            var e = new BodyEvent { Kind = BodyEventKind.Impact, Time = time, Point = point, Normal = n2, Collider = next.Surface.Index };
            RestInCrease(lane, i, e, next.Collider);
            return;
        }
    }
}
