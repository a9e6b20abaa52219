using System;
using System.IO;
using CartoonSim.Rendering;
using NUnit.Framework;

namespace CartoonSim.Breakout.Tests;

/// <summary>
/// One headless <see cref="GlHost"/> on one <see cref="GlWorkerThread"/> (a GL context belongs to a thread; NUnit may
/// run tests on several workers). Work is queued to it and its result or exception comes back.
/// </summary>
internal static class GlWorker
{
    public const int Width = 320, Height = 400;

    private static readonly Lazy<GlWorkerThread> s_worker = new(() => new GlWorkerThread(new GlHostOptions { Headless = true, Width = Width, Height = Height, Samples = 0 }));

    public static string OutputDir
    {
        get
        {
            string dir = Path.Combine(TestContext.CurrentContext.WorkDirectory, "breakout-test-output");
            Directory.CreateDirectory(dir);
            return dir;
        }
    }

    public static T Run<T>(Func<GlHost, T> work) => s_worker.Value.Run(work);

    public static void Shutdown()
    {
        if (s_worker.IsValueCreated)
        {
            s_worker.Value.Dispose();
        }
    }

    public static string Save(Image image, string name)
    {
        string path = Path.Combine(OutputDir, name + ".png");
        PngWriter.Write(path, image);
        TestContext.Out.WriteLine("picture: " + path);
        return path;
    }
}

[SetUpFixture]
public sealed class GlSetUpFixture
{
    [OneTimeTearDown]
    public void TearDown() => GlWorker.Shutdown();
}
