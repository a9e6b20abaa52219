using System;
using System.Numerics;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// Rest in a crease: two surfaces that together hold a body against gravity, where neither may alone (a steep slope and
/// the wall it runs down into, or two steep slopes of a V). Gravity, across the line the two share, must press the body
/// into both (a positive combination of their normals takes it up), and along that line friction must hold it. A body
/// that slides slowly into such a crease rests there (<see cref="RestInCrease"/>), and a rest whose own support friction
/// cannot hold is kept while it still touches a second collider that makes such a crease with it (model.md, "Decision
/// (a rest in a crease)").
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// True when gravity across the line that surfaces of unit normals <paramref name="n1"/> and <paramref name="n2"/>
    /// (world) share presses a body into both: a positive combination of the two normals takes it up, each share above
    /// <paramref name="share"/> times the gravity's length (negative for a little slack). False for (nearly) parallel surfaces.
    /// </summary>
    internal bool CreaseCarries(Vector3 n1, Vector3 n2, float share)
    {
        float sin = Vector3.Cross(n1, n2).Length();
        if (sin < 1e-3f)
        {
            // Parallel surfaces share no line (and facing ones hold nothing up).
            return false;
        }

        // -g across the line = a n1 + b n2: dotting with n1 and n2 gives a + b c = p1 and a c + b = p2 (c = n1.n2), so
        // a and b are (p1 - c p2) and (p2 - c p1) over 1 - c^2 = sin^2. Both must be positive: each surface pushes.
        float p1 = -Vector3.Dot(_gravity, n1), p2 = -Vector3.Dot(_gravity, n2), c = Vector3.Dot(n1, n2);
        float floor = share * _gravity.Length() * sin * sin;
        return p1 - c * p2 > floor && p2 - c * p1 > floor;
    }

    /// <summary>
    /// True when surfaces of unit normals <paramref name="n1"/> and <paramref name="n2"/> (world) together hold a body of
    /// friction <paramref name="friction"/> at rest: <see cref="CreaseCarries"/> (within a little slack) and, along the
    /// line they share, gravity within friction (with <see cref="LevelSlope"/> as slack, as the rest's own test has it,
    /// so a rest the crease rule makes is not let go at once).
    /// </summary>
    internal bool CreaseHolds(Vector3 n1, Vector3 n2, float friction)
    {
        if (!CreaseCarries(n1, n2, -1e-4f))
        {
            return false;
        }

        Vector3 line = Vector3.Normalize(Vector3.Cross(n1, n2));
        float along = MathF.Abs(Vector3.Dot(_gravity, line));
        float pressed = (_gravity - Vector3.Dot(_gravity, line) * line).Length();
        return along <= (friction + LevelSlope) * pressed + 1e-6f;
    }

    /// <summary>
    /// True when body <paramref name="i"/>, sliding with acceleration <paramref name="slide"/> (world), meets a surface of
    /// unit normal <paramref name="n"/> (world) at <paramref name="approach"/> (m/s, into it) so slowly that its bounce
    /// would not be visible against the slide's own push into that surface (a wall gravity does not press, pressed
    /// through the slope): the rise r v over that push is under <see cref="VisibleBounceHeight"/> (for a never-rest style,
    /// the bounce is under the bounce floor). Only for a body that cannot squash (its collision is instant). False when
    /// the slide does not push into it.
    /// </summary>
    private bool BounceHiddenBySlidePush(int i, float approach, Vector3 slide, Vector3 n)
    {
        ref readonly CartoonStyle style = ref _body[i].Style;
        float push = -Vector3.Dot(slide, n);
        // A body that cannot squash leaves the wall and meets the slope again at one instant, its collisions instant:
        // the hop comes round the same each time, for ever. One that squashes spends its collision with the slope under
        // gravity (2 ms at 1.8 mm/s) and the hop changes from one to the next: a box (s_min 0.22) slid from still into
        // a wall beside a 57 degree slope met it at 1.1 mm/s, then 2.4 and 5.6, and rested in the crease in 9 events,
        // upright; rested at its first meeting, it kept the 0.14 degree start turn its slide was given beside the wall,
        // 0.56 mm off its upright pose against it (CreaseRestTests).
        if (!(push > 0f) || style.MinSquash < 1f)
        {
            return false;
        }

        float outNormal = style.Restitution * approach;
        return style.NeverRest ? outNormal < MinBounceSpeed : outNormal * outNormal < 2f * push * VisibleBounceHeight(i);
    }

    /// <summary>
    /// True when resting body <paramref name="i"/> (on support normal <paramref name="n"/>, world, at <paramref name="time"/>)
    /// touches, within <see cref="SupportReach"/>, a collider other than its support that makes with it a crease holding
    /// it (<see cref="CreaseHolds"/>) with the support carrying a share of the weight (<see cref="SupportCarriesShare"/>:
    /// where the partner takes up all of it, the partner is the support). Asked only where the support alone does not
    /// hold the body.
    /// </summary>
    private bool HeldInCrease(StepLane lane, int i, Vector3 n, double time)
    {
        ref readonly RestState r = ref _rest[i];
        return HeldInCrease(lane, i, n, time, r.Support, supportCarries: true);
    }

    /// <summary>
    /// True when, in the crease of a support of unit normal <paramref name="n1"/> and a partner of unit normal
    /// <paramref name="n2"/> (world), the support takes up more than <see cref="LevelSlope"/> of gravity across the line
    /// they share (the share <c>a</c> of <see cref="CreaseCarries"/>, over gravity's length).
    /// </summary>
    private bool SupportCarriesShare(Vector3 n1, Vector3 n2)
    {
        float sin = Vector3.Cross(n1, n2).Length();
        float p1 = -Vector3.Dot(_gravity, n1), p2 = -Vector3.Dot(_gravity, n2), c = Vector3.Dot(n1, n2);
        return p1 - c * p2 > LevelSlope * _gravity.Length() * sin * sin;
    }

    /// <summary>
    /// True when body <paramref name="i"/> (its state at <paramref name="time"/>), on <paramref name="support"/> of normal
    /// <paramref name="n"/> (world), touches within <see cref="SupportReach"/> a collider other than that support that
    /// makes with it a crease holding it (<see cref="CreaseHolds"/>), in which, when <paramref name="supportCarries"/>, the
    /// support itself carries a share of the weight (<see cref="SupportCarriesShare"/>).
    /// </summary>
    private bool HeldInCrease(StepLane lane, int i, Vector3 n, double time, in Surface support, bool supportCarries)
    {
        int supportCollider = support.Kind == SurfaceKind.Collider && !support.IsBody ? support.Index : -1;
        var pose = new TrajectoryPose { Center = CenterOf(i), Local = LocalPoseOf(i) };
        int candidates = GatherCandidates(lane, LocalBounds(i, pose).Expand(SupportReach + 4f * ContactTolerance));
        for (int k = 0; k < candidates; k++)
        {
            int c = lane.Candidates[k];
            if (c == supportCollider || !Touches(i, c))
            {
                continue;
            }

            float d = ColliderDistance(i, pose, c, time, out _, out Vector3 m);
            if (!(d <= SupportReach) || !(m.LengthSquared() > 0.5f))
            {
                continue;
            }

            m = Vector3.Normalize(m);
            if (_deformation == DeformationMode.Planar)
            {
                m = InPlane(m);
                m.Z = 0f;
                if (!(m.LengthSquared() > 0.5f))
                {
                    continue;
                }

                m = Vector3.Normalize(m);
            }

            if (CreaseHolds(n, m, _body[i].Style.Friction) && (!supportCarries || SupportCarriesShare(n, m)))
            {
                return true;
            }
        }

        return false;
    }
}
