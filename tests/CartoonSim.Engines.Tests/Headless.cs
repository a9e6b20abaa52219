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
    }

    [LibraryImport("libc", EntryPoint = "setenv", StringMarshalling = StringMarshalling.Utf8, SetLastError = true)]
    private static partial int setenv(string name, string value, int overwrite);
}
