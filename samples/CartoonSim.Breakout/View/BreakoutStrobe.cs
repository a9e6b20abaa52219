using System;
using CartoonSim.Breakout.Game;
using CartoonSim.Rendering;

namespace CartoonSim.Breakout.View;

/// <summary>
/// The time-lapse picture of a game (paper Figure 8): the game runs headless for some frames and the balls' and the
/// paddle's poses of every <see cref="EveryFrames"/>-th frame, up to the last, are drawn as ghosts over the final field.
/// The <c>render --strobe</c> command and the demo's <c>figures</c> command (docs/images/breakout.png) both draw it.
/// </summary>
public static class BreakoutStrobe
{
    /// <summary>Frames between two ghosts.</summary>
    public const int EveryFrames = 5;

    /// <summary>Most ghosts kept (the newest).</summary>
    public const int MaxGhosts = 18;

    /// <summary>Plays <paramref name="frames"/> frames of <paramref name="game"/> (the autopilot's or the scripted serve's) and draws the strobe into <paramref name="host"/>'s target.</summary>
    /// <returns>The picture and how many ghosts it shows.</returns>
    public static (Image Image, int Ghosts) Render(GlHost host, BreakoutGame game, int frames, bool autoplay)
    {
        ArgumentNullException.ThrowIfNull(host);
        ArgumentNullException.ThrowIfNull(game);
        ArgumentOutOfRangeException.ThrowIfNegative(frames);
        using var session = new RenderSession(host, game, autoplay);
        var strobe = new Strobe(capacity: MaxGhosts) { OldestOpacity = 0.2f };
        for (int f = 0; f < frames; f++)
        {
            session.Step();
            if ((frames - 1 - f) % EveryFrames == 0)
            {
                session.View.Record(strobe, game);
            }
        }

        return (session.Render(strobe), strobe.Count);
    }
}
