using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

public sealed partial class CartoonWorld
{
    /// <summary>
    /// The velocity (m/s) at which sliding body <paramref name="i"/>'s centre moves with its shape at world time
    /// <paramref name="time"/>, on top of its path along the support (<see cref="SlidePose"/>): the lowest point kept on
    /// the support moves the centre along the normal by the change of the body's extent there, and in a crease the centre
    /// moves across it by the change of its extent toward the crease surface; differenced between the shape poses
    /// <paramref name="at"/> and <paramref name="after"/>, <see cref="CollisionTrajectory.VelocityStep"/> apart.
    /// </summary>
    /// <remarks>
    /// The contact search asks whether a touching pair closes from the centre's velocity and the shape's change about the
    /// centre, and adds this part where the path leaves the surface (<see cref="ColliderPair{T}.ApproachRate"/>). Without it, a stretched slide easing as friction slows it (taller, the centre rising to keep its
    /// lowest point on the floor) read its lowest corner as sinking at the rate the centre rises, so a hull's foot it
    /// touched with that corner, and was leaving at 0.24 m/s, read as closing: met at the slide's first instant, where
    /// the touch happened to round to no distance at all (60 Hz, not 30 Hz), and rested in a crease with it at 1.5 m/s
    /// (steady soak world dI4Cljw7NBH2).
    /// </remarks>
    private Vector3 SlideShapeShiftVelocity(int i, double time, in Affine at, in Affine after)
    {
        ref readonly SlideState sl = ref _slide[i];
        SurfaceFrame frame = SurfaceFrameAt(sl.Support, time);
        Vector3 n = frame.Rotate(sl.Normal);
        Vector3 shift = (CreaseExtentOf(i, after, n) - CreaseExtentOf(i, at, n)) * n;
        if (sl.HasCrease)
        {
            Vector3 m = frame.Rotate(sl.CreaseNormal);
            Vector3 across = AcrossCrease(n, m, out float sin);
            if (sin > 0f)
            {
                shift += ((CreaseExtentOf(i, after, m) - CreaseExtentOf(i, at, m)) / sin) * across;
            }
        }

        if (_deformation == DeformationMode.Planar)
        {
            shift.Z = 0f;
        }

        return shift * (float)(1.0 / CollisionTrajectory.VelocityStep);
    }
}
