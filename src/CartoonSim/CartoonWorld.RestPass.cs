using System.Numerics;
using System.Runtime.CompilerServices;
using CartoonSim.World;

namespace CartoonSim;

/// <summary>
/// The rest pass: a body at rest on a static collider, with gravity still pressing it on and friction still holding it,
/// and no kinematic collider moving in the world, has nothing to predict and nothing to move. Its step is the pose
/// capture for render interpolation alone, so runs of such bodies are stepped here in a tight loop, like the free pass,
/// instead of one by one through the event loop.
/// </summary>
public sealed partial class CartoonWorld
{
    /// <summary>
    /// Steps the run of quietly resting bodies (<see cref="RestsQuietly"/>) that starts at <paramref name="first"/>, before
    /// <paramref name="last"/>; returns its length (0 when body <paramref name="first"/> is not one).
    /// </summary>
    /// <remarks>
    /// The same bits as the per-body path: for such a body StepBody captures its pose, PredictRest finds no event (its
    /// support is alive and static, the hold test passes, no kinematic collider moves, so no search runs) and
    /// AdvanceRest returns at once on a static support; the flags, the clock and the events are left as they were.
    /// </remarks>
    private int AdvanceQuietRestRun(StepLane lane, int first, int last)
    {
        if (!RestPass || _kinematicMoving != 0)
        {
            // A moving kinematic collider may reach a resting body: its search runs in PredictRest.
            return 0;
        }

        int i = first;
        while (i < last && RestsQuietly(i))
        {
            _previous[i] = SampleOf(i);
            i++;
        }

        lane.QuietRests += i - first;
        return i - first;
    }

    /// <summary>Whether quietly resting bodies go through the rest pass (tests switch it off to compare).</summary>
    internal bool RestPass { get; set; } = true;

    /// <summary>Bodies the rest pass has stepped, over every lane (tests).</summary>
    internal long QuietRestCount
    {
        get
        {
            long sum = 0;
            foreach (StepLane lane in _lanes)
            {
                sum += lane.QuietRests;
            }

            return sum;
        }
    }

    /// <summary>
    /// True when body <paramref name="i"/> is alive, at rest, on time, not driven and in no island, on a live static
    /// collider (not kinematic, not a body) whose normal gravity still presses it onto within its friction.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private bool RestsQuietly(int i)
    {
        ref readonly BodyState b = ref _body[i];
        if (b.Mode != BodyMode.Rest || b.Flags != BodyFlags.None || !_bodySlots[i].Alive || (_islandCount > 0 && _inIsland[i] != 0))
        {
            return false;
        }

        ref readonly RestState r = ref _rest[i];
        return r.Support.Kind == SurfaceKind.Collider && !r.Support.IsBody && SurfaceAlive(r.Support) &&
               !_colliders[r.Support.Index].IsKinematic && GravityHoldsRest(r.Normal, b.Style.Friction, out _);
    }

    /// <summary>
    /// The rest hold test on a support of normal <paramref name="n"/> (world frame): gravity presses the body onto it
    /// (<paramref name="press"/> &gt; 0, the pressing component) and its part along the plane is within friction
    /// <paramref name="friction"/> (the settling rule's own test with a little slack, so a rest it allows is never let
    /// go at once).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private bool GravityHoldsRest(Vector3 n, float friction, out float press)
    {
        press = -Vector3.Dot(_gravity, n);
        float slope = (_gravity + press * n).Length();
        return press > 0f && slope <= (friction + LevelSlope) * press + 1e-6f;
    }
}
