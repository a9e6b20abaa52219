using System;
using CartoonSim.Breakout;
using NUnit.Framework;

namespace CartoonSim.Breakout.Tests;

public sealed class OptionsTests
{
    [Test]
    public void RenderCommandParsesItsOptionsAndIsHeadless()
    {
        BreakoutOptions o = BreakoutOptions.Parse(["render", "--frames", "90", "--out", "d", "--every", "3", "--autoplay", "--strobe", "--size", "320x400"]);
        Assert.That(o.Render, Is.True);
        Assert.That(o.FrameCount, Is.EqualTo(90));
        Assert.That(o.Out, Is.EqualTo("d"));
        Assert.That(o.Every, Is.EqualTo(3));
        Assert.That(o.Autoplay && o.Strobe, Is.True);
        Assert.That(o.Host.Headless, Is.True);
        Assert.That((o.Host.Width, o.Host.Height), Is.EqualTo((320, 400)));
    }

    [Test]
    public void PlayIsTheDefaultAndLeavesTheDisplayToAutodetection()
    {
        BreakoutOptions o = BreakoutOptions.Parse(["--autoplay", "--frames", "10"]);
        Assert.That(o.Render, Is.False);
        Assert.That(o.Autoplay, Is.True);
        Assert.That(o.FrameCount, Is.EqualTo(10));
        Assert.That(o.Host.Headless, Is.Null);
        Assert.That(BreakoutOptions.Parse([]).FrameCount, Is.Zero, "play runs until the window closes");
        Assert.That(BreakoutOptions.Parse(["render"]).FrameCount, Is.EqualTo(600));
        Assert.That(BreakoutOptions.Parse(["--headless"]).Host.Headless, Is.True);
    }

    [TestCase("render", "--help")]
    [TestCase("render", "-h")]
    [TestCase("--help")]
    [TestCase("play", "--help")]
    public void HelpIsRecognised_ForEitherCommand(params string[] args) =>
        Assert.That(BreakoutOptions.Parse(args).Help, Is.True);

    [Test]
    public void RenderHelp_PrintsTheUsageAndExitsOk_AsAProcess()
    {
        var start = new System.Diagnostics.ProcessStartInfo("dotnet") { RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false };
        start.ArgumentList.Add(System.IO.Path.Combine(AppContext.BaseDirectory, "CartoonSim.Breakout.dll"));
        start.ArgumentList.Add("render");
        start.ArgumentList.Add("--help");
        start.Environment.Remove("DISPLAY");
        using var p = System.Diagnostics.Process.Start(start)!;
        var stdout = p.StandardOutput.ReadToEndAsync();
        var stderr = p.StandardError.ReadToEndAsync();
        Assert.That(p.WaitForExit(TimeSpan.FromSeconds(60)), Is.True);

        Assert.That(p.ExitCode, Is.Zero, stderr.Result);
        Assert.That(stdout.Result, Does.StartWith("usage: breakout").And.Contain("breakout render [--frames N]"));
        Assert.That(stderr.Result, Is.Empty);
    }

    [TestCase("fly")]
    [TestCase("--frames")]
    [TestCase("--frames", "-1")]
    [TestCase("--every", "0")]
    [TestCase("--bogus")]
    public void BadArgumentsAreReported(params string[] args) =>
        Assert.Throws<FormatException>(() => BreakoutOptions.Parse(args));
}
