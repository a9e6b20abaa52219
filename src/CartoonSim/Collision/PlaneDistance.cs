using System.Numerics;
using System.Runtime.CompilerServices;

namespace CartoonSim.Collision;

/// <summary>A static half-space collider: solid where Normal·x &lt;= Offset; Normal is unit and points out of the solid.</summary>
internal struct HalfSpace
{
    /// <summary>Unit outward normal (away from the solid, toward free space).</summary>
    public Vector3 Normal;
    /// <summary>Plane offset in metres: the surface is Normal·x = Offset.</summary>
    public float Offset;

    /// <summary>Creates a half-space; <paramref name="normal"/> must be unit length.</summary>
    public HalfSpace(Vector3 normal, float offset)
    {
        Normal = normal;
        Offset = offset;
    }
}

/// <summary>Analytic distance from a convex body to a half-space: no iteration, exact up to one support query.</summary>
internal static class PlaneDistance
{
    /// <summary>
    /// Signed distance from <paramref name="body"/> to the half-space's surface: dot(n, support(-n)) - offset, negative
    /// when penetrating. <paramref name="pointOnBody"/> is the body's lowest point along n (the support point).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static float Signed<T>(in T body, in HalfSpace plane, out Vector3 pointOnBody)
        where T : struct, IConvex
    {
        pointOnBody = body.Support(-plane.Normal);
        return Vector3.Dot(plane.Normal, pointOnBody) - plane.Offset;
    }

    /// <summary>The same query as a <see cref="DistanceResult"/> with A = body, B = half-space (normal from plane to body).</summary>
    public static DistanceResult Distance<T>(in T body, in HalfSpace plane)
        where T : struct, IConvex
    {
        float d = Signed(body, plane, out Vector3 p);
        return new DistanceResult
        {
            Distance = d > 0f ? d : 0f,
            PointA = p,
            PointB = p - d * plane.Normal,
            Normal = plane.Normal,
            Overlap = d <= 0f,
            Iterations = 1,
        };
    }
}
