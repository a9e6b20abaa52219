using System;
using System.IO;
using StbImageWriteSharp;

namespace CartoonSim.Rendering;

/// <summary>Writes <see cref="Image"/>s as PNG files via StbImageWriteSharp.</summary>
public static class PngWriter
{
    public static void Write(string path, Image image)
    {
        ArgumentNullException.ThrowIfNull(path);
        ArgumentNullException.ThrowIfNull(image);
        string? dir = Path.GetDirectoryName(Path.GetFullPath(path));
        if (!string.IsNullOrEmpty(dir))
        {
            Directory.CreateDirectory(dir);
        }

        using FileStream fs = File.Create(path);
        Write(fs, image);
    }

    public static void Write(Stream stream, Image image)
    {
        ArgumentNullException.ThrowIfNull(image);
        new ImageWriter().WritePng(image.Rgba, image.Width, image.Height, ColorComponents.RedGreenBlueAlpha, stream);
    }
}
