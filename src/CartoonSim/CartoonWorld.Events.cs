using System;

namespace CartoonSim;

public sealed partial class CartoonWorld
{
    private CartoonEvent[] _events;
    private int _eventCount;

    /// <summary>Events raised between steps (by a call such as <see cref="SetVelocity"/>), held for the next step.</summary>
    private CartoonEvent[] _lateEvents = new CartoonEvent[8];
    private int _lateCount;

    /// <summary>
    /// What happened during the last <see cref="Step(float)"/>, in time order per body, in body order across bodies.
    /// Events raised by calls between steps (a wake by <see cref="SetVelocity"/>) are delivered first in the next step's
    /// events, so a game that reads the span after each step sees every event exactly once. Transient: the span is valid
    /// only until the next step; copy what you keep. Removing colliders or bodies while reading it is safe.
    /// </summary>
    public ReadOnlySpan<CartoonEvent> Events => new(_events, 0, _eventCount);

    /// <summary>Starts a step's events: those raised since the last step come first, the last step's are dropped.</summary>
    private void BeginEvents()
    {
        _eventCount = 0;
        for (int k = 0; k < _lateCount; k++)
        {
            PushEvent(_lateEvents[k]);
        }

        _lateCount = 0;
    }

    /// <summary>Holds an event raised between steps for the next step's events.</summary>
    private void PushLateEvent(in CartoonEvent e)
    {
        if (_lateCount == _lateEvents.Length)
        {
            Array.Resize(ref _lateEvents, _lateEvents.Length * 2);
        }

        _lateEvents[_lateCount++] = e;
    }

    /// <summary>
    /// Appends the lanes' events in lane order (range order is body order: the stream one thread would produce), with the
    /// <paramref name="islandEvents"/> island events (sorted by body) merged in at their bodies' places.
    /// </summary>
    private void MergeLaneEvents(int lanes, int islandEvents)
    {
        int next = 0;
        for (int l = 0; l < lanes; l++)
        {
            World.StepLane lane = _lanes[l];
            for (int e = 0; e < lane.EventCount; e++)
            {
                int body = lane.Events[e].Body.Index;
                while (next < islandEvents && _islandEvents[next].Body.Index < body)
                {
                    PushEvent(_islandEvents[next++]);
                }

                PushEvent(lane.Events[e]);
            }
        }

        while (next < islandEvents)
        {
            PushEvent(_islandEvents[next++]);
        }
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
