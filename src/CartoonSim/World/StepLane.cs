using System;
using System.Collections.Generic;
using System.Threading;

namespace CartoonSim.World;

/// <summary>
/// What one thread needs while it steps a contiguous range of bodies: its own candidate buffer and event buffer, so
/// ranges can run in parallel. Events are merged in range order after the step, which is exactly the order one
/// thread would have produced; buffers grow only when a step needs more than any before it.
/// </summary>
internal sealed class StepLane : IThreadPoolWorkItem
{
    /// <summary>At most this many hook exceptions are kept per lane and step (the rest are counted).</summary>
    public const int MaxKeptFailures = 16;

    public int[] Candidates = new int[64];
    public CartoonEvent[] Events;
    public int EventCount;

    /// <summary>This lane's index, in [0, WorkerCount): the worker an <see cref="IImpactResponse"/> call runs on.</summary>
    public readonly int Index;

    /// <summary>The exceptions an <see cref="IImpactResponse"/> threw in this lane's range during the step (allocated only on failure).</summary>
    public List<Exception>? ResponseFailures;

    /// <summary>How many hook exceptions this lane saw in the step (kept or not).</summary>
    public int ResponseFailureCount;

    /// <summary>Any other exception that escaped this lane's work (rethrown by the stepping thread).</summary>
    public Exception? Failure;

    /// <summary>Bytes this lane's pool-thread work has allocated, summed over steps (measured per thread, for the tests).</summary>
    public long AllocatedBytes;

    /// <summary>Mixed blocks of the free pass and renewed clearances this lane has stepped (diagnostics for tests).</summary>
    public long MixedBlocks;

    /// <inheritdoc cref="MixedBlocks"/>
    public long RenewedClearances;

    /// <summary>Lanes of mixed blocks that kept the free pass's vector alignment near their apex (diagnostics for tests).</summary>
    public long KeptVectorAligns;

    /// <summary>Bodies the rest pass has stepped (diagnostics for tests).</summary>
    public long QuietRests;

    /// <summary>Bodies the collision pass has stepped (diagnostics for tests).</summary>
    public long QuietCollisions;

    /// <summary>Proofs this lane made that a collision's primary collider is alone in its reach (diagnostics for tests).</summary>
    public long ReachProofs;

    /// <summary>How many straight collisions the collision pass poses at a time (CartoonWorld.StraightPoses).</summary>
    public const int StraightBatch = 16;

    /// <summary>
    /// Quietly colliding bodies of this lane's range whose pose at the step's end is still to be set: the collision pass
    /// gathers head-on ones here and poses them a batch at a time; empty between steps.
    /// </summary>
    public readonly int[] StraightBodies = new int[StraightBatch];

    /// <summary>How many bodies <see cref="StraightBodies"/> holds.</summary>
    public int StraightCount;

    /// <summary>
    /// The pose inputs of the bodies of <see cref="StraightBodies"/>, gathered by the collision pass as it meets each one
    /// (its collision's lines are then in cache): row r of slot k at <c>r * StraightBatch + k</c> (CartoonWorld.StraightPoses).
    /// </summary>
    public readonly float[] StraightInput = new float[CartoonWorld.StraightInputRows * StraightBatch];

    /// <summary>The anchor of each body's still collider frame, slot by slot as <see cref="StraightInput"/>.</summary>
    public readonly Geometry.Double3[] StraightAnchor = new Geometry.Double3[StraightBatch];

    /// <summary>Straight collisions the collision pass has posed in vector lanes (diagnostics for tests).</summary>
    public long LanePoses;

    /// <summary>Searches and slot checks a clearance proof stood for (diagnostics for tests).</summary>
    public long ProvedClear;

    // The range this lane steps when queued to the thread pool.
    internal CartoonWorld? World;
    internal int First;
    internal int End;
    internal double Start;
    internal double Stop;
    internal CountdownEvent? Done;

    public StepLane(int index, int eventCapacity)
    {
        Index = index;
        Events = new CartoonEvent[Math.Max(1, eventCapacity)];
    }

    public void Push(in CartoonEvent e)
    {
        if (EventCount == Events.Length)
        {
            Array.Resize(ref Events, Events.Length * 2);
        }

        Events[EventCount++] = e;
    }

    public void AddCandidate(ref int count, int collider)
    {
        if (count == Candidates.Length)
        {
            Array.Resize(ref Candidates, Candidates.Length * 2);
        }

        Candidates[count++] = collider;
    }

    /// <summary>Sorts the first <paramref name="count"/> candidates by slot (insertion sort: the lists are short).</summary>
    public void SortCandidates(int count)
    {
        int[] c = Candidates;
        for (int i = 1; i < count; i++)
        {
            int x = c[i];
            int j = i - 1;
            while (j >= 0 && c[j] > x)
            {
                c[j + 1] = c[j];
                j--;
            }

            c[j + 1] = x;
        }
    }

    /// <summary>Records an exception thrown by the impact hook; the step goes on with the default bounce.</summary>
    public void AddResponseFailure(Exception e)
    {
        ResponseFailureCount++;
        ResponseFailures ??= new List<Exception>();
        if (ResponseFailures.Count < MaxKeptFailures)
        {
            ResponseFailures.Add(e);
        }
    }

    /// <summary>Sorts this lane's events from <paramref name="first"/> on by time, keeping the order of equal times (one body's events, or one island's).</summary>
    public void SortEventsByTime(int first)
    {
        CartoonEvent[] e = Events;
        for (int i = first + 1; i < EventCount; i++)
        {
            CartoonEvent x = e[i];
            int j = i - 1;
            while (j >= first && e[j].Time > x.Time)
            {
                e[j + 1] = e[j];
                j--;
            }

            e[j + 1] = x;
        }
    }

    /// <summary>Runs on a thread-pool thread: steps this lane's range, then signals the stepping thread.</summary>
    public void Execute()
    {
        long before = GC.GetAllocatedBytesForCurrentThread();
        try
        {
            World!.StepRange(this, First, End, Start, Stop);
            AllocatedBytes += GC.GetAllocatedBytesForCurrentThread() - before;
        }
        catch (Exception e)
        {
            Failure = e;
        }
        finally
        {
            Done!.Signal();
        }
    }
}
