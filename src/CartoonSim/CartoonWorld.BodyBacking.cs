using System;
using System.Numerics;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// A body struck in a pair contact toward a body its support holds: the held body (resting, or sliding undeformed, on a
/// support the push would press it onto) takes the push as a collider does, so the struck body moves with it along the
/// push and the other body of the pair alone leaves. Shared as between free bodies, a light ball between a heavy box
/// landing on it and a box sliding on a platform was struck back and forth between them dozens of times at one instant,
/// each round losing only the restitution's share (an inelastic collapse bounded only by the push floor). And a body
/// squeezed in a pair contact against a third body it touches nearly head-on is pushed apart by moving the other body, as
/// far as that one has room before a body it faces.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// True when body <paramref name="i"/> touches (within <see cref="BackedDistance"/>), on its side facing
    /// <paramref name="direction"/>, a body other than <paramref name="other"/> that rests or slides undeformed on a support the push
    /// along <paramref name="direction"/> would press it onto (within 45 degrees of that support's normal); that body is
    /// <paramref name="held"/>. Poses are read at <paramref name="time"/>.
    /// </summary>
    private bool BackedByHeldBody(int i, int other, double time, Vector3 direction, out int held)
    {
        held = -1;
        if (i + 1 >= _adjStart.Length)
        {
            return false;
        }

        for (int k = _adjStart[i]; k < _adjStart[i + 1]; k++)
        {
            long key = _islandPairs[_adjPairs[k]];
            int j = (int)(key >> 32) == i ? (int)(uint)key : (int)(key >> 32);
            if (j == other || !HeldOnSupportAgainst(j, time, direction))
            {
                continue;
            }

            // Read where both are now: a held body behind the pair's instant is moved there first (bodies move only when
            // looked at); one that waits ahead of it is no backing yet.
            EnsureAt(j, time);
            if (_loopClock[j] != time)
            {
                continue;
            }

            var pair = new BodyPair { World = this, BodyA = i, BodyB = j, A = MakeBodyPath(i, time, false), B = MakeBodyPath(j, time, false) };
            if (pair.Distance(0.0, out _, out Vector3 normal) < BackedDistance && Vector3.Dot(normal, direction) < -0.1f)
            {
                held = j;
                return true;
            }
        }

        return false;
    }

    /// <summary>
    /// Measures body <paramref name="i"/>'s <paramref name="k"/>-th adjacent island body, when it is not
    /// <paramref name="other"/> and its clock is at <paramref name="time"/>: the distance and normal of the two posed there
    /// (none is moved there; <paramref name="near"/> is body <paramref name="i"/> posed there). False for a body that does
    /// not count, and for one proved at least <paramref name="within"/> away without measuring (the callers only look at
    /// nearer bodies).
    /// </summary>
    private bool NeighbourAtInstant(int k, int i, int other, double time, ref NearPose near, float within, out float distance, out Vector3 normal)
    {
        long key = _islandPairs[_adjPairs[k]];
        int j = (int)(key >> 32) == i ? (int)(uint)key : (int)(key >> 32);
        distance = float.PositiveInfinity;
        normal = default;
        // Only a body already at the pair's instant counts. Moved there first (as BackedByHeldBody moves a held body),
        // the 300-body ball pit threw a body at 38 m/s in step 68 (not traced further).
        if (j == other || _loopClock[j] != time)
        {
            return false;
        }

        if (!near.Posed)
        {
            near = new NearPose(MakeBodyPath(i, time, false));
        }

        BodyPath path = MakeBodyPath(j, time, false);
        path.PoseAt(0.0, out TrajectoryPose pose);
        // Every point of a body lies within its path's reach of its centre: with a quarter more and a centimetre to spare
        // (for a reach that is no strict bound, and GJK's tolerance), a body whose centre is further away than both reaches
        // and the distance asked for is no nearer than that, and GJK would only confirm it. In a crowd's island most of a
        // body's pairs are metres apart.
        double far = 1.25 * (near.Reach + path.Reach) + within + NearMargin;
        if (NearNeighbourCull && (pose.Center - near.Pose.Center).LengthSquared() > far * far)
        {
            return false;
        }

        // (The same distance as the pair's at local time 0: both paths posed at 0, then measured.)
        NeighbourDistances++;
        distance = BodyDistance(i, near.Pose, j, pose, out _, out normal);
        return true;
    }

    /// <summary>Slack (m) of <see cref="NeighbourAtInstant"/>'s proof that a body is too far to count.</summary>
    private const float NearMargin = 0.01f;

    /// <summary>Whether <see cref="NeighbourAtInstant"/> skips bodies proved too far (tests switch it off: every one is measured).</summary>
    internal bool NearNeighbourCull { get; set; } = true;

    /// <summary>Distances <see cref="NeighbourAtInstant"/> measured so far (diagnostics; not state).</summary>
    internal long NeighbourDistances;

    /// <summary>
    /// A body posed at an instant, with its path's reach: what <see cref="NeighbourAtInstant"/> measures its neighbours
    /// from, posed when the first neighbour is measured (default: not yet).
    /// </summary>
    private readonly struct NearPose
    {
        public readonly TrajectoryPose Pose;
        public readonly float Reach;
        public readonly bool Posed;

        public NearPose(in BodyPath path)
        {
            path.PoseAt(0.0, out Pose);
            Reach = path.Reach;
            Posed = true;
        }
    }

    /// <summary>
    /// How far (m, at most <paramref name="limit"/>) body <paramref name="i"/> can be pushed along the unit
    /// <paramref name="direction"/> before it reaches the middle of the contact skin of a body other than
    /// <paramref name="other"/> that the push closes on (their normal within 60 degrees of head-on), the gap read to first
    /// order (it closes by the cosine of that angle per metre pushed). Only bodies whose clock is at <paramref name="time"/>
    /// count (none is moved there).
    /// </summary>
    private float RoomAlong(int i, int other, double time, Vector3 direction, float limit)
    {
        float room = limit;
        if (i + 1 >= _adjStart.Length)
        {
            return room;
        }

        NearPose near = default;
        for (int k = _adjStart[i]; k < _adjStart[i + 1]; k++)
        {
            // (Only a body nearer than the room found so far changes it.)
            if (!NeighbourAtInstant(k, i, other, time, ref near, room, out float d, out Vector3 normal))
            {
                continue;
            }

            float approach = -Vector3.Dot(normal, direction);
            if (!(d < room) || !(approach > FacingHalfCos))
            {
                continue;
            }

            room = MathF.Min(room, MathF.Max(d - 0.5f * ContactTolerance, 0f) / approach);
        }

        return room;
    }

    /// <summary>
    /// True when body <paramref name="i"/> touches (within <see cref="BackedDistance"/>) a body other than
    /// <paramref name="other"/> nearly head-on along <paramref name="direction"/> (their normal within
    /// <see cref="FacingCos"/> of it): pushed along <paramref name="direction"/>, <paramref name="i"/> would be pushed into
    /// that body. Only bodies whose clock is at <paramref name="time"/> count (none is moved there).
    /// </summary>
    private bool SqueezedByFacingBody(int i, int other, double time, Vector3 direction)
    {
        if (i + 1 >= _adjStart.Length)
        {
            return false;
        }

        NearPose near = default;
        for (int k = _adjStart[i]; k < _adjStart[i + 1]; k++)
        {
            if (!NeighbourAtInstant(k, i, other, time, ref near, BackedDistance, out float d, out Vector3 normal))
            {
                continue;
            }

            if (d < BackedDistance && Vector3.Dot(normal, direction) < -FacingCos)
            {
                return true;
            }
        }

        return false;
    }

    /// <summary>
    /// How nearly head-on (the cosine of the angle between the push and the third body's normal) a body must touch a
    /// third body to count as squeezed between it and the pair's other body: within 14 degrees, as for a collider facing
    /// the primary head-on in a slot.
    /// </summary>
    private const float FacingCos = 0.9703f;

    /// <summary>
    /// The cosine of the widest angle (60 degrees) between a push and a third body's normal at which the push counts as
    /// closing on that body (<see cref="RoomAlong"/>).
    /// </summary>
    private const float FacingHalfCos = 0.5f;

    /// <summary>True when body <paramref name="j"/> rests or slides as a rigid body (<see cref="SlideHolds"/>) on a support that a push along <paramref name="direction"/> presses it onto.</summary>
    private bool HeldOnSupportAgainst(int j, double time, Vector3 direction)
    {
        Vector3 normal;
        switch (_body[j].Mode)
        {
            case BodyMode.Rest:
                normal = SurfaceFrameAt(_rest[j].Support, time).Rotate(_rest[j].Normal);
                break;
            case BodyMode.Slide when SlideHolds(j):
                normal = SurfaceFrameAt(_slide[j].Support, time).Rotate(_slide[j].Normal);
                break;
            default:
                return false;
        }

        return Vector3.Dot(direction, normal) < -0.7071f;
    }
}
