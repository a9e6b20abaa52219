using System;
using System.Collections.Concurrent;
using System.IO;
using System.Threading;
using CartoonSim.Rendering;
using NUnit.Framework;

namespace CartoonSim.Breakout.Tests;

/// <summary>
/// One headless <see cref="GlHost"/> on one dedicated thread (a GL context belongs to a thread; NUnit may run
/// tests on several workers). Work is queued to it and its result or exception comes back.
/// </summary>
internal static class GlWorker
{
    public const int Width = 320, Height = 400;

    private static readonly BlockingCollection<Action> s_queue = new();
    private static readonly Lazy<Thread> s_thread = new(Start);
    private static GlHost? s_host;
    private static Exception? s_startError;

    public static string OutputDir
    {
        get
        {
            string dir = Path.Combine(TestContext.CurrentContext.WorkDirectory, "breakout-test-output");
            Directory.CreateDirectory(dir);
            return dir;
        }
    }

    public static T Run<T>(Func<GlHost, T> work)
    {
        _ = s_thread.Value;
        T result = default!;
        Exception? error = null;
        using ManualResetEventSlim done = new();
        s_queue.Add(() =>
        {
            try
            {
                result = work(s_host ?? throw new InvalidOperationException("headless GL host failed to start", s_startError));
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

        s_queue.Add(() => { s_host?.Dispose(); s_host = null; });
        s_queue.CompleteAdding();
        s_thread.Value.Join(TimeSpan.FromSeconds(10));
    }

    public static string Save(Image image, string name)
    {
        string path = Path.Combine(OutputDir, name + ".png");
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
                s_host = GlHost.Create(new GlHostOptions { Headless = true, Width = Width, Height = Height, Samples = 0 });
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
    public void TearDown() => GlWorker.Shutdown();
}
