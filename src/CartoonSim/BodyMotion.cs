using System.Numerics;

namespace CartoonSim;

/// <summary>The motion component of a body: centre (m) and velocity (m/s).</summary>
/// <param name="Center">Centre (m).</param>
/// <param name="Velocity">Velocity (m/s).</param>
public readonly record struct BodyMotion(Vector3 Center, Vector3 Velocity);
