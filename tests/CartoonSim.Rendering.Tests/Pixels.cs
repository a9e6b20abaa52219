using System;
using System.Collections.Generic;
using CartoonSim.Rendering;

namespace CartoonSim.Rendering.Tests;

/// <summary>Pixel measurements on captured images.</summary>
internal static class Pixels
{
    public static bool Differs(Image img, int x, int y, (byte R, byte G, byte B) bg, int tolerance = 24)
    {
        var p = img[x, y];
        return Math.Abs(p.R - bg.R) + Math.Abs(p.G - bg.G) + Math.Abs(p.B - bg.B) > tolerance;
    }

    public static (byte R, byte G, byte B) Bg(System.Numerics.Vector3 c) =>
        ((byte)Math.Round(c.X * 255), (byte)Math.Round(c.Y * 255), (byte)Math.Round(c.Z * 255));

    /// <summary>Inclusive bounding box of pixels that differ from the background; null if none.</summary>
    public static (int MinX, int MinY, int MaxX, int MaxY)? BoundingBox(Image img, (byte R, byte G, byte B) bg)
    {
        int minX = int.MaxValue, minY = int.MaxValue, maxX = -1, maxY = -1;
        for (int y = 0; y < img.Height; y++)
        {
            for (int x = 0; x < img.Width; x++)
            {
                if (Differs(img, x, y, bg))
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

    public static int Width((int MinX, int MinY, int MaxX, int MaxY) b) => b.MaxX - b.MinX + 1;

    public static int Height((int MinX, int MinY, int MaxX, int MaxY) b) => b.MaxY - b.MinY + 1;

    /// <summary>Centroid of non-background pixels.</summary>
    public static (double X, double Y) Centroid(Image img, (byte R, byte G, byte B) bg)
    {
        double sx = 0, sy = 0;
        long n = 0;
        for (int y = 0; y < img.Height; y++)
        {
            for (int x = 0; x < img.Width; x++)
            {
                if (Differs(img, x, y, bg))
                {
                    sx += x + 0.5;
                    sy += y + 0.5;
                    n++;
                }
            }
        }

        return n == 0 ? (double.NaN, double.NaN) : (sx / n, sy / n);
    }

    /// <summary>4-connected components of non-background pixels, ignoring specks smaller than <paramref name="minPixels"/>.</summary>
    public static List<int> Components(Image img, (byte R, byte G, byte B) bg, int minPixels = 10)
    {
        bool[] seen = new bool[img.Width * img.Height];
        List<int> sizes = new();
        Stack<int> stack = new();
        for (int start = 0; start < seen.Length; start++)
        {
            if (seen[start] || !Differs(img, start % img.Width, start / img.Width, bg))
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
                Span<(int, int)> nb = [(x - 1, y), (x + 1, y), (x, y - 1), (x, y + 1)];
                foreach ((int nx, int ny) in nb)
                {
                    if (nx < 0 || ny < 0 || nx >= img.Width || ny >= img.Height)
                    {
                        continue;
                    }

                    int j = (ny * img.Width) + nx;
                    if (!seen[j] && Differs(img, nx, ny, bg))
                    {
                        seen[j] = true;
                        stack.Push(j);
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

    public static bool NearBlack((byte R, byte G, byte B, byte A) p, int max = 50) => p.R <= max && p.G <= max && p.B <= max;
}
