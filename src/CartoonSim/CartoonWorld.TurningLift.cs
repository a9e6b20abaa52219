using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The take-off lift off a turning collider. The lift's plane turns with the collider through each prediction
/// (<see cref="FreeTrajectory.LiftPlaneAt"/>), so the lift holds off a collider turning at any rate, a tilting paddle or
/// a flipper as well as a slowly turning box (docs/model.md, "Decision (take-off lift)"). Carried unturned, the plane
/// was off the collider's by the turn times the distance along it: refused off a collider whose turn moved it by more
/// than 1e-6 m in 1/60 s, a cylinder hanging under a box turning at 1e-4 rad/s was met again by its growing stretch
/// at its take-off point, over and over, and never fell.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// How far (m) from the turning centre of the lift's surface <paramref name="s"/> a point the lift of body
    /// <paramref name="i"/> reads may lie (<paramref name="frame"/> is the surface's frame now): the collider's bounding radius (or, off a frame, its anchor's distance from
    /// the pivot) plus four of the body's reaches (the anchor is within one of the unlifted centre at take-off, the lifted
    /// pose's points within three). The plane under the body moves by at most the turn times this.
    /// </summary>
    private float LiftTurnArm(int i, in Surface s, in SurfaceFrame frame)
    {
        float reach = 4f * _body[i].BoundingRadius * _body[i].MaxScale(_deformation);
        if (s.Kind == SurfaceKind.Collider && !s.IsBody && SurfaceAlive(s))
        {
            return _colliders[s.Index].BoundingRadius + reach;
        }

        return frame.PivotOffset.Length() + reach;
    }
}
