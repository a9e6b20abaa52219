namespace CartoonSim.Breakout.Game;

/// <summary>
/// What the player did this frame. Positions are world metres; "pressed" flags are edges (true for one frame).
/// </summary>
public readonly record struct BreakoutInput
{
    /// <summary>Where the paddle should go (mouse), in world x; null = use <see cref="MoveAxis"/>.</summary>
    public float? PaddleTargetX { get; init; }

    /// <summary>Keyboard steering, -1 (left) .. 1 (right).</summary>
    public float MoveAxis { get; init; }

    /// <summary>Serve the ball (space, mouse click).</summary>
    public bool LaunchPressed { get; init; }

    /// <summary>Toggle pause (P, Escape).</summary>
    public bool PausePressed { get; init; }

    /// <summary>Start a new game (R; Enter on the win/lose screens).</summary>
    public bool RestartPressed { get; init; }

    /// <summary>Go back <see cref="BreakoutGame.RewindSeconds"/> seconds of play (Backspace).</summary>
    public bool RewindPressed { get; init; }

    public static BreakoutInput None => default;

    public static BreakoutInput TrackX(float x) => new() { PaddleTargetX = x };
}
