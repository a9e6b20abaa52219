using System.Numerics;

namespace CartoonSim.Scenes;

/// <summary>One row of an events file: one <see cref="CartoonEvent"/>, with its body and collider as scene indices.</summary>
/// <param name="Time">Exact world time of the event (s).</param>
/// <param name="Body">Index of the body in the listed bodies (scene order).</param>
/// <param name="Kind">What happened.</param>
/// <param name="Collider">Index of the collider in the listed colliders (scene order), or null when none (or not listed).</param>
/// <param name="Point">Contact point (m) for impacts and queued contacts; the centre otherwise.</param>
/// <param name="Normal">Contact normal, pointing away from the collider (zero where not applicable).</param>
/// <param name="Speed">Impact: normal approach speed; take-off: outgoing speed; otherwise the body's speed (m/s).</param>
public readonly record struct EventRow(double Time, int Body, CartoonEventKind Kind, int? Collider, Vector3 Point, Vector3 Normal, float Speed)
{
    /// <summary>Index of the other body of a body–body event in the listed bodies, or null when none (or not listed, or a file written before the column existed).</summary>
    public int? OtherBody { get; init; }
}
