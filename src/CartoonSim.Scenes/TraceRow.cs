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

    /// <summary>
    /// The <c>other</c> column: for each event, in the order of <see cref="Events"/>, the index of the other body of a
    /// body–body event, joined with <c>;</c> (an entry is empty for an event with no other body); empty when no event
    /// of the row names another body, and in traces written before the column existed.
    /// </summary>
    public string OtherBodies { get; init; } = "";

    /// <summary>The other body of each event, in the order of <see cref="EventNames"/> (null where the event has none).</summary>
    public int?[] OtherBodyIndices
    {
        get
        {
            string[] names = EventNames;
            var others = new int?[names.Length];
            if (OtherBodies.Length > 0)
            {
                string[] f = OtherBodies.Split(';');
                for (int i = 0; i < others.Length && i < f.Length; i++)
                {
                    others[i] = f[i].Length == 0 ? null : int.Parse(f[i], System.Globalization.NumberStyles.None, System.Globalization.CultureInfo.InvariantCulture);
                }
            }

            return others;
        }
    }
}
