using System.Numerics;

namespace CartoonSim.Demo.Interactive;

/// <summary>
/// Where the parameter panel's items ended up in the last frame (window units): a label wider than the panel is
/// clipped at its edge, and a panel taller than the window hides its last items.
/// </summary>
/// <param name="Position">Top-left corner of the panel.</param>
/// <param name="Size">Size of the panel.</param>
/// <param name="ContentRight">Right edge of the panel's content region (inside the padding and any scrollbar).</param>
/// <param name="WidestItemRight">Right edge of the widest item, label included.</param>
/// <param name="HiddenHeight">Content below the visible part of the panel (its vertical scroll range).</param>
/// <param name="Display">Size of the window the panel is drawn in.</param>
/// <param name="Items">Items measured.</param>
public sealed record PanelLayout(Vector2 Position, Vector2 Size, float ContentRight, float WidestItemRight, float HiddenHeight, Vector2 Display, int Items)
{
    /// <summary>Every label is inside the panel, the whole panel is inside the window and nothing is scrolled away.</summary>
    public bool Fits => Items > 0 && WidestItemRight <= ContentRight && HiddenHeight <= 0f
        && Position.X >= 0f && Position.Y >= 0f && Position.X + Size.X <= Display.X && Position.Y + Size.Y <= Display.Y;
}
