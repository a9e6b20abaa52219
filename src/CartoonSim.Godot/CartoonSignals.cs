namespace CartoonSim.Godot;

/// <summary>The mapping from the core's <see cref="CartoonEventKind"/> to the body nodes' signals: pure, no engine needed.</summary>
public static class CartoonSignals
{
    /// <summary>
    /// The signal for an event kind. <see cref="CartoonEventKind.ContactQueued"/> (a second surface touched mid-collision
    /// and queued) has no signal: if that contact takes over when the collision ends, the core reports a take-off and
    /// then an impact, and those are signalled.
    /// </summary>
    /// <returns>False when the kind has no signal.</returns>
    public static bool TryMap(CartoonEventKind kind, out CartoonSignal signal)
    {
        switch (kind)
        {
            case CartoonEventKind.Impact: signal = CartoonSignal.Impact; return true;
            case CartoonEventKind.MaxSquash: signal = CartoonSignal.MaxSquash; return true;
            case CartoonEventKind.TakeOff: signal = CartoonSignal.TakeOff; return true;
            case CartoonEventKind.CameToRest: signal = CartoonSignal.Rest; return true;
            case CartoonEventKind.WokeUp: signal = CartoonSignal.Wake; return true;
            default: signal = default; return false;
        }
    }

    /// <summary>The Godot signal name (as passed to <c>Connect</c> or used from GDScript) of <paramref name="signal"/>.</summary>
    public static string Name(CartoonSignal signal) => signal switch
    {
        CartoonSignal.Impact => "Impact",
        CartoonSignal.MaxSquash => "MaxSquash",
        CartoonSignal.TakeOff => "TakeOff",
        CartoonSignal.Rest => "Rest",
        CartoonSignal.Wake => "Wake",
        _ => throw new System.ArgumentOutOfRangeException(nameof(signal), signal, "signal must be one of the CartoonSignal values."),
    };
}
