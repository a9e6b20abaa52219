using System.Numerics;

namespace CartoonSim.World;

/// <summary>
/// Take-off contact: after a body leaves a surface it is held out of that surface's plane while its free-space turn
/// and stretch would dig it in (a box turning as it takes off). The lift is zero once the free pose clears the plane,
/// and the body re-contacts the surface if it starts to come back while still lifted.
/// </summary>
internal struct LiftState
{
    public bool Active;

    /// <summary>The surface left; its anchor is a point of the contact plane.</summary>
    public Surface Surface;

    /// <summary>Unit plane normal (frame at take-off).</summary>
    public Vector3 Normal;

    /// <summary>The collider left (for the re-contact's events).</summary>
    public ColliderId Collider;

    /// <summary>
    /// How far the lift moves the centre per metre of overlap with the plane of unit normal <paramref name="normal"/>
    /// under <paramref name="gravity"/> (docs/model.md, "Decision (take-off lift)"): across gravity, the normal's part
    /// perpendicular to it over that part's squared length (so its dot with the normal is 1 and it clears the overlap
    /// exactly), where the normal points up at all and is at least 30 degrees from straight up; the normal itself
    /// otherwise (a wall across gravity, an overhang or a ceiling, where the normal raises nothing; a floor or a slope
    /// under 30 degrees, where moving across gravity would take more than twice the overlap). Its length is 1 to 2.
    /// </summary>
    public static Vector3 Direction(Vector3 normal, Vector3 gravity)
    {
        float g = gravity.Length();
        if (!(g > 0f))
        {
            return normal;
        }

        // The normal's part up (against gravity): lifting along the normal raises the centre by this per metre.
        Vector3 up = -gravity / g;
        float rise = Vector3.Dot(normal, up);
        if (!(rise > 0f))
        {
            return normal;
        }

        Vector3 across = normal - rise * up;
        float acrossSquared = across.LengthSquared();
        // (A whole lift of one reach then moves the centre at most two reaches: the motion bounds allow for that.)
        return acrossSquared >= 0.25f ? across / acrossSquared : normal;
    }

    /// <summary>1 + |<paramref name="direction"/>|: how many reaches from the unlifted centre a point of a lifted body may be (2 along the normal itself).</summary>
    public static float ReachFactor(Vector3 normal, Vector3 direction) => direction == normal ? 2f : 1f + direction.Length();
}
