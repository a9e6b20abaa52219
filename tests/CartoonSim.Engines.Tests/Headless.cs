using System;
using System.IO;
using System.Runtime.InteropServices;

namespace CartoonSim.Engines.Tests;

/// <summary>
/// MonoGame DesktopGL games under test run on SDL's offscreen video driver: a real OpenGL context from Mesa (llvmpipe)
/// through EGL, with no X server and no window. Nothing here looks for a display, so a test cannot skip for lack of one:
/// if SDL or GL cannot start, the test fails.
/// </summary>
internal static partial class Headless
{
    /// <summary>
    /// Selects the offscreen driver before SDL starts (SDL reads the process environment, which .NET's own copy does not
    /// reach), and loads the SDL2 that MonoGame ships next to the test assembly: MonoGame looks for it beside the entry
    /// assembly, which under <c>dotnet test</c> is the test host, then by bare name, which then finds this loaded copy.
    /// </summary>
    public static void UseOffscreenVideo()
    {
        if (!OperatingSystem.IsLinux())
        {
            return;
        }

        if (setenv("SDL_VIDEODRIVER", "offscreen", 1) != 0)
        {
            throw new InvalidOperationException("setenv(SDL_VIDEODRIVER) failed: " + Marshal.GetLastPInvokeError());
        }

        NativeLibrary.Load(Path.Combine(AppContext.BaseDirectory, "runtimes", "linux-x64", "native", "libSDL2-2.0.so.0"));

        // MonoGame looks its GL entry points up once a process, but SDL unloads the GL library when a game's window
        // closes, and the next game's window loads it again, often at another address: the second game of a process then
        // called through stale pointers (SIGSEGV in libGLdispatch, libX11 or libxcb, exit 139: every run for a while on
        // the CI machine, by chance of where the library landed). Held open here, they never leave the process, so the
        // pointers stay good (0 of 8 runs passed without, 4 of 4 with).
        foreach (string gl in GlLibraries)
        {
            NativeLibrary.TryLoad(gl, out _);
        }
    }

    /// <summary>The GL libraries (libglvnd's dispatch, GLX and EGL) kept loaded for the process's life.</summary>
    private static readonly string[] GlLibraries = ["libGLdispatch.so.0", "libGLX.so.0", "libGL.so.1", "libEGL.so.1"];

    [LibraryImport("libc", EntryPoint = "setenv", StringMarshalling = StringMarshalling.Utf8, SetLastError = true)]
    private static partial int setenv(string name, string value, int overwrite);
}
