using System;
using System.IO;
using CartoonSim.Rendering;
using NUnit.Framework;

namespace CartoonSim.Rendering.Tests;

/// <summary>
/// All GL work runs on one <see cref="GlWorkerThread"/> owning one headless host (a GL context is bound to a thread;
/// NUnit may run tests on different workers). Results come back to the test thread.
/// </summary>
internal static class GlThread
{
    public const int Size = 256;

    // Samples = 0: exact, unblended edges for pixel measurements.
    private static readonly Lazy<GlWorkerThread> s_worker = new(() => new GlWorkerThread(new GlHostOptions { Headless = true, Width = Size, Height = Size, Samples = 0 }));

    public static string OutputDir
    {
        get
        {
            string dir = Environment.GetEnvironmentVariable("CARTOONSIM_RENDER_TEST_OUT")
                ?? Path.Combine(TestContext.CurrentContext.WorkDirectory, "render-test-output");
            Directory.CreateDirectory(dir);
            return dir;
        }
    }

    public static T Run<T>(Func<GlHost, T> work) => s_worker.Value.Run(host =>
    {
        host.Target.Resize(Size, Size);
        host.BeginFrame();
        return work(host);
    });

    public static void Run(Action<GlHost> work) => Run<bool>(h =>
    {
        work(h);
        return true;
    });

    public static void Shutdown()
    {
        if (s_worker.IsValueCreated)
        {
            s_worker.Value.Dispose();
        }
    }

    /// <summary>Saves a test picture next to the test results.</summary>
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
    public void TearDown() => GlThread.Shutdown();
}
