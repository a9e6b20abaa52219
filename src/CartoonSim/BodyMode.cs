namespace CartoonSim;

/// <summary>The three modes of a body (paper §3 and §3.5).</summary>
public enum BodyMode : byte
{
    /// <summary>Ballistic point-mass flight; stretch follows speed, the principal axis follows the direction of travel.</summary>
    FreeSpace = 0,
    /// <summary>Inside a collision interpolation: squash, then stretch, rotating about the contact point.</summary>
    Collision = 1,
    /// <summary>At rest on a surface, undeformed, until the game (or a moving collider) pushes it.</summary>
    Rest = 2,
}
