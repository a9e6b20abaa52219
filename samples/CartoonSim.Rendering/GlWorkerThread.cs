using System;
using System.Collections.Concurrent;
using System.Threading;

namespace CartoonSim.Rendering;

/// <summary>
/// One <see cref="GlHost"/> owned by one dedicated thread: a GL context belongs to the thread that made it, and a
/// process may hold one host, while test runners and tools call from any thread. Work is queued to the thread and
/// its result (or exception) comes back to the caller.
/// </summary>
public sealed class GlWorkerThread : IDisposable
{
    private readonly BlockingCollection<Action> _queue = new();
    private readonly Thread _thread;
    private GlHost? _host;
    private Exception? _startError;
    private bool _disposed;

    /// <summary>Starts the thread and creates the host on it with <paramref name="options"/>.</summary>
    public GlWorkerThread(GlHostOptions options, string name = "GL")
    {
        ArgumentNullException.ThrowIfNull(options);
        _thread = new Thread(() =>
        {
            try
            {
                _host = GlHost.Create(options);
            }
            catch (Exception e)
            {
                _startError = e;
            }

            foreach (Action work in _queue.GetConsumingEnumerable())
            {
                work();
            }

            _host?.Dispose();
            _host = null;
        })
        { IsBackground = true, Name = name };
        _thread.Start();
    }

    /// <summary>Runs <paramref name="work"/> on the GL thread and returns its result; its exception is rethrown here, wrapped.</summary>
    /// <exception cref="InvalidOperationException">The host failed to start, or the work threw.</exception>
    public T Run<T>(Func<GlHost, T> work)
    {
        ArgumentNullException.ThrowIfNull(work);
        ObjectDisposedException.ThrowIf(_disposed, this);
        T result = default!;
        Exception? error = null;
        using var done = new ManualResetEventSlim();
        _queue.Add(() =>
        {
            try
            {
                result = work(_host ?? throw new InvalidOperationException("the GL host failed to start", _startError));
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

    /// <summary>Runs <paramref name="work"/> on the GL thread.</summary>
    public void Run(Action<GlHost> work)
    {
        ArgumentNullException.ThrowIfNull(work);
        Run<bool>(host =>
        {
            work(host);
            return true;
        });
    }

    /// <summary>Disposes the host on its thread and ends the thread.</summary>
    public void Dispose()
    {
        if (_disposed)
        {
            return;
        }

        _disposed = true;
        _queue.CompleteAdding();
        _thread.Join(TimeSpan.FromSeconds(10));
        _queue.Dispose();
    }
}
