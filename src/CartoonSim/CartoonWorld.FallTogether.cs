using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// Two free bodies that touch while they move together (their centres not closing, and apart at less than the push
/// floor: a stack started a few millimetres apart, falling) meet only because their free-space stretch grows about each
/// centre as they speed up: such a meeting is no impact. Both fly on undeformed (their stretch rate is 0 until each next meets something), so neither is pushed:
/// pushed apart fast enough to outrun the stretch, a light sphere under a heavy box was thrown into the platform at
/// 0.58 m/s at 3 ms (docs/model.md, "Decision (bodies falling together)").
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// Free bodies <paramref name="a"/> and <paramref name="b"/> (both states at <paramref name="time"/>), touching
    /// without closing, are made to fly undeformed when that opens the pair (the axis shrinks back to the rest length)
    /// and reaches no further into a collider; true when it did (nothing else to resolve), false with both as they were.
    /// </summary>
    private bool TryFallTogether(StepLane lane, int a, int b, double time)
    {
        if (!FallsFree(a) || !FallsFree(b) || !(Stretches(a) || Stretches(b)))
        {
            return false;
        }

        var pair = new BodyPair { World = this, BodyA = a, BodyB = b, A = MakeBodyPath(a, time, false), B = MakeBodyPath(b, time, false) };
        float before = pair.Distance(0.0, out _, out Vector3 n);
        if (_deformation == DeformationMode.Planar)
        {
            n.Z = 0f;
        }

        if (!(n.LengthSquared() > 0.5f))
        {
            return false;
        }

        n = Vector3.Normalize(n);
        // The centres closing along the normal is a real meeting (an impact or a landing), however slow; bodies that move
        // apart faster than the push floor are left to the pair contact (a crowd's bodies flying past each other).
        Vector3 relative = VelocityOf(a) - VelocityOf(b);
        if (!(Vector3.Dot(relative, n) >= 0f) || !(relative.Length() < MinPushSpeed))
        {
            return false;
        }

        var poseA = new TrajectoryPose { Center = CenterOf(a), Local = LocalPoseOf(a) };
        var poseB = new TrajectoryPose { Center = CenterOf(b), Local = LocalPoseOf(b) };
        float stretchA = _stretch[a], rateA = _stretchRate[a];
        float stretchB = _stretch[b], rateB = _stretchRate[b];
        HoldUndeformed(a);
        HoldUndeformed(b);
        pair = new BodyPair { World = this, BodyA = a, BodyB = b, A = MakeBodyPath(a, time, false), B = MakeBodyPath(b, time, false) };
        float after = pair.Distance(0.0, out _, out _);
        // The lateral scale grows back to 1 as the axis shrinks: kept only where that opens the pair and digs into nothing.
        if (after >= before && after >= 0.5f * ContactTolerance && !ReachesDeeperIntoCollider(lane, a, time, poseA) && !ReachesDeeperIntoCollider(lane, b, time, poseB))
        {
            // The pose changed at once: what was proved clear of colliders for the stretched shape is asked again.
            RebaseFree(a, time);
            RebaseFree(b, time);
            return true;
        }

        // Refused, both are exactly as they were (the segments were never re-based).
        _stretch[a] = stretchA;
        _stretchRate[a] = rateA;
        _stretch[b] = stretchB;
        _stretchRate[b] = rateB;
        return false;
    }

    /// <summary>True when body <paramref name="i"/> is in plain free flight (not driven, no take-off lift, no freed squash relaxing).</summary>
    private bool FallsFree(int i) => _body[i].Mode == BodyMode.FreeSpace && (_body[i].Flags & BodyFlags.Driven) == 0 && !_lift[i].Active && !_relax[i].Active;

    /// <summary>True when free body <paramref name="i"/> is stretched, or its stretch can change with its speed.</summary>
    private bool Stretches(int i) => _stretch[i] != 1f || (_stretchRate[i] != 0f && _maxStretch[i] != 1f);

    /// <summary>Free body <paramref name="i"/> flies on undeformed from now: no stretch, whatever its speed.</summary>
    private void HoldUndeformed(int i)
    {
        _stretchRate[i] = 0f;
        _stretch[i] = 1f;
    }

    /// <summary>Body <paramref name="i"/>, leaving free flight (or set moving anew), stretches again by its style.</summary>
    private void ReleaseStretch(int i) => _stretchRate[i] = _body[i].Style.StretchRate;
}
