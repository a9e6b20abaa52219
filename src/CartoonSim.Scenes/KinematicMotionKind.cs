namespace CartoonSim.Scenes;

/// <summary>How a <see cref="KinematicMotion"/> drives its collider.</summary>
public enum KinematicMotionKind : byte
{
    /// <summary>Constant linear and angular velocity, set once when the world is created (<see cref="CartoonWorld.SetKinematicVelocity"/>).</summary>
    Velocity = 0,

    /// <summary>Timed waypoints followed piecewise-linearly, holding the last (a <see cref="CartoonWorld.MoveKinematic(ColliderId, System.Numerics.Vector3, System.Numerics.Quaternion)"/> target before each step).</summary>
    Path = 1,
}
