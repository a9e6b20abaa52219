using System.IO;
using CartoonSim.Rendering;
using NUnit.Framework;
using StbImageSharp;

namespace CartoonSim.Rendering.Tests;

public sealed class PngTests
{
    [Test]
    public void PngRoundTripsPixelsTopRowFirst()
    {
        byte[] rgba = new byte[3 * 2 * 4];
        rgba[0] = 255; rgba[3] = 255;            // (0,0) red
        rgba[(5 * 4) + 2] = 255; rgba[(5 * 4) + 3] = 255; // (2,1) blue
        using MemoryStream ms = new();
        PngWriter.Write(ms, new Image(3, 2, rgba));
        ImageResult back = ImageResult.FromMemory(ms.ToArray(), ColorComponents.RedGreenBlueAlpha);
        Assert.That(back.Width, Is.EqualTo(3));
        Assert.That(back.Height, Is.EqualTo(2));
        Assert.That(back.Data, Is.EqualTo(rgba));
    }
}
