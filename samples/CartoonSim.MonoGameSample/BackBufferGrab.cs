using System;
using Microsoft.Xna.Framework;
using Microsoft.Xna.Framework.Graphics;

namespace CartoonSim.MonoGameSample;

/// <summary>
/// A component drawn after every other one that copies the back buffer when <see cref="Armed"/>, before the frame is
/// presented (after a swap the back buffer's contents are undefined).
/// </summary>
public sealed class BackBufferGrab : DrawableGameComponent
{
    /// <summary>Creates the grab; add it to <c>game.Components</c>.</summary>
    public BackBufferGrab(Game game)
        : base(game)
    {
        DrawOrder = int.MaxValue;
    }

    /// <summary>When true, the next draw copies the back buffer into <see cref="Pixels"/> and disarms.</summary>
    public bool Armed { get; set; }

    /// <summary>The last copy, row by row from the top-left (empty before the first).</summary>
    public Color[] Pixels { get; private set; } = Array.Empty<Color>();

    /// <summary>Back buffer width of the last copy.</summary>
    public int Width { get; private set; }

    /// <summary>Back buffer height of the last copy.</summary>
    public int Height { get; private set; }

    /// <summary>Copies the back buffer if armed.</summary>
    public override void Draw(GameTime gameTime)
    {
        if (Armed)
        {
            PresentationParameters pp = GraphicsDevice.PresentationParameters;
            Width = pp.BackBufferWidth;
            Height = pp.BackBufferHeight;
            Pixels = new Color[Width * Height];
            GraphicsDevice.GetBackBufferData(Pixels);
            Armed = false;
        }

        base.Draw(gameTime);
    }
}
