using System;
using System.Numerics;
using CartoonSim.Geometry;
using CartoonSim.Model;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The room a squash has: a body squashing against its primary grows across the normal (paper §3.1, the lateral scale
/// 1/s in the plane, 1/sqrt s in volume). Between two queued surfaces that face each other across that growth (a pocket
/// under an overhang, a tunnel), or that close a pocket with the primary (a wall and an overhang both leaning over a
/// slope), it cannot grow wider than the room between them: the pushes out of pending planes can serve one or the
/// other, not both, and the body was held in both. Once the body fills the room, its squash holds there
/// (<see cref="CollisionInterpolation.HoldAt"/>) until the stretch half rises past it (model.md, "Decision (the squash
/// fills its room)").
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Two pending planes whose normals' dot product is below this face each other (within 14 degrees of opposite: a hull's face and another hull's vertex plane 12 degrees off, soak world atKI2SNgIeX1; the squeezed push reads them so too).</summary>
    private const float FacingPlanes = -0.97f;

    /// <summary>
    /// A pending plane standing within this cosine of upright on the primary (30 degrees) bounds the squash's growth
    /// across it: the push out of it runs along the primary, not off it.
    /// </summary>
    private const float UprightOnPrimary = 0.5f;

    /// <summary>Halvings of the stretch interval when the stretch that fills the room is searched (2^-20 of the squash depth).</summary>
    private const int RoomHalvings = 20;

    /// <summary>Poses sampled along the held squash, from the queuing to the release, whose room is checked.</summary>
    private const int RoomSamples = 8;

    /// <summary>
    /// Colliding body <paramref name="i"/> has just queued pending contact <paramref name="queued"/> at
    /// <paramref name="time"/> (its pose is at that time): where that plane and another queued plane face each other and
    /// the squash still to come would make the body wider between them than the room they leave, the squash holds at
    /// the stretch that fills the room (at once, when it already does), and gives way where the room narrows.
    /// </summary>
    private void HoldSquashInRoom(int i, int queued, double time)
    {
        ref CollisionState c = ref _collision[i];
        CollisionInterpolation k = c.Interpolation;
        float tau = (float)(time - c.StartTime);
        float s = _stretch[i];
        // Only while squashing deeper (in the stretch half the body narrows across the normal), and never above the
        // take-off stretch, so the collision still ends on it.
        float now = MathF.Min(s, k.StretchOut);
        float held = k.HoldAt(tau);
        if (!(tau < k.TimeMid) || !(k.StretchMid < now))
        {
            return;
        }

        ref readonly PendingContacts pending = ref _pending[i];
        PendingContact added = pending[queued];
        if (added.Surface.IsBody)
        {
            // A queued body is no plane (it moves on its own; the pair's time of impact keeps the two apart).
            return;
        }

        Vector3 primary = SurfaceFrameAt(c.Surface, time).Rotate(c.Normal);
        // Where the body is now it may squash down to the stretch that fills the room, never rising above its stretch
        // now (no jump).
        float from = held;
        bool facing = false;
        for (int j = 0; j < pending.Count; j++)
        {
            PendingContact other = pending[j];
            if (j != queued && !other.Surface.IsBody)
            {
                float fit = PairRoomFit(i, added, other, primary, time, CenterOf(i), OrientationOf(i), s, k.StretchMid, now, out bool bounds);
                facing |= bounds;
                from = MathF.Max(from, fit);
            }
        }

        if (!facing)
        {
            return;
        }

        // The turn still to come carries the body along the two planes (they need not be parallel: a pocket under an
        // overhang narrows toward the face the body squashes on) and turns it across them. The poses the held squash plays
        // until the stretch half rises past it are sampled, and each records the least stretch that fits there.
        Span<float> needAt = stackalloc float[RoomSamples * (PendingContacts.Capacity - 1)];
        Span<float> needFit = stackalloc float[RoomSamples * (PendingContacts.Capacity - 1)];
        int needs = 0;
        float most = 0f;
        float until = ReleaseTime(k, from);
        c.Interpolation = k with { HoldFrom = from, HoldStart = tau, HoldRate = 0f, HoldTop = 0f };
        for (int m = 1; m <= RoomSamples && until > tau; m++)
        {
            float at = tau + (until - tau) * m / RoomSamples;
            CollisionPose(i, c.StartTime + at, out TrajectoryPose pose, out Quaternion q, out float sAt, pushOut: false);
            for (int j = 0; j < pending.Count; j++)
            {
                PendingContact other = pending[j];
                if (j == queued || other.Surface.IsBody)
                {
                    continue;
                }

                float fit = PairRoomFit(i, added, other, primary, c.StartTime + at, pose.Center, q, sAt, sAt, k.StretchOut, out bool bounds);
                if (bounds && fit > from && needs < needAt.Length)
                {
                    needAt[needs] = at;
                    needFit[needs++] = fit;
                    most = MathF.Max(most, fit);
                }
            }
        }

        c.Interpolation = k;
        // The hold stands at once as high as those poses need, up to the stretch the body has now (no jump); above that it
        // rises linearly from now (the body giving way) to reach each need by its time, up to the highest. A hold already
        // rising for another pair keeps rising at least as fast, to at least its top.
        from = MathF.Max(from, MathF.Min(most, now));
        float rate = k.HoldRate, top = MathF.Max(k.HoldTop, MathF.Max(from, most));
        for (int n = 0; n < needs; n++)
        {
            if (needFit[n] > from)
            {
                rate = MathF.Max(rate, (needFit[n] - from) / (needAt[n] - tau));
            }
        }

        if (from > held || rate > k.HoldRate)
        {
            c.Interpolation = k with { HoldFrom = from, HoldStart = tau, HoldRate = rate, HoldTop = rate > 0f ? top : 0f };
        }
    }

    /// <summary>
    /// The least stretch in [<paramref name="low"/>, <paramref name="high"/>] at which body <paramref name="i"/> (centre
    /// <paramref name="center"/>, orientation <paramref name="q"/>, stretch <paramref name="s"/> at <paramref name="time"/>)
    /// fits between pending planes <paramref name="a"/> and <paramref name="b"/> of a squash on the primary with unit
    /// normal <paramref name="primary"/> (0 when it fits at <paramref name="low"/>); <paramref name="bounds"/> is false
    /// (and the result 0) when the two do not bound its growth: neither face each other across it
    /// (<see cref="FaceAcrossGrowth"/>) nor close a pocket with the primary (<see cref="ClosePocket"/>).
    /// </summary>
    private float PairRoomFit(int i, in PendingContact a, in PendingContact b, Vector3 primary, double time, Double3 center, Quaternion q, float s, float low, float high, out bool bounds)
    {
        Vector3 na = SurfaceFrameAt(a.Surface, time).Rotate(a.Normal);
        Vector3 nb = SurfaceFrameAt(b.Surface, time).Rotate(b.Normal);
        bounds = true;
        if (FaceAcrossGrowth(na, nb, primary))
        {
            return RoomFit(i, a.Surface, a.Normal, b.Surface, b.Normal, time, center, q, s, low, high);
        }

        if (ClosePocket(na, nb, primary, out Vector3 along))
        {
            return PocketFit(i, a.Surface, a.Normal, b.Surface, b.Normal, time, center, q, s, primary, along, low, high);
        }

        bounds = false;
        return 0f;
    }

    /// <summary>
    /// True when pending planes with unit normals <paramref name="na"/> and <paramref name="nb"/> bound the growth of a
    /// squash on a primary with unit normal <paramref name="primary"/>: they face each other (<see cref="FacingPlanes"/>),
    /// or, both standing near upright on the primary (<see cref="UprightOnPrimary"/>), they face each other across it,
    /// where the body grows (a hull's vertex plane square to the primary and a wall 15 degrees off it, soak world
    /// <c>0H_rSvHXwx_2</c>).
    /// </summary>
    private static bool FaceAcrossGrowth(Vector3 na, Vector3 nb, Vector3 primary)
    {
        if (Vector3.Dot(na, nb) < FacingPlanes)
        {
            return true;
        }

        float ca = Vector3.Dot(na, primary), cb = Vector3.Dot(nb, primary);
        if (!(MathF.Abs(ca) < UprightOnPrimary) || !(MathF.Abs(cb) < UprightOnPrimary))
        {
            return false;
        }

        Vector3 pa = na - (ca * primary), pb = nb - (cb * primary);
        return Vector3.Dot(pa, pb) < FacingPlanes * MathF.Sqrt(pa.LengthSquared() * pb.LengthSquared());
    }

    /// <summary>
    /// The least share of a pending plane's normal that must lie along the primary's surface for its push there to bound
    /// the squash's growth (15 degrees off parallel to the primary): a plane nearly parallel to it (a ceiling over a
    /// floor) bounds the body's thickness, which squashing only lessens.
    /// </summary>
    private const float PocketSide = 0.26f;

    /// <summary>
    /// True when pending planes with unit normals <paramref name="na"/> and <paramref name="nb"/>, leaning any way, close
    /// a pocket with a primary of unit normal <paramref name="primary"/> across the squash's growth: their parts along the
    /// primary's surface face each other (<see cref="FacingPlanes"/>, each at least <see cref="PocketSide"/>), and no push
    /// off the primary opens both (the three normals add up to nothing with positive weights). A wall leaning over a
    /// slope and a box's bottom face over the same slope 29 degrees off facing it (soak world <c>5LjJ1VsQ6SY2</c>): the
    /// push along the slope out of one runs into the other, the push off the slope into both. <paramref name="along"/>
    /// is the unit direction along the primary's surface that opens plane a's gap (and closes b's).
    /// </summary>
    private static bool ClosePocket(Vector3 na, Vector3 nb, Vector3 primary, out Vector3 along)
    {
        float ca = Vector3.Dot(na, primary), cb = Vector3.Dot(nb, primary);
        Vector3 pa = na - (ca * primary), pb = nb - (cb * primary);
        float la = pa.Length(), lb = pb.Length();
        along = Vector3.Zero;
        if (!(la > PocketSide) || !(lb > PocketSide) || !(Vector3.Dot(pa, pb) < FacingPlanes * la * lb) || !((ca * lb) + (cb * la) <= 0f))
        {
            return false;
        }

        along = Vector3.Normalize((pa / la) - (pb / lb));
        return true;
    }

    /// <summary>
    /// <see cref="RoomFit"/> for planes closing a pocket with the primary (<see cref="ClosePocket"/>): the body, kept on
    /// the primary (its lowest point held as the stretch changes from <paramref name="s"/>, where it touches), fits at a
    /// stretch when some shift along the primary's surface (unit <paramref name="along"/>, opening plane a) clears both
    /// planes: the gaps to them, each read along the surface, add up to no less than 0.
    /// </summary>
    private float PocketFit(int i, in Surface a, Vector3 localA, in Surface b, Vector3 localB, double time, Double3 center, Quaternion q, float s, Vector3 primary, Vector3 along, float low, float high)
    {
        SurfaceFrame fa = SurfaceFrameAt(a, time);
        SurfaceFrame fb = SurfaceFrameAt(b, time);
        Vector3 na = fa.Rotate(localA);
        Vector3 nb = fb.Rotate(localB);
        float ua = Vector3.Dot(na, along), ub = -Vector3.Dot(nb, along);
        float ca = Vector3.Dot(na, primary), cb = Vector3.Dot(nb, primary);
        float lowest = LowestAbove(i, q, s, primary);
        if (PocketSlack(i, center, q, low, na, fa.Origin, nb, fb.Origin, ua, ub, ca, cb, primary, lowest) >= 0f)
        {
            return 0f;
        }

        if (PocketSlack(i, center, q, high, na, fa.Origin, nb, fb.Origin, ua, ub, ca, cb, primary, lowest) < 0f)
        {
            return high;
        }

        // The slack grows with the stretch (the lateral scale shrinks): halve onto the least that fits.
        float lo = low, hi = high;
        for (int h = 0; h < RoomHalvings; h++)
        {
            float mid = 0.5f * (lo + hi);
            if (PocketSlack(i, center, q, mid, na, fa.Origin, nb, fb.Origin, ua, ub, ca, cb, primary, lowest) < 0f)
            {
                lo = mid;
            }
            else
            {
                hi = mid;
            }
        }

        return hi;
    }

    /// <summary>
    /// How far along the primary's surface body <paramref name="i"/> at stretch <paramref name="s"/> could shift and
    /// still clear both pocket planes (m; negative where it fits nowhere): its centre dropped onto the primary by how much
    /// its lowest point rose above <paramref name="lowest"/> (the lowest point's height at the reference stretch), then
    /// each plane's gap divided by how fast a shift along the surface opens it.
    /// </summary>
    private float PocketSlack(int i, Double3 center, Quaternion q, float s, Vector3 na, Double3 oa, Vector3 nb, Double3 ob, float ua, float ub, float ca, float cb, Vector3 primary, float lowest)
    {
        var local = Affine.FromRotationScale(q, Stretch.Scale(s, _deformation), Vector3.Zero);
        float drop = LowestAbove(i, q, s, primary) - lowest;
        float ga = PlaneGap(i, center, local, na, oa) - (drop * ca);
        float gb = PlaneGap(i, center, local, nb, ob) - (drop * cb);
        return (ga / ua) + (gb / ub);
    }

    /// <summary>Height of body <paramref name="i"/>'s lowest point along unit <paramref name="up"/> above its centre (m, negative), in orientation <paramref name="q"/> at stretch <paramref name="s"/>.</summary>
    private float LowestAbove(int i, Quaternion q, float s, Vector3 up)
    {
        var pose = Affine.FromRotationScale(q, Stretch.Scale(s, _deformation), Vector3.Zero);
        return Vector3.Dot(ShapeSupport.SupportWorld(_shape[i], pose, -up), up);
    }

    /// <summary>
    /// The least stretch in [<paramref name="low"/>, <paramref name="high"/>] at which body <paramref name="i"/>, with
    /// centre <paramref name="center"/>, orientation <paramref name="q"/> and stretch <paramref name="s"/> at
    /// <paramref name="time"/>, fits between the two facing pending planes (surface and normal of each, as queued): its
    /// extent along their mean normal no more than that extent plus the gaps it leaves to both (each read along its own
    /// normal, within 8 degrees of that axis). 0 (no hold) when it fits at <paramref name="low"/>, <paramref name="high"/>
    /// when it fits nowhere in the interval.
    /// </summary>
    private float RoomFit(int i, in Surface a, Vector3 localA, in Surface b, Vector3 localB, double time, Double3 center, Quaternion q, float s, float low, float high)
    {
        SurfaceFrame fa = SurfaceFrameAt(a, time);
        SurfaceFrame fb = SurfaceFrameAt(b, time);
        Vector3 na = fa.Rotate(localA);
        Vector3 nb = fb.Rotate(localB);
        Vector3 axis = na - nb;
        if (_deformation == DeformationMode.Planar)
        {
            axis.Z = 0f;
        }

        axis = Vector3.Normalize(axis);
        var local = Affine.FromRotationScale(q, Stretch.Scale(s, _deformation), Vector3.Zero);
        float room = ExtentAlong(i, q, s, axis) + PlaneGap(i, center, local, na, fa.Origin) + PlaneGap(i, center, local, nb, fb.Origin);
        if (!(room > 0f) || !(ExtentAlong(i, q, low, axis) > room))
        {
            // Crossed planes (no room at all: nothing a stretch can fit), or it fits at the low end already.
            return 0f;
        }

        if (ExtentAlong(i, q, high, axis) > room)
        {
            return high;
        }

        // The extent grows as the stretch falls (the lateral scale 1/s or 1/sqrt s): halve onto the least that fits.
        float lo = low, hi = high;
        for (int h = 0; h < RoomHalvings; h++)
        {
            float mid = 0.5f * (lo + hi);
            if (ExtentAlong(i, q, mid, axis) > room)
            {
                lo = mid;
            }
            else
            {
                hi = mid;
            }
        }

        return hi;
    }

    /// <summary>
    /// The local time at which collision interpolation <paramref name="k"/>'s stretch half rises past
    /// <paramref name="hold"/> (its end when the take-off stretch is no higher).
    /// </summary>
    private static float ReleaseTime(in CollisionInterpolation k, float hold)
    {
        float depth = k.StretchOut - k.StretchMid;
        if (!(k.OmegaOut > 0f) || !(depth > 0f) || !(hold < k.StretchOut))
        {
            return k.TimeOut;
        }

        // s = s_out - (s_out - s_mid) cos(w_out (t - t_mid)) = hold.
        float cos = Math.Clamp((k.StretchOut - hold) / depth, 0f, 1f);
        return MathF.Min(k.TimeMid + MathF.Acos(cos) / k.OmegaOut, k.TimeOut);
    }

    /// <summary>How far body <paramref name="i"/> (centre <paramref name="center"/>, local pose <paramref name="local"/>) is clear of the plane through <paramref name="origin"/> with normal <paramref name="n"/> (m; negative inside).</summary>
    private float PlaneGap(int i, Double3 center, in Affine local, Vector3 n, Double3 origin)
    {
        Vector3 support = ShapeSupport.SupportWorld(_shape[i], local, -n);
        return (float)Double3.Dot(center - origin, n) + Vector3.Dot(support, n);
    }

    /// <summary>Body <paramref name="i"/>'s full extent along unit <paramref name="axis"/> in orientation <paramref name="q"/> at stretch <paramref name="s"/> (m).</summary>
    private float ExtentAlong(int i, Quaternion q, float s, Vector3 axis)
    {
        var pose = Affine.FromRotationScale(q, Stretch.Scale(s, _deformation), Vector3.Zero);
        return Vector3.Dot(ShapeSupport.SupportWorld(_shape[i], pose, axis) - ShapeSupport.SupportWorld(_shape[i], pose, -axis), axis);
    }
}
