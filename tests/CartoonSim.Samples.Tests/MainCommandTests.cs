using System;
using System.Diagnostics;
using System.IO;
using System.Linq;
using NUnit.Framework;
using StbImageSharp;

namespace CartoonSim.Samples.Tests;

/// <summary>The demo program itself, as a separate process with no display (as in CI).</summary>
[NonParallelizable]
public sealed class MainCommandTests
{
    private string _dir = "";

    [SetUp]
    public void SetUp()
    {
        _dir = Path.Combine(Path.GetTempPath(), "cartoonsim-demo-" + Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(_dir);
    }

    [TearDown]
    public void TearDown()
    {
        if (Directory.Exists(_dir))
        {
            Directory.Delete(_dir, recursive: true);
        }
    }

    [Test]
    public void MainCommand_WithoutDisplay_WritesAPngAndPrintsItsPath()
    {
        (int code, string stdout, string stderr) = RunDemo();
        TestContext.Out.WriteLine(stdout + stderr);
        Assert.That(code, Is.Zero, stderr);
        string? line = stdout.Split('\n').Select(l => l.Trim()).FirstOrDefault(l => l.StartsWith("wrote ", StringComparison.Ordinal));
        Assert.That(line, Is.Not.Null, "prints 'wrote PATH'");
        string path = line!["wrote ".Length..];
        Assert.That(Path.IsPathRooted(path), Is.True, "an absolute path");
        Assert.That(path, Does.StartWith(_dir), "under the working directory (out/)");
        Assert.That(File.Exists(path), Is.True, path);

        ImageResult png = ImageResult.FromMemory(File.ReadAllBytes(path), ColorComponents.RedGreenBlueAlpha);
        Assert.That((png.Width, png.Height), Is.EqualTo((800, 500)));
        int red = 0;
        for (int i = 0; i < png.Data.Length; i += 4)
        {
            byte r = png.Data[i], g = png.Data[i + 1], b = png.Data[i + 2];
            red += r > 50 && r > 2.5 * g && r > 2.5 * b ? 1 : 0;
        }

        Assert.That(red, Is.GreaterThan(2000), "the red ball's ghosts are in the picture");
    }

    [Test]
    public void RenderCommand_WritesOnePngPerFrame()
    {
        string frames = Path.Combine(_dir, "frames");
        (int code, string stdout, string stderr) = RunDemo("render", "--scene", "figure5", "--frames", "3", "--out", frames, "--size", "160x100");
        Assert.That(code, Is.Zero, stderr);
        Assert.That(stdout, Does.Contain("wrote 3 frames"));
        Assert.That(Directory.GetFiles(frames, "*.png").Select(Path.GetFileName), Is.EquivalentTo(new[] { "frame_00000.png", "frame_00001.png", "frame_00002.png" }));
    }

    [Test]
    public void RenderCommand_RejectsStrobeOptionsWithoutStrobe()
    {
        (int code, _, string stderr) = RunDemo("render", "--scene", "figure1", "--out", _dir, "--every", "3");
        Assert.That(code, Is.EqualTo(2));
        Assert.That(stderr, Does.Contain("need --strobe"));
    }

    [Test]
    public void RenderCommand_PrintsItsUsageAndExitsOk_WhenAskedForHelp()
    {
        (int code, string stdout, string stderr) = RunDemo("render", "--help");

        Assert.That(code, Is.Zero, stderr);
        Assert.That(stdout, Does.StartWith("usage: CartoonSim.Demo render --scene FILE"));
        Assert.That(stdout, Does.Contain("--strobe"));
        Assert.That(stderr, Is.Empty);
    }

    [Test]
    public void MainCommand_WithScreenshot_RunsTheInteractiveDemoOffscreen_WhenThereIsNoDisplay()
    {
        string shot = Path.Combine(_dir, "shot.png");
        (int code, string stdout, string stderr) = RunDemo("--frames", "30", "--screenshot", shot);

        Assert.That(code, Is.Zero, stderr);
        Assert.That(stdout, Does.Contain("offscreen").And.Contain("wrote " + shot));
        ImageResult png = ImageResult.FromMemory(File.ReadAllBytes(shot), ColorComponents.RedGreenBlueAlpha);
        Assert.That((png.Width, png.Height), Is.EqualTo((1280, 720)), "the demo window's default size");
        // The panel (ImGui's dark window) covers the top-left corner; the scene's light background the rest.
        Assert.That(Brightness(png, 100, 200), Is.LessThan(60), "inside the panel");
        Assert.That(Brightness(png, 1200, 100), Is.GreaterThan(200), "the scene's background");
    }

    [Test]
    public void MainCommand_RejectsScreenshotWithoutFrames()
    {
        (int code, _, string stderr) = RunDemo("--screenshot", Path.Combine(_dir, "shot.png"));

        Assert.That(code, Is.EqualTo(2));
        Assert.That(stderr, Does.Contain("--screenshot needs --frames"));
    }

    [Test]
    public void FiguresCommand_DrawsTheBreakoutPicture_WithTheBreakoutSamplesOwnStrobe()
    {
        string figures = Path.Combine(_dir, "figures");
        (int code, string stdout, string stderr) = RunDemo("figures", "--out", figures, "--only", "breakout");
        Assert.That(code, Is.Zero, stderr);
        Assert.That(stdout, Does.Contain("breakout.png"));
        Assert.That(Directory.GetFiles(figures).Select(Path.GetFileName), Is.EqualTo(new[] { "breakout.png" }), "--only breakout draws that one");

        // The documented equivalent: the Breakout sample's own render command.
        string own = Path.Combine(_dir, "own.png");
        (int breakoutCode, _, string breakoutErr) = Run("CartoonSim.Breakout.dll", "render", "--autoplay", "--strobe", "--frames", "1800", "--out", own);
        Assert.That(breakoutCode, Is.Zero, breakoutErr);

        ImageResult figure = ImageResult.FromMemory(File.ReadAllBytes(Path.Combine(figures, "breakout.png")), ColorComponents.RedGreenBlueAlpha);
        ImageResult sample = ImageResult.FromMemory(File.ReadAllBytes(own), ColorComponents.RedGreenBlueAlpha);
        Assert.That((figure.Width, figure.Height), Is.EqualTo((640, 800)));
        Assert.That(figure.Data, Is.EqualTo(sample.Data), "the same pixels as `CartoonSim.Breakout render --autoplay --strobe --frames 1800`");
        int white = 0;
        for (int i = 0; i < figure.Data.Length; i += 4)
        {
            byte r = figure.Data[i], g = figure.Data[i + 1], b = figure.Data[i + 2];
            white += r > 150 && Math.Abs(r - g) < 12 && Math.Abs(g - b) < 12 ? 1 : 0;
        }

        Assert.That(white, Is.GreaterThan(18 * 40), "the ball ghosts are in the picture");
    }

    private static int Brightness(ImageResult png, int x, int y)
    {
        int i = ((y * png.Width) + x) * 4;
        return (png.Data[i] + png.Data[i + 1] + png.Data[i + 2]) / 3;
    }

    private (int Code, string Stdout, string Stderr) RunDemo(params string[] args) => Run("CartoonSim.Demo.dll", args);

    private (int Code, string Stdout, string Stderr) Run(string program, params string[] args)
    {
        string dll = Path.Combine(AppContext.BaseDirectory, program);
        var start = new ProcessStartInfo("dotnet") { WorkingDirectory = _dir, RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false };
        start.ArgumentList.Add(dll);
        foreach (string a in args)
        {
            start.ArgumentList.Add(a);
        }

        start.Environment.Remove("DISPLAY");
        start.Environment.Remove("WAYLAND_DISPLAY");
        using Process p = Process.Start(start)!;
        var stdout = p.StandardOutput.ReadToEndAsync();
        var stderr = p.StandardError.ReadToEndAsync();
        Assert.That(p.WaitForExit(TimeSpan.FromSeconds(60)), Is.True, "the demo finished");
        return (p.ExitCode, stdout.Result, stderr.Result);
    }
}
