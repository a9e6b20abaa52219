using System;
using System.IO;
using StbImageSharp;

namespace CartoonSim.Docs.Tests.Pictures;

/// <summary>
/// How two PNGs differ: sizes, the number of pixels where some channel differs by more than
/// <see cref="ChannelTolerance"/>, and the largest channel difference.
/// <para>
/// The tolerance is chosen for Mesa llvmpipe, which draws every picture here: on one machine two runs give the same
/// bytes (measured: 0 differing pixels in all twelve pictures of <c>figures</c>), so what remains to absorb is a
/// rounding step in shading on another CPU (at most <see cref="ChannelTolerance"/> levels of 255) and a few edge
/// pixels (at most <see cref="MaxDifferingFraction"/> of the picture, 4 pixels of 800x500). A change of the
/// simulation moves outlines: a core change that moved two ghosts of Figure 1 by a fraction of a pixel changed 31.
/// </para>
/// </summary>
/// <param name="Committed">Width and height of the committed picture.</param>
/// <param name="Drawn">Width and height of the freshly drawn one.</param>
/// <param name="DifferingPixels">Pixels where a channel differs by more than <see cref="ChannelTolerance"/>.</param>
/// <param name="MaxChannelDelta">The largest difference of one channel, 0..255.</param>
public sealed record PictureDifference((int Width, int Height) Committed, (int Width, int Height) Drawn, int DifferingPixels, int MaxChannelDelta)
{
    /// <summary>Channel differences up to this many levels (of 255) are rounding, not a different picture.</summary>
    public const int ChannelTolerance = 2;

    /// <summary>The share of pixels that may differ by more than <see cref="ChannelTolerance"/>.</summary>
    public const double MaxDifferingFraction = 1e-5;

    /// <summary>Whether the drawn picture is the committed one, within the tolerances.</summary>
    public bool IsSame => Committed == Drawn && DifferingPixels <= MaxDifferingFraction * Committed.Width * Committed.Height;

    /// <summary>Compares the PNG files <paramref name="committed"/> and <paramref name="drawn"/>.</summary>
    public static PictureDifference Of(string committed, string drawn)
    {
        ImageResult a = Load(committed), b = Load(drawn);
        if (a.Width != b.Width || a.Height != b.Height)
        {
            return new PictureDifference((a.Width, a.Height), (b.Width, b.Height), Math.Max(a.Width * a.Height, b.Width * b.Height), 255);
        }

        int differing = 0, max = 0;
        for (int p = 0; p < a.Data.Length; p += 4)
        {
            int delta = 0;
            for (int c = 0; c < 4; c++)
            {
                delta = Math.Max(delta, Math.Abs(a.Data[p + c] - b.Data[p + c]));
            }

            max = Math.Max(max, delta);
            differing += delta > ChannelTolerance ? 1 : 0;
        }

        return new PictureDifference((a.Width, a.Height), (b.Width, b.Height), differing, max);
    }

    /// <inheritdoc />
    public override string ToString() => Committed != Drawn
        ? $"size {Committed.Width}x{Committed.Height} committed, {Drawn.Width}x{Drawn.Height} drawn"
        : $"{DifferingPixels} of {Committed.Width * Committed.Height} pixels differ by more than {ChannelTolerance} levels (at most {MaxDifferingFraction:P2} may; largest difference {MaxChannelDelta})";

    private static ImageResult Load(string path) => ImageResult.FromMemory(File.ReadAllBytes(path), ColorComponents.RedGreenBlueAlpha);
}
