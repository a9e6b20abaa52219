using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The separation peak: the contact normal of a round body (a sphere, a cylinder's side or rim) touching a collider's
/// vertex, found where the separation along a direction peaks. GJK measures that normal as the direction of its closest
/// points, which a stopped search leaves off by up to the square root of its stopping gap (the distance is flat in the
/// direction near its minimum): 0.1-0.8 mrad a centimetre apart with float support points, whatever the tolerance asked,
/// and where it stops follows the round-off of the pose, so one impact bounced differently with the step length that
/// brought the body there. The separation along n, s(n) = min over the body of n·x − max over the collider of n·y, peaks
/// at the contact normal, and its slope as n turns toward a tangent t is the difference of the two support points along
/// t (their envelope): the root of a quantity measured directly, to the support points' round-off over the body's radius,
/// where the peak itself is flat.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Half the window of turns (rad) searched for the peak about the normal given: GJK's normal is within 1.4 mrad.</summary>
    private const double PeakWindow = 4e-3;

    /// <summary>Bisections of the peak's window: 4e-3 / 2^32 rad, below the float resolution of a direction.</summary>
    private const int PeakBisections = 32;

    /// <summary>How near (m, per metre of the point's offset from the body's centre, plus one) the collider's support must be to the point it touches.</summary>
    private const float PeakVertexMatch = 1e-6f;

    /// <summary>Rounds of turns along the two tangents of a volume world (a planar world turns along its one in-plane tangent).</summary>
    private const int PeakRounds = 3;

    /// <summary>
    /// Turns <paramref name="normal"/>, the contact normal of body <paramref name="i"/> at <paramref name="pose"/> with
    /// collider <paramref name="c"/> at world time <paramref name="time"/> (its closest point <paramref name="onCollider"/>),
    /// onto the peak of the separation along each tangent where the collider touches with that one point over the whole
    /// window (its support that point: a vertex, or an edge seen end on in a planar world) and the body, a sphere or a
    /// round cylinder, with a round part (its support point different at both ends and the middle). A face of either (the
    /// peak a kink there, the normal given exact: a snapped face), an edge in a volume world (its support an end of the
    /// edge, not the point touched), or a slope that does not change sign in the window leaves the normal as it is.
    /// </summary>
    private void TurnOntoSeparationPeak(int i, in TrajectoryPose pose, int c, double time, Double3 onCollider, ref Vector3 normal)
    {
        ref readonly Shapes.ShapeDef shape = ref _shape[i];
        if (!(shape.Kind == Shapes.ShapeKind.Sphere || (shape.Kind == Shapes.ShapeKind.Cylinder && shape.Sides == 0)))
        {
            // A polytope body (a box, a prism, a hull) ends GJK on its exact closest features: its normal is exact.
            return;
        }

        ColliderPoseAt(c, time, out Double3 position, out Quaternion orientation);
        Vector3 relative = (position - pose.Center).ToVector3();
        var body = new MappedShape(_shape[i], pose.Local);
        var solid = new MappedShape(_colliderShape[c], Affine.FromRotationScale(orientation, Vector3.One, relative));
        bool planar = _deformation == DeformationMode.Planar;
        // The collider's support along the normal must be the point it touches: a vertex. (An edge's support is one of
        // its ends, and the slope measured from there is off by the edge's length times the tangent's part along it.)
        Vector3 touched = (onCollider - pose.Center).ToVector3();
        Vector3 support = solid.Support(normal);
        float apart = planar ? new Vector2(support.X - touched.X, support.Y - touched.Y).Length() : Vector3.Distance(support, touched);
        if (!(apart <= PeakVertexMatch * (1f + touched.Length())))
        {
            return;
        }

        Double3 n = new(normal);
        if (planar)
        {
            Double3 t = new(-n.Y, n.X, 0.0);
            if (TurnOntoPeakAlong(body, solid, ref n, ref t, planar: true))
            {
                normal = n.ToVector3();
            }

            return;
        }

        // Any tangent pair: the peak of a round body on a vertex is smooth, and turns along each in turn close on it.
        Double3 t1 = Math.Abs(n.X) < 0.6 ? Double3.Cross(n, new Double3(1.0, 0.0, 0.0)) : Double3.Cross(n, new Double3(0.0, 1.0, 0.0));
        t1 = (1.0 / Math.Sqrt(t1.LengthSquared())) * t1;
        bool turned = false;
        for (int round = 0; round < PeakRounds; round++)
        {
            bool any = TurnOntoPeakAlong(body, solid, ref n, ref t1, planar: false);
            Double3 t2 = Double3.Cross(n, t1);
            any |= TurnOntoPeakAlong(body, solid, ref n, ref t2, planar: false);
            t1 = Double3.Cross(t2, n);
            turned |= any;
            if (!any)
            {
                break;
            }
        }

        if (turned)
        {
            normal = n.ToVector3();
        }
    }

    /// <summary>
    /// Turns unit <paramref name="n"/> in its plane with unit tangent <paramref name="t"/> (both turned together) onto the
    /// angle within <see cref="PeakWindow"/> where the separation's slope changes sign from rising to falling; false, and
    /// both unchanged, when the supports are not a round body on one point of the collider or the slope does not change
    /// sign. (In a planar world the supports are compared in the plane: a prism's edge along z is one point there.)
    /// </summary>
    private static bool TurnOntoPeakAlong(in MappedShape body, in MappedShape solid, ref Double3 n, ref Double3 t, bool planar)
    {
        Double3 n0 = n;
        Double3 t0 = t;
        double lo = -PeakWindow;
        double hi = PeakWindow;
        double slopeLo = PeakSlope(body, solid, n0, t0, lo, out Vector3 bodyLo, out Vector3 solidLo);
        double slopeHi = PeakSlope(body, solid, n0, t0, hi, out Vector3 bodyHi, out Vector3 solidHi);
        PeakSlope(body, solid, n0, t0, 0.0, out Vector3 bodyMid, out Vector3 solidMid);
        if (!SamePoint(solidLo, solidHi, planar) || !SamePoint(solidLo, solidMid, planar) ||
            SamePoint(bodyLo, bodyHi, planar) || SamePoint(bodyLo, bodyMid, planar) || SamePoint(bodyMid, bodyHi, planar))
        {
            return false;
        }

        if (!(slopeLo > 0.0) || !(slopeHi < 0.0))
        {
            return false;
        }

        for (int k = 0; k < PeakBisections; k++)
        {
            double mid = 0.5 * (lo + hi);
            if (PeakSlope(body, solid, n0, t0, mid, out _, out _) > 0.0)
            {
                lo = mid;
            }
            else
            {
                hi = mid;
            }
        }

        double angle = 0.5 * (lo + hi);
        double cos = Math.Cos(angle);
        double sin = Math.Sin(angle);
        n = cos * n0 + sin * t0;
        t = cos * t0 - sin * n0;
        n = (1.0 / Math.Sqrt(n.LengthSquared())) * n;
        t = (1.0 / Math.Sqrt(t.LengthSquared())) * t;
        return true;
    }

    /// <summary>
    /// The slope of the separation along n0 turned by <paramref name="angle"/> toward t0, per radian: the body's support
    /// point against that direction minus the collider's along it, measured along the turned tangent (the supports returned).
    /// </summary>
    private static double PeakSlope(in MappedShape body, in MappedShape solid, Double3 n0, Double3 t0, double angle, out Vector3 onBody, out Vector3 onSolid)
    {
        double cos = Math.Cos(angle);
        double sin = Math.Sin(angle);
        Vector3 direction = (cos * n0 + sin * t0).ToVector3();
        onBody = body.Support(-direction);
        onSolid = solid.Support(direction);
        Double3 tangent = cos * t0 - sin * n0;
        return Double3.Dot(new Double3(onBody) - new Double3(onSolid), tangent);
    }

    /// <summary>Whether two support points are the same point (in the plane, in a planar world).</summary>
    private static bool SamePoint(Vector3 a, Vector3 b, bool planar) => a.X == b.X && a.Y == b.Y && (planar || a.Z == b.Z);
}
