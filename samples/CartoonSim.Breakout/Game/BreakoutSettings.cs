using System.Collections.Generic;

namespace CartoonSim.Breakout.Game;

/// <summary>How a <see cref="BreakoutGame"/> is set up.</summary>
public sealed record BreakoutSettings
{
    /// <summary>Levels played in order; clearing the last one wins.</summary>
    public IReadOnlyList<Level> Levels { get; init; } = Level.Campaign;

    public int Lives { get; init; } = 3;

    /// <summary>Index of the level a new game starts at.</summary>
    public int StartLevel { get; init; }

    /// <summary>Seed of the serve directions.</summary>
    public int Seed { get; init; } = 1;

    /// <summary>Longest simulation step (s); a longer frame is split.</summary>
    public float MaxStep { get; init; } = 1f / 60f;

    /// <summary>How long the "level cleared" message stays before the next level is served (s).</summary>
    public float LevelClearedSeconds { get; init; } = 1.5f;
}
