using System;
using System.Numerics;

namespace CartoonSim.Scenes;

/// <summary>
/// A path motion resolved against its collider's start pose: knot 0 is the start at time 0, knot i + 1 is waypoint i
/// with its orientation filled in (an omitted one keeps the previous). Sampling allocates nothing.
/// </summary>
internal sealed class WaypointTrack
{
    private readonly double[] _times;
    private readonly Vector3[] _positions;
    private readonly Quaternion[] _orientations;

    public WaypointTrack(KinematicMotion path, Vector3 position, Quaternion orientation)
    {
        int n = path.Waypoints.Count + 1;
        _times = new double[n];
        _positions = new Vector3[n];
        _orientations = new Quaternion[n];
        _positions[0] = position;
        _orientations[0] = Quaternion.Normalize(orientation);
        for (int i = 1; i < n; i++)
        {
            KinematicWaypoint w = path.Waypoints[i - 1];
            _times[i] = w.Time;
            _positions[i] = w.Position;
            _orientations[i] = w.Orientation is Quaternion q ? Quaternion.Normalize(q) : _orientations[i - 1];
        }
    }

    /// <summary>Number of knots (the start and every waypoint).</summary>
    public int Count => _times.Length;

    /// <summary>Knot <paramref name="i"/>'s time, position and (normalised) orientation.</summary>
    public (double Time, Vector3 Position, Quaternion Orientation) Knot(int i) => (_times[i], _positions[i], _orientations[i]);

    /// <summary>
    /// The pose at <paramref name="time"/>: the start before time 0, the last knot from its time on, otherwise the
    /// straight-line (slerp) blend of the two knots around it. <paramref name="cursor"/> remembers the leg for the next
    /// call, so a run forward in time costs O(1) per sample.
    /// </summary>
    public void Sample(double time, ref int cursor, out Vector3 position, out Quaternion orientation)
    {
        int last = _times.Length - 1;
        if (!(time > 0.0))
        {
            cursor = 0;
            position = _positions[0];
            orientation = _orientations[0];
            return;
        }

        if (time >= _times[last])
        {
            cursor = last;
            position = _positions[last];
            orientation = _orientations[last];
            return;
        }

        // Find the leg [k, k + 1] with times[k] <= time < times[k + 1].
        int k = Math.Clamp(cursor, 0, last - 1);
        if (_times[k] > time)
        {
            k = 0;
        }

        while (_times[k + 1] <= time)
        {
            k++;
        }

        cursor = k;
        float u = (float)((time - _times[k]) / (_times[k + 1] - _times[k]));
        Vector3 p0 = _positions[k];
        position = p0 + (_positions[k + 1] - p0) * u;
        orientation = _orientations[k] == _orientations[k + 1]
            ? _orientations[k]
            : Quaternion.Normalize(Quaternion.Slerp(_orientations[k], _orientations[k + 1], u));
    }
}
