using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The side a body re-velocitied out of a contact is pushed to. <c>SetVelocity</c>/<c>AddVelocity</c> on a body at
/// rest, sliding or in a collision stretch and turn it at once onto the new velocity, and a velocity into the surface
/// it was on stretches it into that collider. The shortest way out of the collider can then run through the collider's
/// side, off the surface: a cylinder standing on a box near its edge, set moving at 8 m/s into the box, was pushed
/// 0.26 m sideways off the top, beside the box, into an 11 cm gap by a hull narrower than itself, and was 9 cm in the
/// hull as its collisions there squashed it back (soak world cTy9prlvozf1). It leaves that collider along the contact's
/// normal instead, back to the side it was on.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// The collider body <paramref name="i"/> is in contact with (its rest or slide support, its collision's primary)
    /// and that contact's unit normal now, away from it; -1 in free flight or on a body or a removed collider.
    /// </summary>
    private int ContactCollider(int i, out Vector3 normal)
    {
        normal = default;
        Surface surface;
        Vector3 n;
        switch (_body[i].Mode)
        {
            case BodyMode.Rest:
                surface = _rest[i].Support;
                n = _rest[i].Normal;
                break;
            case BodyMode.Slide:
                surface = _slide[i].Support;
                n = _slide[i].Normal;
                break;
            case BodyMode.Collision:
                surface = _collision[i].Surface;
                n = _collision[i].Normal;
                break;
            default:
                return -1;
        }

        if (surface.Kind != SurfaceKind.Collider || surface.IsBody || !SurfaceAlive(surface))
        {
            return -1;
        }

        normal = SurfaceFrameAt(surface, ClockOf(i)).Rotate(n);
        if (_deformation == DeformationMode.Planar)
        {
            normal.Z = 0f;
        }

        float length = normal.Length();
        if (!(length > 0.5f))
        {
            return -1;
        }

        normal /= length;
        return surface.Index;
    }

    /// <summary>
    /// The push of body <paramref name="i"/> at <paramref name="pose"/> along unit <paramref name="normal"/> that leaves
    /// it just clear of box or hull <paramref name="c"/> (past the plane across the normal that bounds the collider),
    /// plus half the contact skin, as every push out leaves a body.
    /// </summary>
    private float ReleaseSidePush(int i, in TrajectoryPose pose, int c, double time, Vector3 normal)
    {
        ColliderPoseAt(c, time, out Double3 position, out Quaternion orientation);
        var body = new MappedShape(_shape[i], pose.Local);
        var solid = new MappedShape(_colliderShape[c], Affine.FromRotationScale(orientation, Vector3.One, (position - pose.Center).ToVector3()));
        return DirectionalPenetration.Depth(body, solid, normal) + 0.5f * ContactTolerance;
    }
}
