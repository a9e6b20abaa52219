using System;

namespace CartoonSim;

public sealed partial class CartoonWorld
{
    private CartoonEvent[] _events;
    private int _eventCount;

    /// <summary>
    /// What happened during the last <see cref="Step(float)"/> (and calls made since, such as a wake by
    /// <see cref="SetVelocity"/>), in time order per body. Transient: the span is valid only until the next step;
    /// copy what you keep. Removing colliders or bodies while reading it is safe.
    /// </summary>
    public ReadOnlySpan<CartoonEvent> Events => new(_events, 0, _eventCount);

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
