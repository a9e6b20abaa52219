using System;

namespace CartoonSim;

public sealed partial class CartoonWorld
{
    private CartoonEvent[] _events;
    private int _eventCount;

    /// <summary>Index of the first event raised after the last step returned (by a call such as <see cref="SetVelocity"/>).</summary>
    private int _lateStart;

    /// <summary>
    /// What happened during the last <see cref="Step(float)"/>, in time order per body, in body order across bodies.
    /// Events raised between steps (a wake by <see cref="SetVelocity"/>) appear at once and are delivered again at the
    /// start of the next step's events, so a game that reads the span after each step sees every event. Transient: the
    /// span is valid only until the next step; copy what you keep. Removing colliders or bodies while reading it is safe.
    /// </summary>
    public ReadOnlySpan<CartoonEvent> Events => new(_events, 0, _eventCount);

    /// <summary>Starts a step's events: those raised since the last step come first, the last step's are dropped.</summary>
    private void BeginEvents()
    {
        int late = _eventCount - _lateStart;
        if (late > 0 && _lateStart > 0)
        {
            Array.Copy(_events, _lateStart, _events, 0, late);
        }

        _eventCount = Math.Max(late, 0);
    }

    /// <summary>Appends the lanes' events in lane order (range order is body order: the stream one thread would produce).</summary>
    private void MergeLaneEvents(int lanes)
    {
        for (int l = 0; l < lanes; l++)
        {
            World.StepLane lane = _lanes[l];
            for (int e = 0; e < lane.EventCount; e++)
            {
                PushEvent(lane.Events[e]);
            }
        }

        _lateStart = _eventCount;
    }

    private void PushEvent(in CartoonEvent e)
    {
        if (_eventCount == _events.Length)
        {
            // Grows only when a step produces more events than ever before; steady state allocates nothing.
            Array.Resize(ref _events, _events.Length * 2);
        }

        _events[_eventCount++] = e;
    }
}
