using System.Numerics;

namespace CartoonSim.Breakout.Game;

/// <summary>A block still standing: its static box collider, centre, grid row (0 = top) and whether it drops a capsule.</summary>
public readonly record struct Block(ColliderId Collider, Vector3 Center, int Row, bool DropsCapsule);

/// <summary>A falling multi-ball capsule (not a simulated body: it falls straight down at a constant speed).</summary>
public readonly record struct Capsule(Vector3 Position);

/// <summary>A block broken <see cref="Age"/> seconds ago, for the renderer's pop effect.</summary>
public readonly record struct BlockPop(Vector3 Center, int Row, float Age);

/// <summary>Counters over one game, for tests and the HUD.</summary>
public sealed class GameStats
{
    public int BlocksBroken { get; internal set; }

    public int PaddleHits { get; internal set; }

    public int BallsLost { get; internal set; }

    public int CapsulesCaught { get; internal set; }

    public int BallsAdded { get; internal set; }

    /// <summary>Impacts of a ball on another ball (each ball's impact counts, so a meeting of two counts twice).</summary>
    public int BallHits { get; internal set; }
}
