using System;
using System.Collections.Generic;
using System.Numerics;
using CartoonSim.Rendering;

namespace CartoonSim.Samples.Tests;

/// <summary>Pixel measurements on captured pictures.</summary>
internal static class Pixels
{
    /// <summary>
    /// A pixel of the red ball: red dominates whatever toon band shades it (the bands scale all channels alike).
    /// Background, ground, outlines and the white highlight are not.
    /// </summary>
    public static bool IsBallRed(Image img, int x, int y)
    {
        var p = img[x, y];
        return p.R > 50 && p.R > 2.5 * p.G && p.R > 2.5 * p.B;
    }

    /// <summary>Inclusive bounding box of the pixels matching <paramref name="match"/>; null if none.</summary>
    public static (int MinX, int MinY, int MaxX, int MaxY)? BoundingBox(Image img, Func<Image, int, int, bool> match)
    {
        int minX = int.MaxValue, minY = int.MaxValue, maxX = -1, maxY = -1;
        for (int y = 0; y < img.Height; y++)
        {
            for (int x = 0; x < img.Width; x++)
            {
                if (match(img, x, y))
                {
                    minX = Math.Min(minX, x);
                    maxX = Math.Max(maxX, x);
                    minY = Math.Min(minY, y);
                    maxY = Math.Max(maxY, y);
                }
            }
        }

        return maxX < 0 ? null : (minX, minY, maxX, maxY);
    }

    /// <summary>True where the pixel differs from <paramref name="background"/> by more than a small tolerance.</summary>
    public static Func<Image, int, int, bool> NotBackground(Vector3 background, int tolerance = 30)
    {
        int r = (int)Math.Round(background.X * 255), g = (int)Math.Round(background.Y * 255), b = (int)Math.Round(background.Z * 255);
        return (img, x, y) =>
        {
            var p = img[x, y];
            return Math.Abs(p.R - r) + Math.Abs(p.G - g) + Math.Abs(p.B - b) > tolerance;
        };
    }

    /// <summary>Sizes of the 8-connected components of matching pixels with at least <paramref name="minPixels"/> pixels.</summary>
    public static List<int> Components(Image img, Func<Image, int, int, bool> match, int minPixels)
    {
        bool[] seen = new bool[img.Width * img.Height];
        var sizes = new List<int>();
        var stack = new Stack<int>();
        for (int start = 0; start < seen.Length; start++)
        {
            if (seen[start] || !match(img, start % img.Width, start / img.Width))
            {
                continue;
            }

            int size = 0;
            seen[start] = true;
            stack.Push(start);
            while (stack.Count > 0)
            {
                int i = stack.Pop();
                size++;
                int x = i % img.Width, y = i / img.Width;
                for (int dy = -1; dy <= 1; dy++)
                {
                    for (int dx = -1; dx <= 1; dx++)
                    {
                        int nx = x + dx, ny = y + dy;
                        if (nx < 0 || ny < 0 || nx >= img.Width || ny >= img.Height)
                        {
                            continue;
                        }

                        int j = (ny * img.Width) + nx;
                        if (!seen[j] && match(img, nx, ny))
                        {
                            seen[j] = true;
                            stack.Push(j);
                        }
                    }
                }
            }

            if (size >= minPixels)
            {
                sizes.Add(size);
            }
        }

        return sizes;
    }
}
