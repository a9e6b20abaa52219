using System;
using Silk.NET.OpenGL;

namespace CartoonSim.Rendering;

/// <summary>Reads pixels back from a framebuffer, flipping GL's bottom-up rows to top-down.</summary>
public static class FrameCapture
{
    /// <summary>Reads the resolved (single-sample) image of <paramref name="target"/>. Call <see cref="RenderTarget.Resolve"/> first when using MSAA.</summary>
    public static Image Read(GL gl, RenderTarget target)
    {
        ArgumentNullException.ThrowIfNull(target);
        return Read(gl, target.ResolveFramebuffer, target.Width, target.Height);
    }

    /// <summary>Reads a width x height RGBA8 region from the lower-left of framebuffer <paramref name="framebuffer"/>.</summary>
    public static unsafe Image Read(GL gl, uint framebuffer, int width, int height)
    {
        ArgumentNullException.ThrowIfNull(gl);
        gl.GetInteger(GetPName.ReadFramebufferBinding, out int prevRead);
        gl.BindFramebuffer(FramebufferTarget.ReadFramebuffer, framebuffer);
        gl.PixelStore(PixelStoreParameter.PackAlignment, 1);
        byte[] raw = new byte[width * height * 4];
        fixed (byte* p = raw)
        {
            gl.ReadPixels(0, 0, (uint)width, (uint)height, PixelFormat.Rgba, PixelType.UnsignedByte, p);
        }

        gl.BindFramebuffer(FramebufferTarget.ReadFramebuffer, (uint)prevRead);

        // GL row 0 is the bottom of the picture; PNG row 0 is the top.
        byte[] flipped = new byte[raw.Length];
        int stride = width * 4;
        for (int y = 0; y < height; y++)
        {
            System.Buffer.BlockCopy(raw, y * stride, flipped, (height - 1 - y) * stride, stride);
        }

        return new Image(width, height, flipped);
    }
}
