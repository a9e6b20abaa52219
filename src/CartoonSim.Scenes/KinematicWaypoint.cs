using System.Numerics;

namespace CartoonSim.Scenes;

/// <summary>
/// One point of a kinematic collider's scripted path: where it is at <paramref name="Time"/>. Between waypoints the
/// collider moves in a straight line at constant speed and turns at a constant rate (slerp); after the last it holds.
/// </summary>
/// <param name="Time">World time (s) at which the collider is here; finite, &gt; 0 and after the previous waypoint's.</param>
/// <param name="Position">The collider's position then (half-space: a point on the plane; box: the centre; hull: the local origin).</param>
/// <param name="Orientation">The collider's orientation then (unit quaternion), or null to keep the previous waypoint's (the collider's own for the first).</param>
public readonly record struct KinematicWaypoint(double Time, Vector3 Position, Quaternion? Orientation = null);
