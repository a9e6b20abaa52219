namespace CartoonSim.Breakout.Game;

/// <summary>Where the game is in its loop: serve, play, level cleared, won or lost; pause holds any of them.</summary>
public enum GameState
{
    /// <summary>The ball sits on the paddle until the player launches it.</summary>
    Serving,

    /// <summary>Balls are in flight.</summary>
    Playing,

    /// <summary>Every block of a level is gone; the next level starts after a short pause.</summary>
    LevelCleared,

    /// <summary>The last level is cleared.</summary>
    Won,

    /// <summary>No lives left.</summary>
    Lost,
}
