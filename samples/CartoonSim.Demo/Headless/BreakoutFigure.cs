using CartoonSim.Breakout.Game;
using CartoonSim.Breakout.View;
using CartoonSim.Rendering;

namespace CartoonSim.Demo.Headless;

/// <summary>
/// docs/images/breakout.png (the paper's Figure 8, README's Breakout picture): the Breakout sample's autopilot plays
/// <see cref="Frames"/> frames of level 1 with seed <see cref="Seed"/>, drawn by <see cref="BreakoutStrobe"/> at the
/// game's window size. The same picture as <c>CartoonSim.Breakout render --autoplay --strobe --frames 1800</c>.
/// </summary>
public static class BreakoutFigure
{
    /// <summary>PNG file name.</summary>
    public const string FileName = "breakout.png";

    /// <summary>Frames played (30 s at 60 Hz: a caught capsule has added balls by then).</summary>
    public const int Frames = 1800;

    /// <summary>The game's seed (the autopilot's aim and the serve angles).</summary>
    public const int Seed = 1;

    /// <summary>Picture size: Breakout's default window.</summary>
    public const int Width = 640, Height = 800;

    /// <summary>Plays the game and draws the strobe into <paramref name="host"/>'s target (resized to the picture).</summary>
    public static (Image Image, int Ghosts, BreakoutGame Game) Render(GlHost host)
    {
        System.ArgumentNullException.ThrowIfNull(host);
        host.Target.Resize(Width, Height); // before the game's view is made: its HUD font scales with the height
        var game = new BreakoutGame(new BreakoutSettings { Seed = Seed });
        (Image image, int ghosts) = BreakoutStrobe.Render(host, game, Frames, autoplay: true);
        return (image, ghosts, game);
    }
}
