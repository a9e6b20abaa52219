using System;
using System.Collections.Generic;
using SDL;
using Silk.NET.OpenGL;

namespace CartoonSim.Rendering;

/// <summary>
/// SDL3 window + OpenGL 3.3 core context + an offscreen <see cref="RenderTarget"/>.
/// The scene is always rendered into the render target; in windowed mode <see cref="Present"/> blits it
/// to the window and swaps, in headless mode (SDL "offscreen" video driver, hidden window) it only resolves,
/// so <see cref="Capture"/> and <see cref="SavePng"/> work identically in both modes.
/// </summary>
public sealed unsafe class GlHost : IDisposable
{
    private readonly List<SDL_Event> _events = new();
    private SDL_Window* _window;
    private SDL_GLContextState* _context;
    private bool _disposed;

    private GlHost(GlHostOptions options)
    {
        Options = options;
        IsHeadless = options.Headless ?? !HasDisplay();
        if (IsHeadless)
        {
            // Must be set before SDL_Init; the env var is set too so child libraries/processes agree.
            Environment.SetEnvironmentVariable("SDL_VIDEO_DRIVER", "offscreen");
            SDL3.SDL_SetHint("SDL_VIDEO_DRIVER", "offscreen");
        }

        if (!SDL3.SDL_Init(SDL_InitFlags.SDL_INIT_VIDEO | SDL_InitFlags.SDL_INIT_EVENTS))
        {
            string? err = SDL3.SDL_GetError();
            SDL3.SDL_Quit();
            throw new InvalidOperationException($"SDL_Init failed ({(IsHeadless ? "offscreen" : "default")} video driver): {err}");
        }

        VideoDriver = SDL3.SDL_GetCurrentVideoDriver() ?? "?";

        SDL3.SDL_GL_ResetAttributes();
        SDL3.SDL_GL_SetAttribute(SDL_GLAttr.SDL_GL_CONTEXT_MAJOR_VERSION, 3);
        SDL3.SDL_GL_SetAttribute(SDL_GLAttr.SDL_GL_CONTEXT_MINOR_VERSION, 3);
        SDL3.SDL_GL_SetAttribute(SDL_GLAttr.SDL_GL_CONTEXT_PROFILE_MASK, (int)SDL_GLProfile.SDL_GL_CONTEXT_PROFILE_CORE);
        SDL3.SDL_GL_SetAttribute(SDL_GLAttr.SDL_GL_DOUBLEBUFFER, 1);
        SDL3.SDL_GL_SetAttribute(SDL_GLAttr.SDL_GL_DEPTH_SIZE, 24);
        SDL3.SDL_GL_SetAttribute(SDL_GLAttr.SDL_GL_STENCIL_SIZE, 8);

        SDL_WindowFlags flags = SDL_WindowFlags.SDL_WINDOW_OPENGL;
        if (IsHeadless)
        {
            flags |= SDL_WindowFlags.SDL_WINDOW_HIDDEN;
        }
        else if (options.Resizable)
        {
            flags |= SDL_WindowFlags.SDL_WINDOW_RESIZABLE | SDL_WindowFlags.SDL_WINDOW_HIGH_PIXEL_DENSITY;
        }

        _window = SDL3.SDL_CreateWindow(options.Title, options.Width, options.Height, flags);
        if (_window == null)
        {
            string? err = SDL3.SDL_GetError();
            SDL3.SDL_Quit();
            throw new InvalidOperationException($"SDL_CreateWindow failed (driver {VideoDriver}): {err}");
        }

        _context = SDL3.SDL_GL_CreateContext(_window);
        if (_context == null)
        {
            string? err = SDL3.SDL_GetError();
            SDL3.SDL_DestroyWindow(_window);
            SDL3.SDL_Quit();
            throw new InvalidOperationException($"SDL_GL_CreateContext (3.3 core) failed (driver {VideoDriver}): {err}");
        }

        SDL3.SDL_GL_MakeCurrent(_window, _context);
        if (!IsHeadless)
        {
            SDL3.SDL_GL_SetSwapInterval(options.VSync ? 1 : 0);
            SDL3.SDL_StartTextInput(_window); // text events for ImGui
        }

        GL = GL.GetApi(name => SDL3.SDL_GL_GetProcAddress(name));
        GlRenderer = GL.GetStringS(StringName.Renderer) ?? "?";
        GlVersion = GL.GetStringS(StringName.Version) ?? "?";

        (int w, int h) = IsHeadless ? (options.Width, options.Height) : WindowPixelSize();
        Target = new RenderTarget(GL, w, h, options.Samples);
    }

    public GlHostOptions Options { get; }

    /// <summary>Silk.NET GL bindings for the host's context.</summary>
    public GL GL { get; }

    public bool IsHeadless { get; }

    /// <summary>SDL's current video driver name, e.g. "offscreen", "x11", "wayland".</summary>
    public string VideoDriver { get; }

    /// <summary>GL_RENDERER string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".</summary>
    public string GlRenderer { get; }

    /// <summary>GL_VERSION string, e.g. "4.5 (Core Profile) Mesa 22.3.6".</summary>
    public string GlVersion { get; }

    /// <summary>Where frames are drawn; its size follows the window's pixel size in windowed mode.</summary>
    public RenderTarget Target { get; }

    public int Width => Target.Width;

    /// <summary>Window size in window units (mouse coordinates); equals the target size when headless.</summary>
    public (int Width, int Height) WindowSize
    {
        get
        {
            if (IsHeadless)
            {
                return (Target.Width, Target.Height);
            }

            int w, h;
            SDL3.SDL_GetWindowSize(_window, &w, &h);
            return (Math.Max(1, w), Math.Max(1, h));
        }
    }

    public int Height => Target.Height;

    /// <summary>Set once a quit or window-close event was pumped.</summary>
    public bool QuitRequested { get; private set; }

    /// <summary>The raw SDL window (for callers that need more SDL than the host wraps).</summary>
    public SDL_Window* Window => _window;

    /// <summary>
    /// Creates a host; headless when options ask for it or no display is found. When the mode was left to
    /// auto-detection (<see cref="GlHostOptions.Headless"/> = null) and the windowed attempt fails
    /// (e.g. DISPLAY set but unreachable), it retries headless. Only one host may exist per process.
    /// </summary>
    public static GlHost Create(GlHostOptions? options = null)
    {
        options ??= new GlHostOptions();
        if (options.Headless is null && HasDisplay())
        {
            try
            {
                return new GlHost(options with { Headless = false });
            }
            catch (InvalidOperationException e)
            {
                Console.Error.WriteLine($"GlHost: windowed mode failed ({e.Message}); falling back to headless");
                return new GlHost(options with { Headless = true });
            }
        }

        return new GlHost(options);
    }

    /// <summary>True when a windowing system looks reachable (X11 or Wayland on Linux; always on Windows/macOS).</summary>
    public static bool HasDisplay()
    {
        if (!OperatingSystem.IsLinux() && !OperatingSystem.IsFreeBSD())
        {
            return true;
        }

        return !string.IsNullOrEmpty(Environment.GetEnvironmentVariable("DISPLAY"))
            || !string.IsNullOrEmpty(Environment.GetEnvironmentVariable("WAYLAND_DISPLAY"));
    }

    /// <summary>Makes this host's GL context current on the calling thread.</summary>
    public void MakeCurrent()
    {
        if (!SDL3.SDL_GL_MakeCurrent(_window, _context))
        {
            throw new InvalidOperationException($"SDL_GL_MakeCurrent failed: {SDL3.SDL_GetError()}");
        }
    }

    /// <summary>
    /// Pumps SDL events, handles quit/close and resize itself, and returns every event pumped this call
    /// (keyboard, mouse motion/buttons/wheel, text input, window…) for the caller, e.g. an ImGui backend.
    /// The list is reused by the next call.
    /// </summary>
    public IReadOnlyList<SDL_Event> PollEvents()
    {
        _events.Clear();
        SDL_Event e;
        while (SDL3.SDL_PollEvent(&e))
        {
            switch (e.Type)
            {
                case SDL_EventType.SDL_EVENT_QUIT:
                case SDL_EventType.SDL_EVENT_WINDOW_CLOSE_REQUESTED:
                    QuitRequested = true;
                    break;
                case SDL_EventType.SDL_EVENT_WINDOW_PIXEL_SIZE_CHANGED:
                    if (!IsHeadless && e.window.data1 > 0 && e.window.data2 > 0)
                    {
                        Target.Resize(e.window.data1, e.window.data2);
                    }

                    break;
            }

            _events.Add(e);
        }

        return _events;
    }

    /// <summary>Binds the render target for drawing (and sets the viewport).</summary>
    public void BeginFrame() => Target.Bind();

    /// <summary>Resolves MSAA; in windowed mode also blits to the window and swaps buffers.</summary>
    public void Present()
    {
        Target.Resolve();
        if (IsHeadless)
        {
            return;
        }

        (int w, int h) = WindowPixelSize();
        GL.BindFramebuffer(FramebufferTarget.ReadFramebuffer, Target.ResolveFramebuffer);
        GL.BindFramebuffer(FramebufferTarget.DrawFramebuffer, 0);
        GL.BlitFramebuffer(0, 0, Target.Width, Target.Height, 0, 0, w, h, ClearBufferMask.ColorBufferBit, BlitFramebufferFilter.Linear);
        SDL3.SDL_GL_SwapWindow(_window);
        GL.BindFramebuffer(FramebufferTarget.Framebuffer, Target.DrawFramebuffer);
    }

    /// <summary>Resolves and reads the current frame (top row first, RGBA8).</summary>
    public Image Capture()
    {
        Target.Resolve();
        return FrameCapture.Read(GL, Target);
    }

    /// <summary>Resolves, reads and writes the current frame as a PNG.</summary>
    public void SavePng(string path) => PngWriter.Write(path, Capture());

    public void Dispose()
    {
        if (_disposed)
        {
            return;
        }

        _disposed = true;
        Target.Dispose();
        GL.Dispose();
        SDL3.SDL_GL_DestroyContext(_context);
        SDL3.SDL_DestroyWindow(_window);
        _context = null;
        _window = null;
        SDL3.SDL_Quit();
    }

    private (int W, int H) WindowPixelSize()
    {
        int w, h;
        SDL3.SDL_GetWindowSizeInPixels(_window, &w, &h);
        return (Math.Max(1, w), Math.Max(1, h));
    }
}
