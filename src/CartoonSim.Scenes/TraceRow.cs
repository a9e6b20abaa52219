using System;
using System.Numerics;

namespace CartoonSim.Scenes;

/// <summary>One row of a trace file: one body at the end of one frame.</summary>
/// <param name="Time">World time at the end of the frame (s).</param>
/// <param name="Body">Index of the body in the traced list (scene order).</param>
/// <param name="Mode">The body's mode.</param>
/// <param name="Center">Centre (m).</param>
/// <param name="Orientation">Orientation of the deformation frame.</param>
/// <param name="Stretch">Scalar stretch along the principal axis.</param>
/// <param name="Velocity">Velocity (m/s).</param>
/// <param name="Events">Trace names of the body's events in the frame, joined with <c>;</c> (empty when none).</param>
public readonly record struct TraceRow(double Time, int Body, BodyMode Mode, Vector3 Center, Quaternion Orientation, float Stretch, Vector3 Velocity, string Events)
{
    /// <summary>The event trace names, in order (empty when none).</summary>
    public string[] EventNames => Events.Length == 0 ? [] : Events.Split(';');
}
