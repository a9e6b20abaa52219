using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The collision's turn in a slot: a collision turns the body about its contact point (its axis through the normal at
/// maximum squash, then onto the way out, paper §3.4). Between the surface it squashes on and a second surface facing
/// it (a slot), that turn can stand a long body up across the slot, where no push out of the second surface can serve
/// it: a push along the primary only slides it metres along the slot, and a push off the primary is into the primary.
/// The turn is cut back, once when the collision starts, to the largest part that keeps the body out of every facing
/// collider in reach that the unturned collision stays out of, and whose end pose, which the collision hands on, is no
/// closer to one facing it head-on than the unturned end pose where it would be inside it (model.md, "Decision (the
/// collision's turn in a slot)").
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// Poses sampled along the collision when its turn is checked (the turn is linear in time within each half); between
    /// two, where the motion bound does not keep the body clear, the time-of-impact search finds where it enters a collider.
    /// </summary>
    private const int SlotTurnSamples = 8;

    /// <summary>
    /// A second surface whose normal (toward the body) has a dot product with the primary's normal below this faces it:
    /// the two form a slot (the same test the squeezed-slot limit uses).
    /// </summary>
    private const float SlotFacing = -0.5f;

    /// <summary>
    /// Builds colliding body <paramref name="i"/>'s collision (<see cref="BuildCollision"/>) with its turn cut back to the
    /// largest part that swings it into no collider facing the primary (normal <paramref name="n"/>), timed for the turn
    /// as cut. Returns the part of the turn kept (1 for the whole turn).
    /// </summary>
    private float BuildCollisionInSlot(StepLane lane, int i, double time, Double3 point, Vector3 n, in Surface surface, in SurfaceFrame frame, Vector3 relative, CollisionOutcome outcome, Vector3 velocityOut)
    {
        BuildCollision(i, time, point, n, surface, frame, relative, outcome, velocityOut);
        float kept = SlotTurnPart(lane, i, time, n);
        if (kept < 1f)
        {
            // Rebuilt with the part kept, so the collision lasts what the turn and squash it plays take (the turn at least
            // its arm times its angle over the body's speed, each squash half by its depth, model.md), not what the whole
            // turn would have: a 1 m cylinder landing at 2.24 m/s under a ceiling, its 139 degree turn cut to 4.4 degrees,
            // kept the 0.547 s timed for the whole turn and crept through the 4.4 degrees at 0.3 % of its speed (a body
            // cut to no turn is held at the contact for the whole time). The part was found on poses sampled at fractions
            // of the uncut collision's length; a turn reaches the same part of its angle at the same fraction of its half
            // however long the half lasts, and the rebuilt collision is not checked again.
            BuildCollision(i, time, point, n, surface, frame, relative, outcome, velocityOut, kept);
        }

        return kept;
    }

    /// <summary>
    /// The part of colliding body <paramref name="i"/>'s turn (its collision just built at <paramref name="time"/>, primary
    /// normal <paramref name="n"/>) that swings it into no collider facing the primary: 1 for the whole turn.
    /// </summary>
    private float SlotTurnPart(StepLane lane, int i, double time, Vector3 n)
    {
        ref CollisionState c = ref _collision[i];
        int primary = c.Surface.Kind == SurfaceKind.Collider && !c.Surface.IsBody ? c.Surface.Index : -1;
        // Nothing to check when the primary is the world's only collider; a collision on a body checks even that one.
        if (c.Straight || _colliderCount <= (primary >= 0 ? 1 : 0))
        {
            return 1f;
        }

        CollisionTrajectory trajectory = MakeCollisionTrajectory(i, time);
        float travel = trajectory.MaxDisplacement(0.0, c.Duration);
        // A turn that moves no point of the body by more than a tenth of the tolerance cannot carry it in: no query.
        if (!(travel > 0.1f * ContactTolerance))
        {
            return 1f;
        }

        Double3 center = CenterOf(i);
        float reach = trajectory.Reach;
        Vector3 p = center.ToVector3();
        float extent = reach + travel + 4f * ContactTolerance + BoundsSlack(p);
        int candidates = GatherCandidates(lane, new Aabb(p - new Vector3(extent), p + new Vector3(extent)));
        float squash = c.SquashTurnAngle, stretch = c.StretchTurnAngle;
        // Where the collision's frame does not turn, a bound along each collider's separating plane (ApproachAlong): a
        // part of the turn moves the body less than the whole (the bound grows with the turn), so a collider the whole
        // turn keeps clear of is clear of every part, and no sample can measure into it.
        bool directional = trajectory.Directional;
        float shape = 0f, contact = 0f;
        if (directional)
        {
            trajectory.DirectionalMotion(0.0, c.Duration, out shape, out contact);
        }

        float kept = 1f;
        for (int j = 0; j < candidates; j++)
        {
            int k = lane.Candidates[j];
            if (k == primary || !Touches(i, k) || OutOfReach(k, center, reach, travel + 2f * ContactTolerance)
                || (_colliders[k].Kind == CartoonSim.Colliders.ColliderKind.HalfSpace && !(Vector3.Dot(_colliders[k].Normal, n) < SlotFacing)))
            {
                // (A half-space's normal is the same everywhere: one that does not face the primary never forms the slot.)
                continue;
            }

            if (directional && ClearanceProofs && ProvedClearOfCollider(k, trajectory, center, reach, reach + travel, shape, contact, c.Duration, 0f))
            {
                lane.ProvedClear++;
                // Out of it at every sample with any part of the turn: the deepest is positive, never under the floor.
                continue;
            }

            // The floor below is at most 0 less the tenth: a turn that stays above that is never under it, whatever the
            // squash alone does (its 8 samples are spent only when needed).
            float deepest = SlotTurnDeepest(i, time, k, n, kept, squash, stretch, true);
            if (!(deepest < 0f - 0.1f * ContactTolerance))
            {
                continue;
            }

            // The deepest the collision goes into this collider without its turn (its squash alone): the turn may not
            // go deeper into a facing collider (it may still bring the body out of one the squash alone presses into).
            // Measured where the nearest feature faces the primary only, not from where the body enters it: counted from
            // its entry, a squash that presses the body into the collider by itself reads deeper, and that allowance
            // let a turn stand whole that the samples alone had cut (a cylinder squashing on a box, 15 cm into the hull
            // facing it by the squash alone: soak world cRTmgdTVWS22, which then went another way and gained energy).
            float floor = MathF.Min(SlotTurnDeepest(i, time, k, n, 0f, squash, stretch, false), 0f) - 0.1f * ContactTolerance;
            if (!(deepest < floor))
            {
                continue;
            }

            // The part kept so far stands the body up across the slot: halve back to the largest part that does not.
            float lo = 0f, hi = kept;
            for (int h = 0; h < ClearTurnHalvings; h++)
            {
                float mid = 0.5f * (lo + hi);
                if (SlotTurnDeepest(i, time, k, n, mid, squash, stretch, true) < floor)
                {
                    hi = mid;
                }
                else
                {
                    lo = mid;
                }
            }

            kept = lo;
        }

        // The samples allow the turn the depth the squash alone presses the body into a facing collider (a body squashed
        // across an axis tilted off the normal widens along it); but the collision hands on its end pose, the squash
        // spent and the turn kept. Where that pose would be inside a collider facing the primary head-on (within 14
        // degrees of opposite, as the squash's room counts facing planes), the turn is cut back to the largest part whose
        // end pose is no closer to it than the unturned collision's: cut only to the squash's depth, a 0.79 m box met a
        // floor tilted 60 degrees under a box 0.669 m above it, was turned through lying to 124 degrees, 0.692 m tall,
        // and was handed between the two faces at one instant, stood up a little further every round, 0.12 m into one
        // (soak world coPx4AuTjNS1). Cut to touching, it was pinched between the two faces and lagged; no closer than it
        // came, it slides on as tall as it met the floor, clear of the upper box. Between faces further from opposite
        // (a slope and a wall), the push out of the one has a part along the other, and the end pose is served as before
        // (cut there too, a cylinder dropped into a slope-wall crease took 75 events in a step, and a take-off from a
        // crease left above the energy its impact brought).
        for (int j = 0; j < candidates && kept > 0f; j++)
        {
            int k = lane.Candidates[j];
            if (k == primary || !Touches(i, k) || OutOfReach(k, center, reach, travel + 2f * ContactTolerance)
                || (_colliders[k].Kind == CartoonSim.Colliders.ColliderKind.HalfSpace && !(Vector3.Dot(_colliders[k].Normal, n) < SlotFacing)))
            {
                continue;
            }

            float end = SlotTurnEndDistance(i, time, k, n, kept, squash, stretch);
            if (!(end < 0f - 0.1f * ContactTolerance))
            {
                continue;
            }

            // (An unturned end whose nearest feature does not face the primary leaves the turn the collider's surface.)
            float unturned = SlotTurnEndDistance(i, time, k, n, 0f, squash, stretch);
            float floor = (float.IsFinite(unturned) ? unturned : 0f) - 0.1f * ContactTolerance;
            if (!(end < floor))
            {
                continue;
            }

            // The end's distance need not be monotone in the part (a turn through lying lowers the body, then raises it):
            // the halving keeps a part whose end is at the floor with the part just past it below.
            float lo = 0f, hi = kept;
            for (int h = 0; h < ClearTurnHalvings; h++)
            {
                float mid = 0.5f * (lo + hi);
                if (SlotTurnEndDistance(i, time, k, n, mid, squash, stretch) < floor)
                {
                    hi = mid;
                }
                else
                {
                    lo = mid;
                }
            }

            kept = lo;
        }

        return kept;
    }

    /// <summary>
    /// Body <paramref name="i"/>'s distance from collider <paramref name="k"/> at the end of its collision with the part
    /// <paramref name="part"/> of its turn, where the collider's nearest feature faces the primary (normal
    /// <paramref name="n"/>) head-on (<see cref="FacingPlanes"/>); +infinity where it does not.
    /// </summary>
    private float SlotTurnEndDistance(int i, double time, int k, Vector3 n, float part, float squash, float stretch)
    {
        ref CollisionState c = ref _collision[i];
        c.SquashTurnAngle = squash * part;
        c.StretchTurnAngle = stretch * part;
        CollisionTrajectory trajectory = MakeCollisionTrajectory(i, time);
        trajectory.PoseAt(c.Duration, out TrajectoryPose pose);
        float d = SlotTurnDistance(i, pose, k, time + c.Duration, out _, out Vector3 normal);
        c.SquashTurnAngle = squash;
        c.StretchTurnAngle = stretch;
        return Vector3.Dot(normal, n) < FacingPlanes ? d : float.PositiveInfinity;
    }

    /// <summary>
    /// The least distance from body <paramref name="i"/> to collider <paramref name="k"/> over the samples of its collision
    /// with the part <paramref name="part"/> of its turn, counting only samples where the collider faces the primary
    /// (normal <paramref name="n"/>): its nearest feature faces it there, or the body entered it facing it (the plane a
    /// pending contact would be queued with, where <paramref name="entries"/>); +infinity when none does.
    /// </summary>
    private float SlotTurnDeepest(int i, double time, int k, Vector3 n, float part, float squash, float stretch, bool entries)
    {
        ref CollisionState c = ref _collision[i];
        c.SquashTurnAngle = squash * part;
        c.StretchTurnAngle = stretch * part;
        float deepest = float.PositiveInfinity;
        double duration = c.Duration;
        CollisionTrajectory trajectory = MakeCollisionTrajectory(i, time);
        // Where the body meets the collider decides whether it faces the primary, not its nearest feature once inside: a
        // stretched cylinder turning in a slot entered a thin hull's tip head-on, and 2 cm in, the way out nearest was
        // along its own axis, through its end (n . m = -0.06): every sample inside read side-on, and none was counted.
        bool facingEntry = false;
        // The pose at the start is measured only where the motion bound does not keep the body clear to the first sample.
        float da = float.PositiveInfinity;
        Double3 pa = default;
        Vector3 na = default;
        double ta = 0.0;
        for (int s = 0; s < SlotTurnSamples; s++)
        {
            double tb = duration * (s + 1) / SlotTurnSamples;
            trajectory.PoseAt(tb, out TrajectoryPose pose);
            float db = SlotTurnDistance(i, pose, k, time + tb, out Double3 pb, out Vector3 nb);
            float bound = trajectory.MaxDisplacement(ta, tb);
            if (entries && s == 0 && !(bound < db))
            {
                trajectory.PoseAt(0.0, out TrajectoryPose start);
                da = SlotTurnDistance(i, start, k, time, out pa, out na);
                facingEntry = da <= ContactTolerance && Vector3.Dot(na, n) < SlotFacing;
            }

            if (entries && da > ContactTolerance && !(bound < MathF.Max(da, db))
                && (db <= ContactTolerance || Vector3.Dot(na, n) < SlotFacing || Vector3.Dot(nb, n) < SlotFacing))
            {
                // Clear at ta, and the motion bound does not keep it clear until tb: the body may enter between the two
                // samples. Where it first touches the collider, and along which normal, is found by the time-of-impact
                // search the pending contacts use (the deepest pose of a fast turn can fall wholly between two samples).
                var pair = new ColliderPair<CollisionTrajectory> { World = this, Trajectory = MakeCollisionTrajectory(i, time + ta), Body = i, Collider = k, Start = time + ta };
                TimeOfImpact.Search(ref pair, tb - ta, da, pa, na, out ToiResult r, PendingTouchSteps, PendingTouchDistance);
                if (r.Outcome is ToiOutcome.Hit or ToiOutcome.Touching && Vector3.Dot(r.Normal, n) < SlotFacing)
                {
                    facingEntry = true;
                    if (db > ContactTolerance && tb - ta > r.Time)
                    {
                        // Out again by tb: the pose halfway from the entry stands for its depth.
                        double mid = ta + 0.5 * (r.Time + (tb - ta));
                        trajectory.PoseAt(mid, out TrajectoryPose between);
                        deepest = MathF.Min(deepest, SlotTurnDistance(i, between, k, time + mid, out _, out _));
                    }
                }
            }

            if (Vector3.Dot(nb, n) < SlotFacing || (facingEntry && db <= ContactTolerance))
            {
                deepest = MathF.Min(deepest, db);
            }

            if (db > ContactTolerance)
            {
                facingEntry = false;
            }

            ta = tb;
            da = db;
            pa = pb;
            na = nb;
        }

        c.SquashTurnAngle = squash;
        c.StretchTurnAngle = stretch;
        return deepest;
    }

    /// <summary>Body <paramref name="i"/>'s distance from collider <paramref name="k"/> at <paramref name="pose"/> (world <paramref name="time"/>), +infinity where it cannot be measured.</summary>
    private float SlotTurnDistance(int i, in TrajectoryPose pose, int k, double time, out Double3 point, out Vector3 normal)
    {
        float d = ColliderDistance(i, pose, k, time, out point, out normal);
        return float.IsFinite(d) ? d : float.PositiveInfinity;
    }
}
