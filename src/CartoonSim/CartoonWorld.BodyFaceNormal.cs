using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Shapes;

namespace CartoonSim;

/// <summary>
/// The body's own flat face gives its exact normal: where a collider's vertex or edge touches a face of the body (a box's
/// face, a cylinder's cap, a hull's face), the face's normal replaces GJK's, as a collider's face does
/// (<see cref="SnapToFace"/>).
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Above this cosine between GJK's direction and a face's normal (in the body's local frame) the face is tried.</summary>
    private const float BodyFaceCosine = 0.9999f;

    /// <summary>
    /// Replaces <paramref name="normal"/> (toward body <paramref name="i"/>, posed by <paramref name="bodyLocal"/>) by the
    /// normal of the body's face it lies within float noise of, where the separation along that normal is the distance:
    /// the closest point of the body then lies on that face, and the distance is measured along it. GJK's direction carries
    /// the round-off of the closest points divided by the gap (a few microradians measured a centimetre apart), and at a
    /// head-on hit that is a speed along the surface of a few 1e-6 of the approach, which the bounce floor turns into a
    /// direction: a cylinder meeting a hull's vertex cap first at 12.4 m/s left with its axis 0.026 rad or 0.046 rad off
    /// the normal as the step length changed, its collision turning about the contact point 2.2 mm apart (steady soak
    /// world ae7TCAkCAPL1). The face's normal follows the body's pose only.
    /// </summary>
    private void SnapToBodyFace(int i, in Affine bodyLocal, int c, Quaternion orientation, Vector3 colliderCenter, ref Vector3 normal, ref float distance)
    {
        ref readonly ShapeDef shape = ref _shape[i];
        // A face of local normal f has the world normal M^-T f; it points along -normal where f lies along M^T (-normal).
        Vector3 d = bodyLocal.TransposeMultiply(-normal);
        float length = d.Length();
        if (!(length > 0f))
        {
            return;
        }

        d /= length;
        Vector3 face;
        switch (shape.Kind)
        {
            case ShapeKind.Box:
            {
                int axis = MathF.Abs(d.X) >= MathF.Abs(d.Y) ? (MathF.Abs(d.X) >= MathF.Abs(d.Z) ? 0 : 2) : (MathF.Abs(d.Y) >= MathF.Abs(d.Z) ? 1 : 2);
                face = Vector3.Zero;
                face[axis] = d[axis] >= 0f ? 1f : -1f;
                break;
            }

            case ShapeKind.Cylinder:
                // The caps (a prism's sides are left to GJK).
                face = new Vector3(d.X >= 0f ? 1f : -1f, 0f, 0f);
                break;
            case ShapeKind.Hull when shape.Hull is { } hull:
            {
                int best = hull.NearestFace(d, BodyFaceCosine);
                if (best < 0)
                {
                    return;
                }

                face = hull.FacePlanes[best].Normal;
                break;
            }

            default:
                return;
        }

        if (Vector3.Dot(face, d) < BodyFaceCosine)
        {
            return;
        }

        // M^-T f with M = R S: the columns are R e_k s_k, so M^-T f = sum f_k (column k) / s_k^2.
        Vector3 outward = face.X * bodyLocal.X / bodyLocal.X.LengthSquared() + face.Y * bodyLocal.Y / bodyLocal.Y.LengthSquared() +
                          face.Z * bodyLocal.Z / bodyLocal.Z.LengthSquared();
        if (!(outward.LengthSquared() > 0f))
        {
            return;
        }

        Vector3 snapped = -Vector3.Normalize(outward);
        if (_deformation == DeformationMode.Planar && MathF.Abs(snapped.Z) > 1e-6f)
        {
            return;
        }

        Vector3 deepest = ShapeSupport.SupportPatchWorld(shape, bodyLocal, -snapped);
        Vector3 nearest = ShapeSupport.SupportWorld(_colliderShape[c], Affine.FromRotationScale(orientation, Vector3.One, colliderCenter), snapped);
        float separation = Vector3.Dot(deepest - nearest, snapped);
        // The separation along any direction is at most the distance; along the face's normal it is the distance where the
        // collider's nearest point faces the face (not past its edge, where the distance is to the edge). As in SnapToFace.
        float slack = 1e-4f * MathF.Abs(distance) + 1e-6f * (_colliders[c].BoundingRadius + _body[i].BoundingRadius * MathF.Max(1f, _body[i].Style.MaxStretch));
        if (separation < distance - slack)
        {
            return;
        }

        normal = snapped;
        distance = separation;
    }
}
