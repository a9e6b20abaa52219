namespace CartoonSim.Colliders;

/// <summary>The kinds of static or kinematic collider.</summary>
public enum ColliderKind : byte
{
    /// <summary>An infinite half-space: everything below a plane is solid.</summary>
    HalfSpace = 0,
    /// <summary>An oriented box.</summary>
    Box = 1,
    /// <summary>The convex hull of a point cloud.</summary>
    Hull = 2,
}
