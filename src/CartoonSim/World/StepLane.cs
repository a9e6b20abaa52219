using System;
using System.Threading;

namespace CartoonSim.World;

/// <summary>
/// What one thread needs while it steps a contiguous range of bodies: its own candidate buffer and event buffer, so
/// ranges can run in parallel. Events are merged in range order after the step, which is exactly the order one
/// thread would have produced; buffers grow only when a step needs more than any before it.
/// </summary>
internal sealed class StepLane : IThreadPoolWorkItem
{
    public int[] Candidates = new int[64];
    public CartoonEvent[] Events;
    public int EventCount;

    /// <summary>The first exception an <see cref="IImpactResponse"/> threw in this lane's range during the step.</summary>
    public Exception? ResponseFailure;

    /// <summary>Any other exception that escaped this lane's work (rethrown by the stepping thread).</summary>
    public Exception? Failure;

    /// <summary>Bytes this lane's pool-thread work has allocated, summed over steps (measured per thread, for the tests).</summary>
    public long AllocatedBytes;

    // The range this lane steps when queued to the thread pool.
    internal CartoonWorld? World;
    internal int First;
    internal int End;
    internal double Start;
    internal double Stop;
    internal CountdownEvent? Done;

    public StepLane(int eventCapacity) => Events = new CartoonEvent[Math.Max(1, eventCapacity)];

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
