using System;

namespace CartoonSim.Rendering;

/// <summary>An RGBA8 image, rows top to bottom (as in a PNG).</summary>
public sealed class Image
{
    public Image(int width, int height, byte[] rgba)
    {
        ArgumentNullException.ThrowIfNull(rgba);
        if (rgba.Length != width * height * 4)
        {
            throw new ArgumentException($"expected {width * height * 4} bytes for {width}x{height} RGBA, got {rgba.Length}", nameof(rgba));
        }

        Width = width;
        Height = height;
        Rgba = rgba;
    }

    public int Width { get; }

    public int Height { get; }

    /// <summary>Pixel data, 4 bytes per pixel, row 0 = top of the picture.</summary>
    public byte[] Rgba { get; }

    /// <summary>Pixel at column x, row y (y = 0 is the top row).</summary>
    public (byte R, byte G, byte B, byte A) this[int x, int y]
    {
        get
        {
            int i = ((y * Width) + x) * 4;
            return (Rgba[i], Rgba[i + 1], Rgba[i + 2], Rgba[i + 3]);
        }
    }
}
