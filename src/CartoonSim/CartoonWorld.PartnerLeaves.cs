using System.Numerics;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The partner of a pair's moving plane leaves: when a body's collision ends (taken off, come to rest or a slide,
/// freed by a third body, or replaced), a body still squashing against the moving plane of their contact has nothing
/// behind that plane. Where it has a collider queued the plane would carry it into that collider, so it is freed
/// there, leaving with its planned take-off plus the plane's fall since the impact (docs/model.md, "Decision (the
/// partner leaves)").
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>How many bodies one island event can end the collision of (a pair's two).</summary>
    private const int LeaveWatchBodies = 2;

    /// <summary>Per watched body: its surface's body and its queued bodies (the bodies that can squash against a plane of it).</summary>
    private const int LeaveWatchPartners = PendingContacts.Capacity + 1;

    private readonly int[] _leaveWatchBody = new int[LeaveWatchBodies];
    private readonly double[] _leaveWatchStart = new double[LeaveWatchBodies];
    private readonly int[] _leaveWatchCount = new int[LeaveWatchBodies];
    private readonly int[] _leaveWatchPartner = new int[LeaveWatchBodies * LeaveWatchPartners];

    /// <summary>The island being stepped (its id in <see cref="_rootIsland"/>), so that only its bodies are freed.</summary>
    private int _steppingIsland = -1;

    /// <summary>
    /// Before an island event involving body <paramref name="i"/>: notes, in watch slot <paramref name="slot"/>, its
    /// running collision (its start) and the bodies that may squash against a plane of it (its surface's body and the
    /// bodies it queued).
    /// </summary>
    private void WatchCollision(int slot, int i)
    {
        _leaveWatchBody[slot] = i;
        _leaveWatchCount[slot] = 0;
        if (_body[i].Mode != BodyMode.Collision)
        {
            return;
        }

        ref readonly CollisionState c = ref _collision[i];
        _leaveWatchStart[slot] = c.StartTime;
        int count = 0;
        int at = slot * LeaveWatchPartners;
        if (c.Surface.IsBody && c.Surface.Index >= 0)
        {
            _leaveWatchPartner[at + count++] = c.Surface.Index;
        }

        ref readonly PendingContacts pending = ref _pending[i];
        for (int q = 0; q < pending.Count; q++)
        {
            if (pending[q].Surface.IsBody && pending[q].Surface.Index >= 0)
            {
                _leaveWatchPartner[at + count++] = pending[q].Surface.Index;
            }
        }

        _leaveWatchCount[slot] = count;
    }

    /// <summary>
    /// After the island event at <paramref name="time"/>: when the collision watched in slot <paramref name="slot"/> has
    /// ended, each noted body left squashing against the moving plane of a contact with that body, with a collider queued
    /// (<see cref="SquashesAgainstLeftPlane"/>), is freed.
    /// </summary>
    private void FreeWhereThePartnerLeft(StepLane lane, int slot, double time, double end)
    {
        int i = _leaveWatchBody[slot];
        int count = _leaveWatchCount[slot];
        _leaveWatchCount[slot] = 0;
        double start = _leaveWatchStart[slot];
        if (count == 0 || (_body[i].Mode == BodyMode.Collision && _collision[i].StartTime == start))
        {
            return;
        }

        int at = slot * LeaveWatchPartners;
        for (int q = 0; q < count; q++)
        {
            int k = _leaveWatchPartner[at + q];
            if (k != i && k < _bodyHighWater && SquashesAgainstLeftPlane(k))
            {
                FreeFromLeftPlane(lane, k, time, end);
            }
        }
    }

    /// <summary>
    /// After body <paramref name="k"/>'s own event at <paramref name="time"/> (it may have queued a collider): freed when it
    /// squashes against the moving plane of a contact whose other body has left (<see cref="SquashesAgainstLeftPlane"/>).
    /// </summary>
    private void FreeIfThePartnerLeft(StepLane lane, int k, double time, double end)
    {
        if (SquashesAgainstLeftPlane(k))
        {
            FreeFromLeftPlane(lane, k, time, end);
        }
    }

    /// <summary>
    /// True when body <paramref name="k"/>, of the island being stepped and at its clock, squashes against the moving plane
    /// of a contact with another body that has left it (that body is no longer in the collision it was in when they met:
    /// out of collision, in one begun since, or gone), and has a collider queued: the plane, moving on with nothing behind
    /// it, would carry it into that collider (the ball pit's step 60: 0.6 m through the floor).
    /// </summary>
    private bool SquashesAgainstLeftPlane(int k)
    {
        if (!_bodySlots[k].Alive || _body[k].Mode != BodyMode.Collision || _inIsland[k] == 0 || _loopStatus[k] != Active || _rootIsland[Find(k)] != _steppingIsland)
        {
            return false;
        }

        ref readonly CollisionState c = ref _collision[k];
        ref readonly Surface s = ref c.Surface;
        if (s.Kind != SurfaceKind.Frame || !s.IsBody || (s.FrameVelocity == Vector3.Zero && s.FrameAcceleration == Vector3.Zero) || !QueuesCollider(k))
        {
            return false;
        }

        int i = s.Index;
        bool there = BodySupportAlive(s) && _body[i].Mode == BodyMode.Collision && _collision[i].StartTime <= c.StartTime;
        return !there;
    }

    /// <summary>True when colliding body <paramref name="k"/> has a collider (not a body) among its pending contacts.</summary>
    private bool QueuesCollider(int k)
    {
        ref readonly PendingContacts pending = ref _pending[k];
        for (int q = 0; q < pending.Count; q++)
        {
            if (!pending[q].Surface.IsBody)
            {
                return true;
            }
        }

        return false;
    }

    /// <summary>
    /// Frees colliding body <paramref name="k"/> at <paramref name="time"/> from the moving plane of its contact with a body
    /// that has left: it leaves as its collision would end there, with the plane's velocity then
    /// plus its planned take-off relative to the plane, its squash relaxing (as any squash a pair contact cuts short).
    /// </summary>
    private void FreeFromLeftPlane(StepLane lane, int k, double time, double end)
    {
        EnsureAt(k, time);
        ref readonly CollisionState c = ref _collision[k];
        SurfaceFrame frame = SurfaceFrameAt(c.Surface, time);
        // Held at its planned take-off, the body would lose what the plane has gained since the impact (its fall): it was
        // moving with the plane, so it leaves with that gain added, as at its collision's end. (The planned take-off
        // itself is kept: a pair's exchange and the pushes since are in it, so momentum is kept where nothing falls.)
        SetVelocityState(k, VelocityOf(k) + (frame.Velocity - c.Surface.FrameVelocity));
        FreeForContact(lane, k, time, c.Surface.Index);
        Changed(k, time, end);
    }
}
