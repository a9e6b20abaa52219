using System;
using System.Runtime.CompilerServices;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The collision pass: a colliding body whose step holds none of its own events (its collision neither ends nor
/// reaches its maximum squash before the step's end) and that has no second surface to look for (its primary
/// collider is the only one) only moves along its collision pose. Runs of such bodies are stepped here, the pose
/// capture and the pose at the step's end, instead of one by one through the event loop.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// Steps the run of quietly colliding bodies (<see cref="CollidesQuietly"/>) that starts at <paramref name="first"/>,
    /// before <paramref name="last"/>, to <paramref name="end"/>; returns its length (0 when body <paramref name="first"/>
    /// is not one).
    /// </summary>
    /// <remarks>
    /// The same bits as the per-body path: for such a body StepBody captures its pose, PredictCollision finds no event
    /// (DetectPendingContact returns before any search: no collider other than the primary, or none within its cull
    /// in any step of the collision, <see cref="AloneInReach"/>) and the collision pose is
    /// evaluated at <paramref name="end"/>; the flags, the clock and the events are left as they were.
    /// </remarks>
    private int AdvanceQuietCollisionRun(StepLane lane, int first, int last, double start, double end)
    {
        if (!CollisionPass || (_colliderCount > 1 && !ReachProofs))
        {
            // With a second collider every colliding body looks for it unless proved out of its reach (a body whose
            // queue of pending contacts is full need not, but that is rare: the per-body path steps it the same).
            return 0;
        }

        // Head-on bounces on a still collider are gathered into the lane's batch and posed a batch at a time, in vector
        // lanes (StraightPoses); any other quiet collision, and every one without the lanes, is posed at once. Each pose reads only its own body's
        // state, and nothing else in the pass reads a quiet body's (no other body sees it: islands are stepped after
        // the pass, which poses what is left in the batch first), so posing it later in the pass changes no bit.
        int i = first;
        if (_colliderCount <= 1)
        {
            while (i < last && CollidesQuietly(i, end))
            {
                StepQuietCollision(lane, i, end);
                i++;
            }
        }
        else
        {
            while (i < last && CollidesQuietlyInReach(lane, i, start, end))
            {
                StepQuietCollision(lane, i, end);
                i++;
            }
        }

        lane.QuietCollisions += i - first;
        return i - first;
    }

    /// <summary>Steps quietly colliding body <paramref name="i"/> to <paramref name="end"/>: its pose captured, its collision pose posed now or in the lane's batch.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void StepQuietCollision(StepLane lane, int i, double end)
    {
        _previous[i] = SampleOf(i);
        if (StraightLanes && StraightOnStill(i))
        {
            // Its inputs gathered now, while the tests above have its collision's lines in cache.
            GatherStraight(lane, lane.StraightCount, i, end);
            lane.StraightBodies[lane.StraightCount++] = i;
            if (lane.StraightCount == StepLane.StraightBatch)
            {
                PoseStraightBatch(lane);
            }
        }
        else
        {
            EvaluateCollision(i, end);
        }
    }

    /// <summary>Poses the straight collisions waiting in <paramref name="lane"/>'s batch (gathered at the step's end) and empties it.</summary>
    private void PoseStraightBatch(StepLane lane)
    {
        lane.LanePoses += StraightPoses(lane);
        lane.StraightCount = 0;
    }

    /// <summary>
    /// True when colliding body <paramref name="i"/>'s collision is head-on (<see cref="CollisionState.Straight"/>), its centre not held under its reach, on a
    /// collider that does not move, with no pending surface, and its shape is one the lanes support (<see cref="LaneShape"/>):
    /// its pose is <see cref="CollisionPose"/>'s straight case in a fixed, unrotated frame with no push, which
    /// <see cref="StraightPoses"/> computes. A world that never queued a contact has every queue empty
    /// (<see cref="_contactsQueued"/>), and its bodies' queues are not read.
    /// </summary>
    private bool StraightOnStill(int i)
    {
        ref readonly CollisionState c = ref _collision[i];
        return c.Straight && !c.HoldsUnderReach && c.Surface.Kind == SurfaceKind.Collider && !c.Surface.IsBody && !_colliders[c.Surface.Index].IsKinematic && (!_contactsQueued || _pending[i].Count == 0) && LaneShape(_shape[i]);
    }

    /// <summary>
    /// True when body <paramref name="i"/> is alive, colliding, on time, not driven and in no island, its collision
    /// going on past <paramref name="end"/> with its maximum squash reported or still after <paramref name="end"/>, and
    /// no collider but its primary one in the world: PredictCollision's conditions for no event (its other one, a full
    /// queue of pending contacts, is left to the per-body path).
    /// </summary>
    private bool CollidesQuietly(int i, double end) => InQuietPhase(i, end, out int primary) && _colliderCount <= (primary >= 0 ? 1 : 0);

    /// <summary>
    /// <see cref="CollidesQuietly"/> in a world of several colliders: the others proved out of the collision's reach
    /// (<see cref="AloneInReach"/>) instead of absent.
    /// </summary>
    private bool CollidesQuietlyInReach(StepLane lane, int i, double start, double end) =>
        InQuietPhase(i, end, out int primary) && primary >= 0 && AloneInReach(lane, i, primary, start, end);

    /// <summary>
    /// True when body <paramref name="i"/> is alive, colliding, on time, not driven and in no island, its collision
    /// going on past <paramref name="end"/> with its maximum squash reported or still after <paramref name="end"/>;
    /// <paramref name="primary"/> is its primary collider (-1 for another body or a frame).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private bool InQuietPhase(int i, double end, out int primary)
    {
        primary = -1;
        ref readonly BodyState b = ref _body[i];
        if (b.Mode != BodyMode.Collision || b.Flags != BodyFlags.None || !_bodySlots[i].Alive || (_islandCount > 0 && _inIsland[i] != 0))
        {
            return false;
        }

        ref readonly CollisionState c = ref _collision[i];
        if (!(c.EndTime > end) || (!c.MaxSquashReported && c.StartTime + c.Interpolation.TimeMid <= end))
        {
            return false;
        }

        primary = c.Surface.Kind == SurfaceKind.Collider && !c.Surface.IsBody ? c.Surface.Index : -1;
        return true;
    }

    /// <summary>Whether quietly colliding bodies go through the collision pass (tests switch it off to compare).</summary>
    internal bool CollisionPass { get; set; } = true;

    /// <summary>Straight collisions the collision pass has posed in vector lanes, over every lane (tests).</summary>
    internal long LanePoseCount
    {
        get
        {
            long sum = 0;
            foreach (StepLane lane in _lanes)
            {
                sum += lane.LanePoses;
            }

            return sum;
        }
    }

    /// <summary>Bodies the collision pass has stepped, over every lane (tests).</summary>
    internal long QuietCollisionCount
    {
        get
        {
            long sum = 0;
            foreach (StepLane lane in _lanes)
            {
                sum += lane.QuietCollisions;
            }

            return sum;
        }
    }
}
