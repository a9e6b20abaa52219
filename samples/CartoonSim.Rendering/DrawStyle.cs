using System.Numerics;

namespace CartoonSim.Rendering;

/// <summary>Per-draw options for <see cref="ToonRenderer.Draw(Mesh, Matrix4x4, Vector3, DrawStyle)"/>.</summary>
public readonly record struct DrawStyle
{
    public DrawStyle()
    {
    }

    /// <summary>Opacity 0..1; below 1 the draw is blended and sorted back to front after opaque ones.</summary>
    public float Alpha { get; init; } = 1f;

    public bool Outline { get; init; } = true;

    public Vector3 OutlineColour { get; init; } = Vector3.Zero;

    /// <summary>Outline width in pixels; null = <see cref="ToonRenderer.OutlineWidthPixels"/>.</summary>
    public float? OutlineWidthPixels { get; init; }

    /// <summary>Small white specular band.</summary>
    public bool Highlight { get; init; } = true;

    public static DrawStyle Default => new();
}
