using System;
using System.Diagnostics;
using System.IO;
using NUnit.Framework;
using StbImageSharp;

namespace CartoonSim.Samples.Tests;

/// <summary>The Jitter2 demo, run as a user would (its own process, headless GL): the drop's strobe, cartoon against rigid.</summary>
[NonParallelizable]
public sealed class JitterDemoTests
{
    private static (int Code, string Output) Run(params string[] args)
    {
        string dll = typeof(CartoonSim.JitterDemo.Program).Assembly.Location;
        var start = new ProcessStartInfo("dotnet") { RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false };
        start.ArgumentList.Add(dll);
        foreach (string a in args)
        {
            start.ArgumentList.Add(a);
        }

        using Process p = Process.Start(start)!;
        string output = p.StandardOutput.ReadToEnd() + p.StandardError.ReadToEnd();
        p.WaitForExit();
        return (p.ExitCode, output);
    }

    /// <summary>Rows (from the top) of the lowest red pixel at the drop's first bounce column band, and the red pixel count.</summary>
    private static (int Lowest, int Red) Measure(string path)
    {
        ImageResult png = ImageResult.FromMemory(File.ReadAllBytes(path), ColorComponents.RedGreenBlueAlpha);
        int lowest = -1, red = 0;
        for (int y = 0; y < png.Height; y++)
        {
            for (int x = 0; x < png.Width; x++)
            {
                int i = 4 * (y * png.Width + x);
                byte r = png.Data[i], g = png.Data[i + 1], b = png.Data[i + 2];
                if (r > 50 && r > 2.5 * g && r > 2.5 * b)
                {
                    red++;
                    lowest = Math.Max(lowest, y);
                }
            }
        }

        return (lowest, red);
    }

    [Test]
    public void RenderDropStrobe_DrawsTheCartoonBall_NeverBelowTheFloor_AndBesideTheRigidOne()
    {
        string dir = Path.Combine(Path.GetTempPath(), "cartoonsim-jitterdemo-" + Guid.NewGuid().ToString("N")[..8]);
        Directory.CreateDirectory(dir);
        try
        {
            string cartoon = Path.Combine(dir, "cartoon.png"), rigid = Path.Combine(dir, "rigid.png");
            var a = Run("render", "--drop", "--strobe", "--frames", "120", "--every", "5", "--size", "500x240", "--out", cartoon);
            Assert.That(a.Code, Is.EqualTo(0), a.Output);
            var b = Run("render", "--drop", "--strobe", "--rigid", "--frames", "120", "--every", "5", "--size", "500x240", "--out", rigid);
            Assert.That(b.Code, Is.EqualTo(0), b.Output);
            (int cartoonLowest, int cartoonRed) = Measure(cartoon);
            (int rigidLowest, int rigidRed) = Measure(rigid);
            // The floor's top is at y = 0, drawn at row 120 + 2.4 m x (240 / 5.4 m) = 226.7 of 240: no red below it.
            Assert.That(cartoonLowest, Is.LessThanOrEqualTo(228), "the drawn ball never below the floor");
            Assert.That(rigidLowest, Is.LessThanOrEqualTo(228));
            Assert.That(cartoonRed, Is.GreaterThan(2000), "the ball and its ghosts are drawn");
            Assert.That(Math.Abs(cartoonRed - rigidRed), Is.GreaterThan(200), "stretched and squashed ghosts cover a different area than rigid ones");
            Assert.That(Run("render", "--frames", "0", "--out", cartoon).Code, Is.EqualTo(2), "a bad option is a usage error");
        }
        finally
        {
            Directory.Delete(dir, recursive: true);
        }
    }
}
