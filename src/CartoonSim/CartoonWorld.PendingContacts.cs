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
        float displacement = trajectory.MaxDisplacement(0.0, horizon);
        float travel = displacement + 4f * ContactTolerance;
        Vector3 p = center.ToVector3();
        var bounds = new Aabb(p - new Vector3(radius + travel + BoundsSlack(p)), p + new Vector3(radius + travel + BoundsSlack(p)));
        int candidates = GatherCandidates(lane, bounds);
        for (int j = 0; j < candidates; j++)
        {
            int k = lane.Candidates[j];
            if (k == primary || _pending[i].ContainsCollider(k) || !Touches(i, k))
            {
                continue;
            }

            float colliderTravel = ColliderTravelBound(k, (float)horizon) + 2f * ContactTolerance;
            if (OutOfReach(k, center, radius, displacement + colliderTravel))
            {
                continue;
            }

            var pair = new ColliderPair<CollisionTrajectory> { World = this, Trajectory = trajectory, Body = i, Collider = k, Start = from };
            pair.ProbeMargin = ProbeMargin(k, center, radius + displacement);
            // A surface the body keeps touching without closing on (its side along a wall while it squashes into the
            // floor, or a wall beside the point it pivots about, within the slack) is a contact to remember: queued after
            // a short search rather than followed in micro-steps.
            TimeOfImpact.Search(ref pair, horizon, out ToiResult r, PendingTouchSteps, slackTouches: true);
            if (r.Outcome == ToiOutcome.Separated)
            {
                continue;
            }

            if (from + r.Time < e.Time || e.Kind == BodyEventKind.None)
            {
                horizon = r.Time;
                displacement = trajectory.MaxDisplacement(0.0, horizon);
                e.Kind = r.Outcome is ToiOutcome.Hit or ToiOutcome.Touching ? BodyEventKind.PendingTouch : BodyEventKind.Stall;
                e.Time = from + r.Time;
                e.Point = r.Point;
                e.Normal = r.Normal;
                e.Collider = k;
            }
        }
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
        if (_pending[i].TryAdd(contact))
        {
            lane.Push(new CartoonEvent(CartoonEventKind.ContactQueued, Handle(i), contact.Collider, e.Time, e.Point.ToVector3(), n, 0f));
        }
    }

    /// <summary>Drops body <paramref name="i"/>'s pending contacts with collider slot <paramref name="collider"/> (it is being removed).</summary>
    private void DropPendingCollider(int i, int collider)
    {
        ref PendingContacts pending = ref _pending[i];
        var kept = default(PendingContacts);
        for (int k = 0; k < pending.Count; k++)
        {
            if (!IsColliderSurface(pending[k].Surface, collider))
            {
                kept.TryAdd(pending[k]);
            }
        }

        pending = kept;
    }
}
