using System;
using System.Collections.Generic;
using System.Numerics;
using System.Runtime.InteropServices;
using ImGuiNET;
using SDL;
using Silk.NET.OpenGL;

namespace CartoonSim.Rendering;

/// <summary>
/// Small Dear ImGui renderer for GL 3.3 core (font atlas texture, one VAO/VBO/EBO, one shader, scissor
/// rects, base-vertex draws) plus SDL3 input feeding. Usage per frame:
/// <see cref="ProcessEvents"/> → <see cref="NewFrame(GlHost, float)"/> → ImGui.* calls → <see cref="Render"/>.
/// </summary>
public sealed unsafe class ImGuiGl3Backend : IDisposable
{
    private const string VertexSource = """
        #version 330 core
        layout(location = 0) in vec2 aPos;
        layout(location = 1) in vec2 aUv;
        layout(location = 2) in vec4 aColour;
        uniform mat4 uProj;
        out vec2 vUv;
        out vec4 vColour;
        void main()
        {
            vUv = aUv;
            vColour = aColour;
            gl_Position = uProj * vec4(aPos, 0.0, 1.0);
        }
        """;

    private const string FragmentSource = """
        #version 330 core
        in vec2 vUv;
        in vec4 vColour;
        uniform sampler2D uTexture;
        out vec4 FragColor;
        void main()
        {
            FragColor = vColour * texture(uTexture, vUv);
        }
        """;

    private static readonly Dictionary<SDL_Keycode, ImGuiKey> s_keys = BuildKeyMap();

    private readonly GL _gl;
    private readonly ShaderProgram _shader;
    private readonly IntPtr _context;
    private uint _vao, _vbo, _ebo, _fontTexture;
    private nuint _vboSize, _eboSize;

    /// <param name="gl">GL of the current context.</param>
    /// <param name="fontScale">Global font scale (e.g. 1.5 for HiDPI).</param>
    public ImGuiGl3Backend(GL gl, float fontScale = 1f)
    {
        ArgumentNullException.ThrowIfNull(gl);
        _gl = gl;
        _context = ImGui.CreateContext();
        ImGui.SetCurrentContext(_context);
        ImGuiIOPtr io = ImGui.GetIO();
        io.NativePtr->IniFilename = null; // no imgui.ini litter
        io.BackendFlags |= ImGuiBackendFlags.RendererHasVtxOffset;
        io.FontGlobalScale = fontScale;
        io.Fonts.AddFontDefault();
        ImGui.StyleColorsDark();

        _shader = new ShaderProgram(gl, VertexSource, FragmentSource);
        _vao = gl.GenVertexArray();
        _vbo = gl.GenBuffer();
        _ebo = gl.GenBuffer();
        gl.BindVertexArray(_vao);
        gl.BindBuffer(BufferTargetARB.ArrayBuffer, _vbo);
        gl.BindBuffer(BufferTargetARB.ElementArrayBuffer, _ebo);
        uint stride = (uint)sizeof(ImDrawVert);
        gl.EnableVertexAttribArray(0);
        gl.VertexAttribPointer(0, 2, VertexAttribPointerType.Float, false, stride, (void*)0);
        gl.EnableVertexAttribArray(1);
        gl.VertexAttribPointer(1, 2, VertexAttribPointerType.Float, false, stride, (void*)8);
        gl.EnableVertexAttribArray(2);
        gl.VertexAttribPointer(2, 4, VertexAttribPointerType.UnsignedByte, true, stride, (void*)16);
        gl.BindVertexArray(0);

        CreateFontTexture();
    }

    /// <summary>The ImGui context this backend created (made current by every method).</summary>
    public IntPtr Context => _context;

    public bool WantCaptureMouse { get { ImGui.SetCurrentContext(_context); return ImGui.GetIO().WantCaptureMouse; } }

    public bool WantCaptureKeyboard { get { ImGui.SetCurrentContext(_context); return ImGui.GetIO().WantCaptureKeyboard; } }

    /// <summary>Feeds SDL mouse, wheel, keyboard, text and focus events to ImGui; other events are ignored.</summary>
    public void ProcessEvents(IReadOnlyList<SDL_Event> events)
    {
        ArgumentNullException.ThrowIfNull(events);
        for (int i = 0; i < events.Count; i++)
        {
            ProcessEvent(events[i]);
        }
    }

    /// <summary>Feeds one SDL event (mouse coordinates in window units).</summary>
    public void ProcessEvent(in SDL_Event e)
    {
        ImGui.SetCurrentContext(_context);
        ImGuiIOPtr io = ImGui.GetIO();
        switch (e.Type)
        {
            case SDL_EventType.SDL_EVENT_MOUSE_MOTION:
                io.AddMousePosEvent(e.motion.x, e.motion.y);
                break;
            case SDL_EventType.SDL_EVENT_MOUSE_BUTTON_DOWN:
            case SDL_EventType.SDL_EVENT_MOUSE_BUTTON_UP:
                int button = e.button.button switch { 1 => 0, 3 => 1, 2 => 2, 4 => 3, 5 => 4, _ => -1 };
                if (button >= 0)
                {
                    io.AddMousePosEvent(e.button.x, e.button.y);
                    io.AddMouseButtonEvent(button, e.button.down);
                }

                break;
            case SDL_EventType.SDL_EVENT_MOUSE_WHEEL:
                io.AddMouseWheelEvent(-e.wheel.x, e.wheel.y);
                break;
            case SDL_EventType.SDL_EVENT_KEY_DOWN:
            case SDL_EventType.SDL_EVENT_KEY_UP:
                bool down = e.key.down;
                SDL_Keymod mod = e.key.mod;
                io.AddKeyEvent(ImGuiKey.ImGuiMod_Ctrl, (mod & SDL_Keymod.SDL_KMOD_CTRL) != 0);
                io.AddKeyEvent(ImGuiKey.ImGuiMod_Shift, (mod & SDL_Keymod.SDL_KMOD_SHIFT) != 0);
                io.AddKeyEvent(ImGuiKey.ImGuiMod_Alt, (mod & SDL_Keymod.SDL_KMOD_ALT) != 0);
                io.AddKeyEvent(ImGuiKey.ImGuiMod_Super, (mod & SDL_Keymod.SDL_KMOD_GUI) != 0);
                if (s_keys.TryGetValue(e.key.key, out ImGuiKey key))
                {
                    io.AddKeyEvent(key, down);
                }

                break;
            case SDL_EventType.SDL_EVENT_TEXT_INPUT:
                string? text = Marshal.PtrToStringUTF8((IntPtr)e.text.text);
                if (!string.IsNullOrEmpty(text))
                {
                    io.AddInputCharactersUTF8(text);
                }

                break;
            case SDL_EventType.SDL_EVENT_WINDOW_FOCUS_GAINED:
                io.AddFocusEvent(true);
                break;
            case SDL_EventType.SDL_EVENT_WINDOW_FOCUS_LOST:
                io.AddFocusEvent(false);
                break;
            case SDL_EventType.SDL_EVENT_WINDOW_MOUSE_LEAVE:
                io.AddMousePosEvent(-float.MaxValue, -float.MaxValue);
                break;
        }
    }

    /// <summary>Starts an ImGui frame sized to the host (window units; framebuffer scale from its pixel size).</summary>
    public void NewFrame(GlHost host, float deltaSeconds)
    {
        ArgumentNullException.ThrowIfNull(host);
        (int w, int h) = host.WindowSize;
        NewFrame(deltaSeconds, new Vector2(w, h), new Vector2(host.Width / (float)Math.Max(1, w), host.Height / (float)Math.Max(1, h)));
    }

    public void NewFrame(float deltaSeconds, Vector2 displaySize, Vector2 framebufferScale)
    {
        ImGui.SetCurrentContext(_context);
        ImGuiIOPtr io = ImGui.GetIO();
        io.DisplaySize = displaySize;
        io.DisplayFramebufferScale = framebufferScale;
        io.DeltaTime = deltaSeconds > 0f ? deltaSeconds : 1f / 60f;
        ImGui.NewFrame();
    }

    /// <summary>Ends the ImGui frame and draws it into the currently bound framebuffer.</summary>
    public void Render()
    {
        ImGui.SetCurrentContext(_context);
        ImGui.Render();
        RenderDrawData(ImGui.GetDrawData());
    }

    public void Dispose()
    {
        if (_vao == 0)
        {
            return;
        }

        _gl.DeleteVertexArray(_vao);
        _gl.DeleteBuffer(_vbo);
        _gl.DeleteBuffer(_ebo);
        _gl.DeleteTexture(_fontTexture);
        _vao = _vbo = _ebo = _fontTexture = 0;
        _shader.Dispose();
        ImGui.DestroyContext(_context);
    }

    private void CreateFontTexture()
    {
        ImGuiIOPtr io = ImGui.GetIO();
        io.Fonts.GetTexDataAsRGBA32(out IntPtr pixels, out int width, out int height, out int _);
        _fontTexture = _gl.GenTexture();
        _gl.BindTexture(TextureTarget.Texture2D, _fontTexture);
        _gl.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMinFilter, (int)TextureMinFilter.Linear);
        _gl.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMagFilter, (int)TextureMagFilter.Linear);
        _gl.PixelStore(PixelStoreParameter.UnpackAlignment, 1);
        _gl.TexImage2D(TextureTarget.Texture2D, 0, InternalFormat.Rgba8, (uint)width, (uint)height, 0, PixelFormat.Rgba, PixelType.UnsignedByte, (void*)pixels);
        _gl.BindTexture(TextureTarget.Texture2D, 0);
        io.Fonts.SetTexID((IntPtr)_fontTexture);
        io.Fonts.ClearTexData();
    }

    private void RenderDrawData(ImDrawDataPtr data)
    {
        int fbW = (int)(data.DisplaySize.X * data.FramebufferScale.X);
        int fbH = (int)(data.DisplaySize.Y * data.FramebufferScale.Y);
        if (fbW <= 0 || fbH <= 0 || data.CmdListsCount == 0)
        {
            return;
        }

        _gl.Enable(EnableCap.Blend);
        _gl.BlendEquation(BlendEquationModeEXT.FuncAdd);
        _gl.BlendFuncSeparate(BlendingFactor.SrcAlpha, BlendingFactor.OneMinusSrcAlpha, BlendingFactor.One, BlendingFactor.OneMinusSrcAlpha);
        _gl.Disable(EnableCap.CullFace);
        _gl.Disable(EnableCap.DepthTest);
        _gl.Enable(EnableCap.ScissorTest);
        _gl.Viewport(0, 0, (uint)fbW, (uint)fbH);

        // Orthographic projection, top-left origin (row-vector matrix, uploaded as-is).
        float l = data.DisplayPos.X, r = data.DisplayPos.X + data.DisplaySize.X;
        float t = data.DisplayPos.Y, b = data.DisplayPos.Y + data.DisplaySize.Y;
        Matrix4x4 proj = new(
            2f / (r - l), 0, 0, 0,
            0, 2f / (t - b), 0, 0,
            0, 0, -1, 0,
            (r + l) / (l - r), (t + b) / (b - t), 0, 1);
        _shader.Use();
        _shader.Set("uProj", proj);
        _shader.Set("uTexture", 0);
        _gl.ActiveTexture(TextureUnit.Texture0);
        _gl.BindVertexArray(_vao);
        _gl.BindBuffer(BufferTargetARB.ArrayBuffer, _vbo);
        _gl.BindBuffer(BufferTargetARB.ElementArrayBuffer, _ebo);

        Vector2 clipOff = data.DisplayPos, clipScale = data.FramebufferScale;
        for (int n = 0; n < data.CmdListsCount; n++)
        {
            ImDrawListPtr list = data.CmdListsRange[n];
            nuint vtxBytes = (nuint)(list.VtxBuffer.Size * sizeof(ImDrawVert));
            nuint idxBytes = (nuint)(list.IdxBuffer.Size * sizeof(ushort));
            if (vtxBytes > _vboSize)
            {
                _vboSize = Math.Max(vtxBytes, _vboSize * 2);
                _gl.BufferData(BufferTargetARB.ArrayBuffer, _vboSize, null, BufferUsageARB.StreamDraw);
            }

            if (idxBytes > _eboSize)
            {
                _eboSize = Math.Max(idxBytes, _eboSize * 2);
                _gl.BufferData(BufferTargetARB.ElementArrayBuffer, _eboSize, null, BufferUsageARB.StreamDraw);
            }

            _gl.BufferSubData(BufferTargetARB.ArrayBuffer, 0, vtxBytes, (void*)list.VtxBuffer.Data);
            _gl.BufferSubData(BufferTargetARB.ElementArrayBuffer, 0, idxBytes, (void*)list.IdxBuffer.Data);

            for (int c = 0; c < list.CmdBuffer.Size; c++)
            {
                ImDrawCmdPtr cmd = list.CmdBuffer[c];
                if (cmd.UserCallback != IntPtr.Zero)
                {
                    continue; // callbacks are not supported (none are used here)
                }

                Vector2 min = new((cmd.ClipRect.X - clipOff.X) * clipScale.X, (cmd.ClipRect.Y - clipOff.Y) * clipScale.Y);
                Vector2 max = new((cmd.ClipRect.Z - clipOff.X) * clipScale.X, (cmd.ClipRect.W - clipOff.Y) * clipScale.Y);
                if (max.X <= min.X || max.Y <= min.Y)
                {
                    continue;
                }

                _gl.Scissor((int)min.X, (int)(fbH - max.Y), (uint)(max.X - min.X), (uint)(max.Y - min.Y));
                _gl.BindTexture(TextureTarget.Texture2D, (uint)cmd.TextureId);
                _gl.DrawElementsBaseVertex(PrimitiveType.Triangles, cmd.ElemCount, DrawElementsType.UnsignedShort, (void*)(cmd.IdxOffset * sizeof(ushort)), (int)cmd.VtxOffset);
            }
        }

        _gl.BindVertexArray(0);
        _gl.UseProgram(0);
        _gl.Disable(EnableCap.ScissorTest);
        _gl.Disable(EnableCap.Blend);
    }

    private static Dictionary<SDL_Keycode, ImGuiKey> BuildKeyMap()
    {
        Dictionary<SDL_Keycode, ImGuiKey> m = new()
        {
            [SDL_Keycode.SDLK_TAB] = ImGuiKey.Tab,
            [SDL_Keycode.SDLK_LEFT] = ImGuiKey.LeftArrow,
            [SDL_Keycode.SDLK_RIGHT] = ImGuiKey.RightArrow,
            [SDL_Keycode.SDLK_UP] = ImGuiKey.UpArrow,
            [SDL_Keycode.SDLK_DOWN] = ImGuiKey.DownArrow,
            [SDL_Keycode.SDLK_PAGEUP] = ImGuiKey.PageUp,
            [SDL_Keycode.SDLK_PAGEDOWN] = ImGuiKey.PageDown,
            [SDL_Keycode.SDLK_HOME] = ImGuiKey.Home,
            [SDL_Keycode.SDLK_END] = ImGuiKey.End,
            [SDL_Keycode.SDLK_INSERT] = ImGuiKey.Insert,
            [SDL_Keycode.SDLK_DELETE] = ImGuiKey.Delete,
            [SDL_Keycode.SDLK_BACKSPACE] = ImGuiKey.Backspace,
            [SDL_Keycode.SDLK_SPACE] = ImGuiKey.Space,
            [SDL_Keycode.SDLK_RETURN] = ImGuiKey.Enter,
            [SDL_Keycode.SDLK_ESCAPE] = ImGuiKey.Escape,
            [SDL_Keycode.SDLK_KP_ENTER] = ImGuiKey.KeypadEnter,
            [SDL_Keycode.SDLK_LCTRL] = ImGuiKey.LeftCtrl,
            [SDL_Keycode.SDLK_RCTRL] = ImGuiKey.RightCtrl,
            [SDL_Keycode.SDLK_LSHIFT] = ImGuiKey.LeftShift,
            [SDL_Keycode.SDLK_RSHIFT] = ImGuiKey.RightShift,
            [SDL_Keycode.SDLK_LALT] = ImGuiKey.LeftAlt,
            [SDL_Keycode.SDLK_RALT] = ImGuiKey.RightAlt,
            [SDL_Keycode.SDLK_LGUI] = ImGuiKey.LeftSuper,
            [SDL_Keycode.SDLK_RGUI] = ImGuiKey.RightSuper,
            [SDL_Keycode.SDLK_MINUS] = ImGuiKey.Minus,
            [SDL_Keycode.SDLK_PERIOD] = ImGuiKey.Period,
            [SDL_Keycode.SDLK_COMMA] = ImGuiKey.Comma,
        };
        for (int i = 0; i < 26; i++)
        {
            m[SDL_Keycode.SDLK_A + (uint)i] = ImGuiKey.A + i;
        }

        for (int i = 0; i < 10; i++)
        {
            m[SDL_Keycode.SDLK_0 + (uint)i] = ImGuiKey._0 + i;
        }

        for (int i = 0; i < 12; i++)
        {
            m[SDL_Keycode.SDLK_F1 + (uint)i] = ImGuiKey.F1 + i;
        }

        return m;
    }
}
