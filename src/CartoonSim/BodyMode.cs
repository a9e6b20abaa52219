namespace CartoonSim;

/// <summary>The modes of a body: the paper's three (§3, §3.5) and sliding, its future work.</summary>
public enum BodyMode : byte
{
    /// <summary>Ballistic point-mass flight; stretch follows speed, the principal axis follows the direction of travel.</summary>
    FreeSpace = 0,
    /// <summary>Inside a collision interpolation: squash, then stretch, rotating about the contact point.</summary>
    Collision = 1,
    /// <summary>At rest on a surface, undeformed, until the game (or a moving collider) pushes it.</summary>
    Rest = 2,
    /// <summary>Sliding (or rolling) along a supporting surface under gravity and friction, stretched along its motion.</summary>
    Slide = 3,
}
