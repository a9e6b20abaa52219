using System;
using System.IO;
using System.Reflection;
using System.Runtime.Loader;
using System.Threading;

namespace CartoonSim.Docs.Tests.Snippets;

/// <summary>
/// Runs a compiled snippet program in a collectible load context (its references resolve to the assemblies this test
/// already loaded) and captures what it writes to the console. Console output is process-wide: runs are sequential.
/// </summary>
public static class SnippetRunner
{
    private static readonly object s_console = new();

    /// <summary>Runs the entry point of <paramref name="build"/>; returns its console output, or throws what it threw.</summary>
    public static string Run(SnippetBuild build, TimeSpan limit)
    {
        ArgumentNullException.ThrowIfNull(build);
        if (!build.IsProgram || build.Image.Length == 0)
        {
            throw new ArgumentException("only a snippet program that compiled can run (top-level statements, no errors).", nameof(build));
        }

        lock (s_console)
        {
            var context = new AssemblyLoadContext("snippet", isCollectible: true);
            TextWriter console = Console.Out;
            using var output = new StringWriter { NewLine = "\n" };
            Exception? failure = null;
            try
            {
                Assembly assembly = context.LoadFromStream(new MemoryStream(build.Image));
                MethodInfo entry = assembly.EntryPoint ?? throw new InvalidOperationException("the program has no entry point");
                Console.SetOut(output);
                var thread = new Thread(() =>
                {
                    try
                    {
                        entry.Invoke(null, entry.GetParameters().Length == 0 ? null : [Array.Empty<string>()]);
                    }
                    catch (TargetInvocationException ex)
                    {
                        failure = ex.InnerException ?? ex;
                    }
                });
                thread.Start();
                if (!thread.Join(limit))
                {
                    throw new TimeoutException($"the snippet ran for more than {limit.TotalSeconds} s.");
                }
            }
            finally
            {
                Console.SetOut(console);
                context.Unload();
            }

            if (failure is not null)
            {
                throw new InvalidOperationException("the snippet threw " + failure.GetType().Name + ": " + failure.Message, failure);
            }

            return output.ToString();
        }
    }
}
