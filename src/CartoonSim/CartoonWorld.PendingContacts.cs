using System;
using System.Numerics;
using CartoonSim.Collision;
using CartoonSim.Geometry;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// Simultaneous contacts (paper §3.6), serialised: a second surface touched while a collision runs is queued as a
/// pending contact, found by the same time-of-impact search along the collision's own motion (so a thin wall cannot be
/// swept through between frames); the queue takes over in order when the primary collision ends.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// Predicts colliding body <paramref name="i"/>'s next event in [t, end]: its maximum squash, a second surface
    /// touched, or the end of the collision.
    /// </summary>
    private void PredictCollision(StepLane lane, int i, double t, double end, out BodyEvent e)
    {
        ref CollisionState c = ref _collision[i];
        e = default;
        e.Collider = -1;
        e.Time = end;
        double collisionEnd = c.EndTime;
        if (collisionEnd <= end)
        {
            e.Kind = BodyEventKind.CollisionEnd;
            e.Time = Math.Max(collisionEnd, t);
        }

        double maxSquash = c.StartTime + c.Interpolation.TimeMid;
        if (!c.MaxSquashReported && maxSquash <= e.Time)
        {
            e.Kind = BodyEventKind.MaxSquash;
            e.Time = Math.Max(maxSquash, t);
        }

        DetectPendingContact(lane, i, t, e.Time, ref e);
    }

    /// <summary>Advancement steps a colliding body may stay touching a surface, neither closing nor leaving, before it is queued.</summary>
    private const int PendingTouchSteps = 64;

    /// <summary>
    /// From <paramref name="from"/> to <paramref name="to"/>: the first surface other than the primary (and those already
    /// queued) that colliding body <paramref name="i"/> touches; replaces <paramref name="e"/> when it comes first.
    /// </summary>

    private void DetectPendingContact(StepLane lane, int i, double from, double to, ref BodyEvent e)
    {
        ref CollisionState c = ref _collision[i];
        double horizon = to - from;
        int primary = c.Surface.Kind == SurfaceKind.Collider && !c.Surface.IsBody ? c.Surface.Index : -1;
        // A lone collider is no second surface only when it is the primary: a body squashing against another body (a
        // box on the floor hit by the box landing on it) must still find the floor, or the plane it squashes against,
        // moving with the pair, carries it into the floor unchecked.
        if (!(horizon > 0.0) || _colliderCount <= (primary >= 0 ? 1 : 0) || _pending[i].Count >= PendingContacts.Capacity)
        {
            return;
        }

        CollisionTrajectory trajectory = MakeCollisionTrajectory(i, from);
        Double3 center = CenterOf(i);
        float radius = trajectory.Reach;
        // The collision's bound over the horizon: its sine and cosine are evaluated again only when a contact shortens it.
        // Where the surface's frame does not turn, a bound along each other collider's normal as well, far tighter than the
        // displacement (ApproachAlong): its direction-free parts from the same evaluation.
        bool directional = trajectory.Directional;
        float displacement = trajectory.MaxDisplacement(0.0, horizon, out float shape, out float contact, out float swept);
        // The grid's skin (below) also keeps every search well away from its touch reach: a collider no point of the body
        // comes within the skin of (the tighter swept bound) could only end its search Separated, so neither is it
        // gathered nor does it pass the reach cull. (The search steps with the looser displacement.)
        float sweepSkin = MathF.Max(PendingTouchDistance, displacement / 1024f);
        bool proofs = ClearanceProofs;
        float cullReach = proofs ? swept + sweepSkin : displacement;
        float travel = cullReach + 4f * ContactTolerance;
        Vector3 p = center.ToVector3();
        var bounds = new Aabb(p - new Vector3(radius + travel + BoundsSlack(p)), p + new Vector3(radius + travel + BoundsSlack(p)));
        int candidates = GatherCandidates(lane, bounds);
        // The pose at the start is the same for every candidate (with pending surfaces it measures them too): posed once,
        // when the first candidate needs it.
        TrajectoryPose start = default;
        bool posed = false;
        // The grid of poses the searches share (ProvedClearAlongPoses), over the horizon as it is now (a contact found
        // shortens it: a proof over the longer one still holds). Its skin also keeps any search it stands for well short
        // of the search's iteration cap: every distance that search measures is beyond it, so each advancement step
        // covers at least about a thousandth of the horizon.
        Span<TrajectoryPose> grid = stackalloc TrajectoryPose[SharedPoses + 1];
        Span<bool> gridPosed = stackalloc bool[SharedPoses + 1];
        gridPosed.Clear();
        double sweep = horizon;
        float sweepSpan = radius + displacement;
        for (int j = 0; j < candidates; j++)
        {
            int k = lane.Candidates[j];
            if (k == primary || _pending[i].ContainsCollider(k) || !Touches(i, k))
            {
                continue;
            }

            float colliderTravel = ColliderTravelBound(k, (float)horizon) + 2f * ContactTolerance;
            if (OutOfReach(k, center, radius, cullReach + colliderTravel))
            {
                continue;
            }

            // A still solid (a block beside the one the body squashes on) the body cannot come within the touch distance
            // of: the search could only end Separated (every distance it measures is beyond the skin and the touch reach;
            // the grid's skin, so that it could not have stalled either).
            if (proofs && directional && _colliders[k].Kind != CartoonSim.Colliders.ColliderKind.HalfSpace
                && ProvedClearOfCollider(k, trajectory, center, radius, radius + displacement, shape, contact, (float)horizon, sweepSkin))
            {
                lane.ProvedClear++;
                continue;
            }

            var pair = new ColliderPair<CollisionTrajectory> { World = this, Trajectory = trajectory, Body = i, Collider = k, Start = from };
            pair.ProbeMargin = ProbeMargin(k, center, radius + displacement);
            Vector3 m = _colliders[k].Normal;
            float approach = 0f;
            bool provable = directional && pair.ProbeMargin > 0f;
            if (provable)
            {
                // A static half-space: its distance is the body's lowest extent along its normal m. Kept more than the
                // skin plus the distance's round-off (the probe margin) from it over the whole horizon, the search could
                // only end Separated (no distance it measures can be within the skin): skip it. Its start separation
                // is at least the centre's height less the reach.
                approach = trajectory.ApproachAlong(m, shape, contact, (float)horizon);
                float low = (float)Double3.Dot(center - _colliders[k].Position, m) - radius;
                if (low - approach > ContactTolerance + pair.ProbeMargin)
                {
                    continue;
                }
            }

            if (!posed)
            {
                trajectory.PoseAt(0.0, out start);
                posed = true;
                grid[0] = start;
                gridPosed[0] = true;
            }

            // (What pair.Distance(0.0) measures, from the shared pose.)
            float d0 = ColliderDistance(i, start, k, from + 0.0, out Double3 point0, out Vector3 normal0);
            if (provable && ProvedClearOfPlane(ref pair, m, d0, approach, horizon))
            {
                continue;
            }

            // Kept beyond the skin and the touch reach (the touch distance) over the whole horizon, at every distance the
            // search could measure: it could only end Separated.
            if (proofs && ProvedClearAlongPoses(i, trajectory, k, from, sweep, d0, sweepSkin, MeasuredDistanceMargin(k, center, sweepSpan), grid, gridPosed))
            {
                lane.ProvedClear++;
                continue;
            }

            // A surface the body keeps touching without closing on (its side along a wall while it squashes into the
            // floor, a wall beside the point it pivots about, the floor under the thin ramp it squashes on) is a contact to
            // remember: queued after a short search rather than followed in micro-steps. Within the reach a contact is
            // handed over at (PendingTouchDistance) it counts as touching: its plane only acts where the body enters it.
            TimeOfImpact.Search(ref pair, horizon, d0, point0, normal0, out ToiResult r, PendingTouchSteps, PendingTouchDistance);
            if (r.Outcome == ToiOutcome.Separated)
            {
                continue;
            }

            if (from + r.Time < e.Time || e.Kind == BodyEventKind.None)
            {
                horizon = r.Time;
                displacement = trajectory.MaxDisplacement(0.0, horizon, out shape, out contact, out swept);
                cullReach = proofs ? swept + sweepSkin : displacement;
                e.Kind = r.Outcome is ToiOutcome.Hit or ToiOutcome.Touching ? BodyEventKind.PendingTouch : BodyEventKind.Stall;
                e.Time = from + r.Time;
                e.Point = r.Point;
                e.Normal = r.Normal;
                e.Collider = k;
            }
        }
    }

    /// <summary>Advancement steps <see cref="ProvedClearOfPlane"/> takes before it leaves a pair to the time-of-impact search.</summary>
    private const int ProofSteps = 3;

    /// <summary>
    /// True when colliding body <paramref name="pair"/>'s lowest extent along static half-space normal <paramref name="m"/>
    /// stays more than the skin plus the probe margin above the plane over [0, <paramref name="horizon"/>], from its
    /// separation <paramref name="d"/> at 0: conservative advancement with <see cref="CollisionTrajectory.ApproachAlong"/>,
    /// which proves only that (no step may reach into the margin). Then the search, which steps with the looser
    /// displacement bound, could only have ended Separated too, so skipping it changes no result. False leaves the pair
    /// to the search (a few distances spent).
    /// </summary>
    private static bool ProvedClearOfPlane(ref ColliderPair<CollisionTrajectory> pair, Vector3 m, float d, float approach, double horizon)
    {
        float floor = ContactTolerance + pair.ProbeMargin;
        double tau = 0.0;
        for (int step = 0; step < ProofSteps; step++)
        {
            float gap = d - floor;
            if (!(gap > 0f))
            {
                return false;
            }

            // The largest advance whose bound stays within the gap (the bound grows with the interval); the bound over
            // the rest of the horizon is given for the first.
            double next = horizon;
            bool safe = false;
            for (int k = 0; k < 8; k++)
            {
                if (k > 0 || step > 0)
                {
                    pair.Trajectory.DirectionalMotion(tau, next, out float shape, out float contact);
                    approach = pair.Trajectory.ApproachAlong(m, shape, contact, (float)(next - tau));
                }

                if (approach < gap)
                {
                    safe = true;
                    break;
                }

                next = tau + (next - tau) * 0.9 * gap / approach;
            }

            if (!safe || !(next > tau))
            {
                return false;
            }

            if (next >= horizon)
            {
                return true;
            }

            tau = next;
            d = pair.Distance(tau, out _, out _);
        }

        return false;
    }

    /// <summary>Queues the surface of a <see cref="BodyEventKind.PendingTouch"/> event (the body's pose is at its time).</summary>
    private void QueuePendingContact(StepLane lane, int i, in BodyEvent e)
    {
        Vector3 n = e.Normal;
        if (_deformation == DeformationMode.Planar)
        {
            n = InPlane(n);
            n.Z = 0f;
            n = Vector3.Normalize(n);
        }

        var contact = new PendingContact { Surface = ColliderSurface(e.Collider, e.Point, e.Time), Normal = n, Collider = ColliderHandle(e.Collider) };
        if (TryQueue(i, contact))
        {
            lane.Push(new CartoonEvent(CartoonEventKind.ContactQueued, Handle(i), contact.Collider, e.Time, e.Point.ToVector3(), n, 0f));
            if (CutRisingTurnForQueuedPlane(i, e.Time))
            {
                EvaluateCollision(i, e.Time);
                if (e.Time == _collision[i].StartTime)
                {
                    // Rebuilt from the impact (its squash holds dropped): the room the earlier queued planes leave is
                    // measured again for the new squash. (A cut of the turn still to come keeps the interpolation.)
                    for (int k = 0; k < _pending[i].Count - 1; k++)
                    {
                        HoldSquashInRoom(i, k, e.Time);
                    }
                }
            }

            // A surface facing another queued one across the squash's growth bounds how wide the body may grow.
            HoldSquashInRoom(i, _pending[i].Count - 1, e.Time);
        }
    }

    /// <summary>
    /// Turns body <paramref name="i"/>'s pending contacts with collider slot <paramref name="collider"/> (it is being
    /// removed) into planes in the frame it had at <paramref name="time"/>: they keep holding the body out until its
    /// collision ends, and are then dropped, never served (<see cref="IsRemovedCollider"/>).
    /// </summary>
    private void FreezePendingCollider(int i, int collider, double time)
    {
        ref PendingContacts pending = ref _pending[i];
        for (int k = 0; k < pending.Count; k++)
        {
            if (IsColliderSurface(pending[k].Surface, collider))
            {
                PendingContact p = pending[k];
                Freeze(ref p.Surface, time);
                p.Collider = default;
                pending.Set(k, p);
            }
        }
    }

    /// <summary>
    /// False while no body has queued a pending contact since the world was created or last restored, so every queue is
    /// empty and the collision pass need not read each colliding body's (one cache line of a 1,224-byte slot, at that
    /// stride, per body and step). Not state, and not in the snapshot: it only says which reads would find 0. Set by
    /// <see cref="TryQueue"/> (each body's queue is filled only on the thread stepping it, after the flag), never cleared by a
    /// step, and after a restore set from the restored queues (<see cref="NoteRestoredQueues"/>).
    /// </summary>
    private bool _contactsQueued;

    /// <summary>Whether any body may hold a pending contact (tests).</summary>
    internal bool ContactsQueued => _contactsQueued;

    /// <summary>Queues <paramref name="contact"/> for body <paramref name="i"/> (see <see cref="PendingContacts.TryAdd"/>); every pending contact is queued here.</summary>
    private bool TryQueue(int i, in PendingContact contact)
    {
        _contactsQueued = true;
        return _pending[i].TryAdd(contact);
    }

    /// <summary>After a restore: whether any restored body holds a pending contact (<see cref="_contactsQueued"/>).</summary>
    private void NoteRestoredQueues()
    {
        bool any = false;
        for (int i = 0; i < _bodyHighWater && !any; i++)
        {
            any = _pending[i].Count > 0;
        }

        _contactsQueued = any;
    }
}
