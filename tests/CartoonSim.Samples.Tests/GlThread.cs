using System;
using System.IO;
using CartoonSim.Demo.Headless;
using CartoonSim.Rendering;
using NUnit.Framework;

namespace CartoonSim.Samples.Tests;

/// <summary>
/// One headless <see cref="GlHost"/> (no MSAA, so silhouette edges are exact) with a <see cref="PictureRenderer"/>,
/// owned by a <see cref="GlWorkerThread"/>: a GL context belongs to one thread and a process may hold one host.
/// </summary>
internal static class GlThread
{
    private static readonly Lazy<GlWorkerThread> s_worker = new(() => new GlWorkerThread(new GlHostOptions { Headless = true, Width = 400, Height = 400, Samples = 0 }));

    // Created and used only on the GL thread.
    private static PictureRenderer? s_pictures;

    public static T Run<T>(Func<PictureRenderer, T> work) => s_worker.Value.Run(host =>
    {
        s_pictures ??= new PictureRenderer(host);
        s_pictures.DrawHalfSpaces = true;
        return work(s_pictures);
    });

    /// <summary>Runs <paramref name="work"/> on the GL thread with the host itself (e.g. for the interactive demo).</summary>
    public static T RunOnHost<T>(Func<GlHost, T> work) => s_worker.Value.Run(work);

    public static void Shutdown()
    {
        if (!s_worker.IsValueCreated)
        {
            return;
        }

        s_worker.Value.Run(_ =>
        {
            s_pictures?.Dispose();
            s_pictures = null;
        });
        s_worker.Value.Dispose();
    }

    /// <summary>Saves a test picture next to the test results and names it in the test output.</summary>
    public static string Save(Image image, string name)
    {
        string dir = Path.Combine(TestContext.CurrentContext.WorkDirectory, "samples-test-output");
        string path = Path.Combine(dir, name + ".png");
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
