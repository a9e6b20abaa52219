using System;
using System.Collections.Concurrent;
using System.IO;
using System.Threading;
using CartoonSim.Demo.Headless;
using CartoonSim.Rendering;
using NUnit.Framework;

namespace CartoonSim.Samples.Tests;

/// <summary>
/// One headless <see cref="GlHost"/> (no MSAA, so silhouette edges are exact) with a <see cref="PictureRenderer"/>,
/// owned by a dedicated thread: a GL context belongs to one thread and a process may hold one host.
/// </summary>
internal static class GlThread
{
    private static readonly BlockingCollection<Action> s_queue = new();
    private static readonly Lazy<Thread> s_thread = new(Start);
    private static GlHost? s_host;
    private static PictureRenderer? s_pictures;
    private static Exception? s_startError;

    public static T Run<T>(Func<PictureRenderer, T> work)
    {
        _ = s_thread.Value;
        T result = default!;
        Exception? error = null;
        using ManualResetEventSlim done = new();
        s_queue.Add(() =>
        {
            try
            {
                if (s_pictures is null)
                {
                    throw new InvalidOperationException("headless GL host failed to start", s_startError);
                }

                s_pictures.DrawHalfSpaces = true;
                result = work(s_pictures);
            }
            catch (Exception e)
            {
                error = e;
            }
            finally
            {
                done.Set();
            }
        });
        done.Wait();
        if (error is not null)
        {
            throw new InvalidOperationException("GL work failed: " + error.Message, error);
        }

        return result;
    }

    public static void Shutdown()
    {
        if (!s_thread.IsValueCreated)
        {
            return;
        }

        s_queue.Add(() =>
        {
            s_pictures?.Dispose();
            s_host?.Dispose();
            s_pictures = null;
            s_host = null;
        });
        s_queue.CompleteAdding();
        s_thread.Value.Join(TimeSpan.FromSeconds(10));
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

    private static Thread Start()
    {
        Thread t = new(() =>
        {
            try
            {
                s_host = GlHost.Create(new GlHostOptions { Headless = true, Width = 400, Height = 400, Samples = 0 });
                s_pictures = new PictureRenderer(s_host);
            }
            catch (Exception e)
            {
                s_startError = e;
            }

            foreach (Action a in s_queue.GetConsumingEnumerable())
            {
                a();
            }
        })
        { IsBackground = true, Name = "GL" };
        t.Start();
        return t;
    }
}

[SetUpFixture]
public sealed class GlSetUpFixture
{
    [OneTimeTearDown]
    public void TearDown() => GlThread.Shutdown();
}
