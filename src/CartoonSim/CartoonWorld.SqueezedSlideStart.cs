using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// A collision that would end in a slide while its body lies inside a queued collider facing the surface it slides on
/// (the two form a slot narrower than the body there: it is squeezed between them). No slide can hold that pose: its
/// segment starts inside the queued collider, and its search meets it only as a contact already made. The queued contact
/// takes over at once instead, as it would at the slide's first instant (model.md, "Decision (a squeezed slide start)").
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// Hands colliding body <paramref name="i"/>, whose collision (primary normal <paramref name="n"/>) ends at
    /// <paramref name="time"/> in a slide at world velocity <paramref name="velocity"/>, to the first queued collider
    /// facing the primary that its end pose lies inside by more than the contact tolerance. False (the queue untouched)
    /// when there is none.
    /// </summary>
    private bool TakeOverSqueezedSlide(StepLane lane, int i, double time, Vector3 n, Vector3 velocity, ColliderId collider)
    {
        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        ref PendingContacts pending = ref _pending[i];
        for (int k = 0; k < pending.Count; k++)
        {
            PendingContact next = pending[k];
            if (!IsLiveCollider(next.Surface))
            {
                continue;
            }

            SurfaceFrame f = SurfaceFrameAt(next.Surface, time);
            Vector3 n2 = f.Rotate(next.Normal);
            if (!(Vector3.Dot(n2, n) < SlotFacing) || !(ColliderDistance(i, pose, next.Surface.Index, time, out _, out _) < -ContactTolerance))
            {
                continue;
            }

            // Served from this entry on: the ones before it the slide would have dropped too.
            for (int drop = 0; drop <= k; drop++)
            {
                pending.RemoveFirst();
            }

            ref BodyState b = ref _body[i];
            b.Mode = BodyMode.FreeSpace;
            SetVelocityState(i, velocity);
            RebaseFree(i, time);
            lane.Push(new CartoonEvent(CartoonEventKind.TakeOff, Handle(i), collider, time, CenterOf(i).ToVector3(), n, velocity.Length()));
            Vector3 deepest = ShapeSupport.SupportPatchWorld(_shape[i], LocalPoseOf(i), -n2);
            Double3 lowest = CenterOf(i) + deepest;
            float gap = (float)Double3.Dot(lowest - f.Origin, n2);
            Double3 point = lowest - gap * n2;
            BeginCollision(lane, i, time, point, n2, RebasedSurface(next.Surface, point, time), next.Collider);
            return true;
        }

        return false;
    }
}
