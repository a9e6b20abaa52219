using System;
using System.Collections.Concurrent;
using System.IO;
using System.Threading;
using CartoonSim.Rendering;
using NUnit.Framework;

namespace CartoonSim.Rendering.Tests;

/// <summary>
/// All GL work runs on one dedicated thread owning one headless <see cref="GlHost"/> (a GL context is
/// bound to a thread; NUnit may run tests on different workers). Results come back to the test thread.
/// </summary>
internal static class GlThread
{
    public const int Size = 256;

    private static readonly BlockingCollection<Action> s_queue = new();
    private static readonly Lazy<Thread> s_thread = new(Start);
    private static GlHost? s_host;
    private static Exception? s_startError;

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
                if (s_host is null)
                {
                    throw new InvalidOperationException("headless GL host failed to start", s_startError);
                }

                s_host.Target.Resize(Size, Size);
                s_host.BeginFrame();
                result = work(s_host);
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

    public static void Run(Action<GlHost> work) => Run<bool>(h => { work(h); return true; });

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

    /// <summary>Saves a test picture next to the test results.</summary>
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
                // Samples = 0: exact, unblended edges for pixel measurements.
                s_host = GlHost.Create(new GlHostOptions { Headless = true, Width = Size, Height = Size, Samples = 0 });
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
