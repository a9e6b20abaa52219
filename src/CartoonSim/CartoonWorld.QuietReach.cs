using System;
using System.Numerics;
using CartoonSim.Colliders;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The collision pass in a world of many colliders: a colliding body whose collision's whole remaining motion cannot
/// come near any collider but the one it squashes on has no second surface to find (paper §3.6's pending contacts) in
/// any step of that collision. The proof is made once per collision, against the tree, and kept until anything that
/// could void it happens: an event of the body, its island, or any change of the world between steps.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>Each body's cached proof (<see cref="AloneInReach"/>); not state.</summary>
    private ReachProof[] _reachProof = null!;

    /// <summary>
    /// Advanced by every change of the world between steps (a body or collider added, removed, moved or re-styled, a
    /// kinematic collider driven, a restore) and by every step in which a kinematic collider moves: a proof made in an
    /// earlier epoch is void. Not state: a fresh or restored world only makes its proofs again.
    /// </summary>
    private int _reachEpoch = 1;

    /// <summary>Whether quietly colliding bodies of a world with other colliders may be proved alone in reach (tests switch it off to compare).</summary>
    internal bool ReachProofs { get; set; } = true;

    /// <summary>Proofs made that a collision's primary collider is alone in its reach, over every lane (tests).</summary>
    internal long ReachProofsMade
    {
        get
        {
            long sum = 0;
            foreach (StepLane lane in _lanes)
            {
                sum += lane.ReachProofs;
            }

            return sum;
        }
    }

    /// <summary>Voids every body's proof (see <see cref="_reachEpoch"/>).</summary>
    private void NoteReachChange()
    {
        if (++_reachEpoch == 0)
        {
            _reachEpoch = 1;
        }
    }

    /// <summary>After a restore: no proof stands, and there is one for every body slot (the restore may have grown them).</summary>
    private void ForgetReachProofs()
    {
        if (_reachProof.Length < _bodySlots.Length)
        {
            _reachProof = new ReachProof[_bodySlots.Length];
        }
        else
        {
            Array.Clear(_reachProof);
        }

        NoteReachChange();
    }

    /// <summary>Voids body <paramref name="i"/>'s proof: an event is about to change its motion.</summary>
    private void ForgetReachProof(int i) => _reachProof[i].Epoch = 0;

    /// <summary>Steps of the current length a reach proof covers at most (half as many after a failed one, before it is tried again).</summary>
    private const int ReachProofSteps = 16;

    /// <summary>
    /// Steps a reach proof must cover to stand: it costs about what one step's search it stands for does (the
    /// collision's bound and the candidates), so a shorter one gains nothing.
    /// </summary>
    private const int ReachProofMinSteps = 4;

    /// <summary>
    /// True when colliding body <paramref name="i"/> (on time at <paramref name="start"/>, its primary a still collider
    /// <paramref name="primary"/>, no pending contact) is proved to have no other collider within
    /// <see cref="DetectPendingContact"/>'s cheap cull (<see cref="OutOfReach(int, Double3, float, float)"/>) in any step
    /// up to <paramref name="end"/>: that search then ends before any distance, finding nothing, and the collision pass
    /// may step the body instead. A proof covers up to <see cref="ReachProofSteps"/> steps (of this one's length), to
    /// the collision's end at most (its maximum squash, which the per-body path steps, changes nothing it rests on), and
    /// is made again when it runs out.
    /// </summary>
    private bool AloneInReach(StepLane lane, int i, int primary, double start, double end)
    {
        if (!ReachProofs || _kinematicMoving != 0 || (_contactsQueued && _pending[i].Count != 0) || _colliders[primary].IsKinematic)
        {
            return false;
        }

        ref ReachProof proof = ref _reachProof[i];
        ref readonly CollisionState c = ref _collision[i];
        double impact = c.StartTime;
        if (proof.Epoch == _reachEpoch && proof.Impact == impact && (proof.Alone ? end <= proof.Until : start < proof.Until))
        {
            // Proved for this step, or failed lately: tried again only when its window has run out.
            return proof.Alone;
        }

        // (The quiet run's conditions put the collision's end after end.)
        double step = end - start;
        double until = ProvedAloneUntil(lane, i, primary, start, Math.Min(c.EndTime, start + (ReachProofSteps * step)), end);
        bool alone = until >= end;
        proof.Epoch = _reachEpoch;
        proof.Impact = impact;
        // A failed proof is tried again after half the window (the body may have moved away by then).
        proof.Until = alone ? until : start + (ReachProofSteps / 2 * step);
        proof.Alone = alone;
        return alone;
    }

    /// <summary>
    /// The latest time up to <paramref name="limit"/> (and no earlier than <paramref name="end"/>) until which every
    /// collider but <paramref name="primary"/> that body <paramref name="i"/> may touch lies beyond the reach of its
    /// collision from <paramref name="start"/>, or -inf when none is. With D the collision's displacement bound over
    /// the interval (<see cref="CollisionTrajectory.MaxDisplacement(double, double)"/>, which bounds every point's motion,
    /// the centre's too), each step's search in it starts at a centre within D of this one and culls with a displacement
    /// bound of a sub-interval, at most D (the turn and the change of scale it bounds only shrink with the interval); so
    /// a collider further than the reach radius plus 2 D plus the cull's own margins (two contact tolerances, the
    /// bounds' slack) from the centre now is culled in every such step. A percent and a millimetre more absorb the
    /// rounding of the floats the steps compute the same bounds in. The interval is halved until the nearest collider
    /// is beyond it, down to <see cref="ReachProofMinSteps"/> steps (or the collision's end, when sooner).
    /// </summary>
    private double ProvedAloneUntil(StepLane lane, int i, int primary, double start, double limit, double end)
    {
        double window = limit - start;
        double shortest = Math.Min(window, ReachProofMinSteps * (end - start));
        if (!(window >= end - start) || !double.IsFinite(window))
        {
            return double.NegativeInfinity;
        }

        lane.ReachProofs++;
        CollisionTrajectory trajectory = MakeCollisionTrajectory(i, start);
        Double3 center = CenterOf(i);
        Vector3 p = center.ToVector3();
        float margin = 2f * ContactTolerance + 1e-3f + 1e-5f * MathF.Max(MathF.Abs(p.X), MathF.Max(MathF.Abs(p.Y), MathF.Abs(p.Z)));
        float rounding = 1e-4f * (1f + trajectory.Radius + trajectory.Arm);
        float reach = trajectory.Reach + (2f * ((trajectory.MaxDisplacement(0.0, window) * 1.01f) + rounding)) + margin;
        if (!float.IsFinite(reach))
        {
            return double.NegativeInfinity;
        }

        // Colliders whose bounds miss the cube of half side `reach` about the centre are further than it (a separating
        // axis): only the candidates are measured, every half-space among them; the nearest bounds the window.
        int candidates = GatherCandidates(lane, new Aabb(p - new Vector3(reach), p + new Vector3(reach)));
        double nearest = double.PositiveInfinity;
        for (int j = 0; j < candidates; j++)
        {
            int k = lane.Candidates[j];
            if (k == primary || !Touches(i, k))
            {
                continue;
            }

            ref readonly ColliderState collider = ref _colliders[k];
            double gap;
            if (collider.Kind == ColliderKind.HalfSpace)
            {
                gap = Double3.Dot(center - collider.Position, collider.Normal);
            }
            else
            {
                Vector3 outside = Vector3.Max(Vector3.Max(collider.Bounds.Min - p, p - collider.Bounds.Max), Vector3.Zero);
                gap = outside.Length();
            }

            nearest = Math.Min(nearest, gap);
        }

        // (NaN fails every comparison: no window.)
        for (int halving = 0; halving < 4; halving++)
        {
            if (nearest > reach)
            {
                return start + window;
            }

            window *= 0.5;
            if (window < shortest)
            {
                break;
            }

            reach = trajectory.Reach + (2f * ((trajectory.MaxDisplacement(0.0, window) * 1.01f) + rounding)) + margin;
        }

        return double.NegativeInfinity;
    }
}
