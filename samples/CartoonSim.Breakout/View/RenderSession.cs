using System;
using CartoonSim.Breakout.Game;
using CartoonSim.Rendering;

namespace CartoonSim.Breakout.View;

/// <summary>
/// A game driven without a person, frame by frame, rendered into a <see cref="GlHost"/>'s target on demand:
/// the autopilot plays, or (without autoplay) the paddle stays put and the ball is served automatically.
/// Used by the headless <c>render</c> command and the render tests.
/// </summary>
public sealed class RenderSession : IDisposable
{
    /// <summary>Fixed frame time of headless runs (s).</summary>
    public const float FrameTime = 1f / 60f;

    private readonly GlHost _host;
    private readonly Autopilot? _pilot;
    private readonly BreakoutView _view;

    public RenderSession(GlHost host, BreakoutGame game, bool autoplay, bool hud = true)
    {
        ArgumentNullException.ThrowIfNull(host);
        ArgumentNullException.ThrowIfNull(game);
        _host = host;
        Game = game;
        _pilot = autoplay ? new Autopilot(game.Settings.Seed) : null;
        _view = new BreakoutView(host.GL, hud, fontScale: Math.Clamp(host.Height / 500f, 1f, 2.5f));
    }

    public BreakoutGame Game { get; }

    public BreakoutView View => _view;

    /// <summary>Frames stepped so far.</summary>
    public int Frame { get; private set; }

    /// <summary>Advances the game by one frame of scripted input.</summary>
    public void Step()
    {
        BreakoutInput input = _pilot?.Decide(Game) ?? new BreakoutInput
        {
            LaunchPressed = Game.State == GameState.Serving && Game.StateTime >= 0.5f,
            RestartPressed = Game.State is GameState.Won or GameState.Lost && Game.StateTime >= 2f,
        };
        Game.Update(FrameTime, input);
        Frame++;
    }

    /// <summary>Draws the current state and reads it back.</summary>
    public Image Render(Strobe? strobe = null)
    {
        _host.BeginFrame();
        _view.Draw(_host, Game, FrameTime, strobe);
        _host.Present();
        return _host.Capture();
    }

    public void Dispose() => _view.Dispose();
}
