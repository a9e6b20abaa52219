using System;
using Silk.NET.OpenGL;

namespace CartoonSim.Rendering;

/// <summary>
/// An offscreen framebuffer: colour (RGBA8) + depth (24/8) renderbuffers, optionally multisampled.
/// With MSAA the scene goes into <see cref="DrawFramebuffer"/> and <see cref="Resolve"/> copies it into
/// the single-sample <see cref="ResolveFramebuffer"/>, which is what gets read back or shown.
/// </summary>
public sealed class RenderTarget : IDisposable
{
    private readonly GL _gl;
    private uint _msFbo, _msColor, _msDepth;
    private uint _fbo, _color, _depth;

    public RenderTarget(GL gl, int width, int height, int samples)
    {
        ArgumentNullException.ThrowIfNull(gl);
        _gl = gl;
        Allocate(width, height, samples);
    }

    public int Width { get; private set; }

    public int Height { get; private set; }

    public int Samples { get; private set; }

    /// <summary>Framebuffer to render the scene into.</summary>
    public uint DrawFramebuffer => Samples > 1 ? _msFbo : _fbo;

    /// <summary>Single-sample framebuffer holding the final image after <see cref="Resolve"/>.</summary>
    public uint ResolveFramebuffer => _fbo;

    public void Resize(int width, int height)
    {
        if (width == Width && height == Height)
        {
            return;
        }

        int samples = Samples;
        Free();
        Allocate(width, height, samples);
    }

    /// <summary>Binds the draw framebuffer and sets the viewport to the full target.</summary>
    public void Bind()
    {
        _gl.BindFramebuffer(FramebufferTarget.Framebuffer, DrawFramebuffer);
        _gl.Viewport(0, 0, (uint)Width, (uint)Height);
    }

    /// <summary>Resolves the multisampled image into the single-sample framebuffer (no-op without MSAA).</summary>
    public void Resolve()
    {
        if (Samples <= 1)
        {
            return;
        }

        _gl.BindFramebuffer(FramebufferTarget.ReadFramebuffer, _msFbo);
        _gl.BindFramebuffer(FramebufferTarget.DrawFramebuffer, _fbo);
        _gl.BlitFramebuffer(0, 0, Width, Height, 0, 0, Width, Height, ClearBufferMask.ColorBufferBit, BlitFramebufferFilter.Nearest);
        _gl.BindFramebuffer(FramebufferTarget.Framebuffer, DrawFramebuffer);
    }

    public void Dispose() => Free();

    private void Allocate(int width, int height, int samples)
    {
        if (width <= 0 || height <= 0)
        {
            throw new ArgumentOutOfRangeException(nameof(width), $"render target size must be positive, got {width}x{height}");
        }

        Width = width;
        Height = height;
        if (samples > 1)
        {
            _gl.GetInteger(GLEnum.MaxSamples, out int max);
            samples = Math.Min(samples, Math.Max(1, max));
        }

        Samples = samples > 1 ? samples : 0;

        // Single-sample target (always present: readback and window blit use it).
        _fbo = _gl.GenFramebuffer();
        _gl.BindFramebuffer(FramebufferTarget.Framebuffer, _fbo);
        _color = _gl.GenRenderbuffer();
        _gl.BindRenderbuffer(RenderbufferTarget.Renderbuffer, _color);
        _gl.RenderbufferStorage(RenderbufferTarget.Renderbuffer, InternalFormat.Rgba8, (uint)width, (uint)height);
        _gl.FramebufferRenderbuffer(FramebufferTarget.Framebuffer, FramebufferAttachment.ColorAttachment0, RenderbufferTarget.Renderbuffer, _color);
        _depth = _gl.GenRenderbuffer();
        _gl.BindRenderbuffer(RenderbufferTarget.Renderbuffer, _depth);
        _gl.RenderbufferStorage(RenderbufferTarget.Renderbuffer, InternalFormat.Depth24Stencil8, (uint)width, (uint)height);
        _gl.FramebufferRenderbuffer(FramebufferTarget.Framebuffer, FramebufferAttachment.DepthStencilAttachment, RenderbufferTarget.Renderbuffer, _depth);
        CheckComplete("resolve");

        if (Samples > 1)
        {
            _msFbo = _gl.GenFramebuffer();
            _gl.BindFramebuffer(FramebufferTarget.Framebuffer, _msFbo);
            _msColor = _gl.GenRenderbuffer();
            _gl.BindRenderbuffer(RenderbufferTarget.Renderbuffer, _msColor);
            _gl.RenderbufferStorageMultisample(RenderbufferTarget.Renderbuffer, (uint)Samples, InternalFormat.Rgba8, (uint)width, (uint)height);
            _gl.FramebufferRenderbuffer(FramebufferTarget.Framebuffer, FramebufferAttachment.ColorAttachment0, RenderbufferTarget.Renderbuffer, _msColor);
            _msDepth = _gl.GenRenderbuffer();
            _gl.BindRenderbuffer(RenderbufferTarget.Renderbuffer, _msDepth);
            _gl.RenderbufferStorageMultisample(RenderbufferTarget.Renderbuffer, (uint)Samples, InternalFormat.Depth24Stencil8, (uint)width, (uint)height);
            _gl.FramebufferRenderbuffer(FramebufferTarget.Framebuffer, FramebufferAttachment.DepthStencilAttachment, RenderbufferTarget.Renderbuffer, _msDepth);
            CheckComplete("multisample");
        }

        _gl.BindRenderbuffer(RenderbufferTarget.Renderbuffer, 0);
        _gl.BindFramebuffer(FramebufferTarget.Framebuffer, DrawFramebuffer);
    }

    private void CheckComplete(string which)
    {
        GLEnum status = _gl.CheckFramebufferStatus(FramebufferTarget.Framebuffer);
        if (status != GLEnum.FramebufferComplete)
        {
            throw new InvalidOperationException($"{which} framebuffer incomplete: {status}");
        }
    }

    private void Free()
    {
        if (_msFbo != 0)
        {
            _gl.DeleteFramebuffer(_msFbo);
            _gl.DeleteRenderbuffer(_msColor);
            _gl.DeleteRenderbuffer(_msDepth);
            _msFbo = _msColor = _msDepth = 0;
        }

        if (_fbo != 0)
        {
            _gl.DeleteFramebuffer(_fbo);
            _gl.DeleteRenderbuffer(_color);
            _gl.DeleteRenderbuffer(_depth);
            _fbo = _color = _depth = 0;
        }
    }
}
